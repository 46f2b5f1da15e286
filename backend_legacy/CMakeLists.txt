# backend_legacy: the Wii-class fixed-function path. Its loader stops at GL 1.4 compatibility with
# no extensions, so no shader entry point exists for it to call: "never a shader" is a compile-time
# fact (and ctest's legacy.loader_has_no_shader_entry_points checks the generated header).
twinlight_glad_loader(twinlight_gl14 gl:compatibility=1.4 tl14)

file(GLOB legacy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(twinlight_legacy STATIC ${legacy_sources})
add_library(twinlight::legacy ALIAS twinlight_legacy)
target_include_directories(twinlight_legacy PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:include/twinlight>)
# scene_io: core::legacy_texture, the base colour brought to what GL 1.4 takes.
target_link_libraries(twinlight_legacy PUBLIC twinlight_plan PRIVATE twinlight_gl14 twinlight_scene_io)
set_target_properties(twinlight_legacy PROPERTIES EXPORT_NAME legacy POSITION_INDEPENDENT_CODE ON)
