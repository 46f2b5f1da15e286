# libFuzzer targets (TWINLIGHT_FUZZ, clang only): the glTF loader and the scene-file parser.
# Everything in the build is compiled with -fsanitize=fuzzer-no-link,address,undefined (see the
# top-level CMakeLists.txt); these two link libFuzzer's main. Seed corpora come from
# tests/assets at run time (tests/fuzz/run.sh).
foreach(target gltf_fuzz scene_file_fuzz)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE twinlight_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
