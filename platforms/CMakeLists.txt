# platforms: GL contexts (EGL, OSMesa: both dlopen'ed, never linked), the backend pair chosen at
# run time, and the `twinlight` command line.
find_package(CLI11 REQUIRED)
add_library(twinlight_context STATIC context/gl_context.cpp context/egl_context.cpp context/osmesa_context.cpp)
target_include_directories(twinlight_context PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twinlight_context PUBLIC twinlight_core ${CMAKE_DL_LIBS})

add_library(twinlight_session STATIC context/session.cpp)
target_link_libraries(twinlight_session PUBLIC twinlight_context PRIVATE twinlight_modern twinlight_legacy)

# The demo (GLFW + Dear ImGui, both from Debian; neither links libGL: GLFW and ImGui's OpenGL 3
# renderer load it at run time). twinlight_demo_state is GL-free, so tests drive what the panel does.
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(twinlight_demo_state STATIC demo/demo_state.cpp demo/demo_script.cpp)
target_include_directories(twinlight_demo_state PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twinlight_demo_state PUBLIC twinlight_core)
add_library(twinlight_demo STATIC demo/demo_window.cpp demo/demo_panel.cpp demo/window_gl.cpp
            demo/render_worker.cpp demo/scene_watch.cpp demo/headless.cpp demo/contact_sheet.cpp)
target_link_libraries(twinlight_demo PUBLIC twinlight_demo_state twinlight_session
                      PRIVATE glfw PkgConfig::IMGUI PkgConfig::OIIO Threads::Threads)

# Scatter and bar PNGs (OIIO), shared by report and bench, and tested on its own.
add_library(twinlight_plot STATIC cli/plot_png.cpp)
target_include_directories(twinlight_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twinlight_plot PUBLIC twinlight_core PRIVATE PkgConfig::OIIO)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX "/plot_png\\.cpp$")
add_executable(twinlight ${cli_sources})
target_link_libraries(twinlight PRIVATE twinlight_session twinlight_demo twinlight_plot CLI11::CLI11 PkgConfig::OIIO)
set_target_properties(twinlight PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
