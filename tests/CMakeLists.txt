# GoogleTest suites, one executable per folder, each test discovered into ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

set(TWINLIGHT_ASSETS "${PROJECT_SOURCE_DIR}/../shared/assets" CACHE PATH "shared test assets")
set(TWINLIGHT_TEST_SCENES "${CMAKE_CURRENT_SOURCE_DIR}/scenes")

file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(core_tests ${core_test_sources})
target_link_libraries(core_tests PRIVATE twinlight_core GTest::gtest_main PkgConfig::OIIO)
target_compile_definitions(core_tests PRIVATE
  TWINLIGHT_ASSETS="${TWINLIGHT_ASSETS}" TWINLIGHT_TEST_SCENES="${TWINLIGHT_TEST_SCENES}")
gtest_discover_tests(core_tests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

if(TWINLIGHT_GL)
  add_subdirectory(gl)
endif()
