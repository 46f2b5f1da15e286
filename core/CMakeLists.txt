# core: the math and the data, with no GL (see README, "The one rule").
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(twinlight_core STATIC ${core_sources})
# The culling loops are written for the vectoriser (core/culling.hpp), and plan_frame's per-draw
# and per-vertex loops and the lookup-table bake run every frame: -O3 even in RelWithDebInfo.
set_source_files_properties(culling.cpp frame_plan.cpp sphere_lut.cpp volume.cpp
                            PROPERTIES COMPILE_OPTIONS -O3)
target_include_directories(twinlight_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(embree 3 REQUIRED)
target_link_libraries(twinlight_core PUBLIC glm::glm nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::OIIO embree Threads::Threads)
# core must never see a GL header: fail the build if a source includes one.
add_custom_target(core_has_no_gl ALL
  COMMAND ! grep -rnE "include[[:space:]]*[<\"](GL|EGL|GLES|glad|KHR)/" ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "checking that core includes no GL header" VERBATIM)
