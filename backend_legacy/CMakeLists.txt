# backend_legacy: the Wii-class fixed-function path. Its loader stops at GL 1.4 compatibility with
# no extensions, so no shader entry point exists for it to call: "never a shader" is a compile-time
# fact (and ctest's legacy.loader_has_no_shader_entry_points checks the generated header).
twinlight_glad_loader(twinlight_gl14 gl:compatibility=1.4 tl14)

file(GLOB legacy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(twinlight_legacy STATIC ${legacy_sources})
target_include_directories(twinlight_legacy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twinlight_legacy PUBLIC twinlight_core PRIVATE twinlight_gl14)
