# platforms: GL contexts (EGL, OSMesa: both dlopen'ed, never linked), the backend pair chosen at
# run time, and the `twinlight` command line.
find_package(CLI11 REQUIRED)
add_library(twinlight_context STATIC context/gl_context.cpp context/egl_context.cpp context/osmesa_context.cpp)
target_include_directories(twinlight_context PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twinlight_context PUBLIC twinlight_core ${CMAKE_DL_LIBS})

add_library(twinlight_session STATIC context/session.cpp)
target_link_libraries(twinlight_session PUBLIC twinlight_context PRIVATE twinlight_modern twinlight_legacy)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(twinlight ${cli_sources})
target_link_libraries(twinlight PRIVATE twinlight_session CLI11::CLI11 PkgConfig::OIIO)
set_target_properties(twinlight PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
