# GoogleTest suites, one executable per folder, each test discovered into ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Line tables only in the test programs: a failure's backtrace and the sanitizers' reports keep
# file and line, and a test file compiles about a third faster than with full debug info (11.8
# against 7.5 s for one, GoogleTest's and glm's templates). The libraries under test keep the
# build type's own.
add_compile_options(-g1)

# Third-party models and malformed files, with their licences and sources (assets/MANIFEST.txt).
set(TWINLIGHT_ASSETS "${CMAKE_CURRENT_SOURCE_DIR}/assets")
set(TWINLIGHT_TEST_SCENES "${CMAKE_CURRENT_SOURCE_DIR}/scenes")

file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(core_tests ${core_test_sources})
target_link_libraries(core_tests PRIVATE twinlight_core twinlight_reference GTest::gtest_main PkgConfig::OIIO)
target_compile_definitions(core_tests PRIVATE
  TWINLIGHT_ASSETS="${TWINLIGHT_ASSETS}" TWINLIGHT_TEST_SCENES="${TWINLIGHT_TEST_SCENES}")
gtest_discover_tests(core_tests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Google Benchmark for core; ctest runs it once, briefly, so it cannot rot (it asserts no speed).
find_package(benchmark REQUIRED)
add_executable(core_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/core_bench.cpp)
target_link_libraries(core_bench PRIVATE twinlight_core twinlight_reference benchmark::benchmark)
# Under the sanitizers it is a memory check, not a timing: the largest sizes (the 116k-object
# town, a million spheres, a 4k map) run the same code as the smaller ones and only add minutes.
set(bench_filter "")
if(TWINLIGHT_SANITIZE)
  set(bench_filter "--benchmark_filter=-(116k|1000000|4096)")
endif()
add_test(NAME bench.core_bench_runs COMMAND core_bench --benchmark_min_time=0.01 ${bench_filter})
set_tests_properties(bench.core_bench_runs PROPERTIES LABELS bench)

if(TWINLIGHT_GL)
  # GL suites: each test makes real contexts (EGL, OSMesa) on Mesa's llvmpipe.
  file(GLOB gl_test_sources CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/platforms/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/modern/*_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/legacy/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/consistency/*_test.cpp)
  add_executable(gl_tests ${gl_test_sources} ${CMAKE_CURRENT_SOURCE_DIR}/gl_test_support.cpp)
  target_link_libraries(gl_tests PRIVATE twinlight_platform twinlight_modern twinlight_legacy twinlight_core
                      twinlight_reference twinlight_demo twinlight_plot GTest::gtest_main PkgConfig::OIIO)
  target_include_directories(gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(gl_tests PRIVATE
    TWINLIGHT_ASSETS="${TWINLIGHT_ASSETS}" TWINLIGHT_TEST_SCENES="${TWINLIGHT_TEST_SCENES}"
    TWINLIGHT_BINARY="$<TARGET_FILE:twinlight>" TWINLIGHT_OUT="${PROJECT_BINARY_DIR}/test_out")
  add_dependencies(gl_tests twinlight)
  gtest_discover_tests(gl_tests TEST_PREFIX "gl." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)

  # Leaks: create/render/destroy cycles in a binary linked with LeakSanitizer's runtime (GCC's
  # liblsan), so every allocation of the process, Mesa's included, is tracked; a leak at exit makes
  # the test's process fail. tests/leak/lsan.supp names what is the driver's, not ours.
  add_executable(leak_tests ${CMAKE_CURRENT_SOURCE_DIR}/leak/cycles_test.cpp)
  target_link_libraries(leak_tests PRIVATE twinlight_platform twinlight_modern twinlight_legacy twinlight_core
                      GTest::gtest_main)
  target_link_options(leak_tests PRIVATE -fsanitize=leak)
  gtest_discover_tests(leak_tests TEST_PREFIX "leak." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS leak
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/leak/lsan.supp:print_suppressions=1")

  add_test(NAME legacy.loader_has_no_shader_entry_points
    COMMAND ${CMAKE_COMMAND} -DHEADER=${PROJECT_BINARY_DIR}/backend_legacy/twinlight_gl14/include/glad/gl.h
            "-DHAVE=PFNGLTEXGENIPROC;PFNGLTEXENVIPROC;PFNGLACTIVETEXTUREPROC"
            "-DNOT_HAVE=PFNGLCREATESHADERPROC;PFNGLUSEPROGRAMPROC;PFNGLCREATESHADEROBJECTARBPROC;PFNGLGENPROGRAMSARBPROC;PFNGLBINDBUFFERPROC"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_loader.cmake)

  # Every shader, in each variant, through the reference compiler.
  if(NOT GLSLANG_VALIDATOR)
    message(FATAL_ERROR "glslangValidator not found: run setup.sh (package glslang-tools)")
  endif()
  foreach(shader ${TWINLIGHT_SHADER_FILES})
    get_filename_component(name ${shader} NAME)
    foreach(aovs 0 1)
      add_test(NAME shaders.${name}.aovs${aovs} COMMAND ${GLSLANG_VALIDATOR} -l -DTL_AOVS=${aovs} ${shader})
      set_tests_properties(shaders.${name}.aovs${aovs} PROPERTIES LABELS shaders)
      # The multi-draw variant (per-draw data from a storage buffer; backend_modern/draw_stream.hpp).
      add_test(NAME shaders.${name}.aovs${aovs}.multi_draw
               COMMAND ${GLSLANG_VALIDATOR} -l -DTL_AOVS=${aovs} -DTL_MULTI_DRAW=1 ${shader})
      set_tests_properties(shaders.${name}.aovs${aovs}.multi_draw PROPERTIES LABELS shaders)
    endforeach()
    # The switches the backend builds as defines, all on: the grid filter's retake
    # (shadow_mask.frag), vo with every option (ssao.frag), the cascades' depth.vert.
    add_test(NAME shaders.${name}.switches_on
             COMMAND ${GLSLANG_VALIDATOR} -l -DTL_MULTI_DRAW=1 -DTL_WORLD=1 -DTL_GRID=1 -DTL_RETAKE=1
                     -DTL_BACK_FACES=1 -DTL_SECOND_FRONT=1 -DTL_STRATA=1 -DTL_CONNECT=1 ${shader})
    set_tests_properties(shaders.${name}.switches_on PROPERTIES LABELS shaders)
  endforeach()
endif()
