# The programs on top of the library: the `twinlight` command line and the desktop demo.
find_package(CLI11 REQUIRED)

find_package(fmt REQUIRED)  # Debian libfmt-dev

# Scatter and bar plots: PNGs (OIIO) for bench --plot and the demo's contact sheet font, inline
# SVG for the report.
add_library(twinlight_plot STATIC plot/plot_desc.cpp plot/plot_png.cpp plot/plot_svg.cpp)
target_link_libraries(twinlight_plot PUBLIC twinlight_base PRIVATE PkgConfig::OIIO fmt::fmt)

# The demo (GLFW + Dear ImGui, both from Debian; neither links libGL: GLFW and ImGui's OpenGL 3
# renderer load it at run time). twinlight_demo_state is GL-free, so tests drive what the panel does.
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(twinlight_demo_state STATIC demo/demo_state.cpp demo/demo_script.cpp)
target_link_libraries(twinlight_demo_state PUBLIC twinlight_core)
add_library(twinlight_demo STATIC demo/demo_window.cpp demo/demo_panel.cpp demo/window_gl.cpp
            demo/render_worker.cpp demo/scene_watch.cpp demo/headless.cpp demo/contact_sheet.cpp)
target_link_libraries(twinlight_demo PUBLIC twinlight_demo_state twinlight_platform
                      PRIVATE twinlight_plot glfw PkgConfig::IMGUI PkgConfig::OIIO Threads::Threads)

# The report's HTML/CSS template, embedded at build time (as shaders/embed.cmake does).
set(report_page ${CMAKE_CURRENT_SOURCE_DIR}/cli/report/page.html)
set(report_page_cpp ${CMAKE_CURRENT_BINARY_DIR}/report_page_embedded.cpp)
add_custom_command(
  OUTPUT ${report_page_cpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${report_page} -DOUT=${report_page_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/report/embed_page.cmake
  DEPENDS ${report_page} ${CMAKE_CURRENT_SOURCE_DIR}/cli/report/embed_page.cmake
  COMMENT "embedding the report page" VERBATIM)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/report/*.cpp)
add_executable(twinlight ${cli_sources} ${report_page_cpp})
target_link_libraries(twinlight PRIVATE twinlight_platform twinlight_core twinlight_reference
                      twinlight_demo twinlight_plot CLI11::CLI11 PkgConfig::OIIO fmt::fmt)
set_target_properties(twinlight PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
