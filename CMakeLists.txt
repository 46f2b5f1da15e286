cmake_minimum_required(VERSION 3.25)
project(twinlight LANGUAGES C CXX VERSION 0.1.0)

# twinlight: the Toy Story 3 lighting on two run-time backends. Layout and rules: docs/architecture.md.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TWINLIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TWINLIGHT_GL "Build the GL backends, platforms and the command line" ON)
option(TWINLIGHT_TESTS "Build the GoogleTest suites" ON)
option(TWINLIGHT_FUZZ "Build the libFuzzer targets (clang only; tests/fuzz)" OFF)

if(TWINLIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TWINLIGHT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TWINLIGHT_FUZZ needs clang (libFuzzer): use the 'fuzz' preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

# Every dependency is a Debian package (see setup.sh); nothing is downloaded.
find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(TinyGLTF REQUIRED)
# Debian's OpenImageIOConfig.cmake names /usr/include/opencv4, absent without OpenCV; pkg-config
# gives the same library without that stray path.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(Threads REQUIRED)
find_program(PYTHON3_WITH_GLAD /usr/bin/python3 REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator)

# A glad 2 multi-context GL loader generated at build time into a static library NAME:
#   python3 -m glad --quiet --reproducible --api API --extensions= --out-path OUT c --mx
# Two loaders in one binary share symbol names, so each is renamed by macros with PREFIX.
function(twinlight_glad_loader name api prefix)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_custom_command(
    OUTPUT ${out}/src/gl.c ${out}/include/glad/gl.h
    COMMAND ${PYTHON3_WITH_GLAD} -m glad --quiet --reproducible --api ${api} --extensions= --out-path ${out} c --mx
    COMMENT "glad 2: ${api} multi-context loader" VERBATIM)
  add_library(${name} STATIC ${out}/src/gl.c)
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${out}/include>)
  target_compile_definitions(${name} PUBLIC gladLoadGLContext=${prefix}_gladLoadGLContext
    gladLoadGLContextUserPtr=${prefix}_gladLoadGLContextUserPtr GladGLContext=${prefix}_GladGLContext)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

add_subdirectory(core)
if(TWINLIGHT_GL)
  add_subdirectory(shaders)
  add_subdirectory(backend_modern)
  add_subdirectory(backend_legacy)
  add_subdirectory(platforms)
  include(platforms/package/install.cmake)
endif()
if(TWINLIGHT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TWINLIGHT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
