# backend_modern: OpenGL 4.5 core, one pass a file, through its own glad loader (tl45_*).
twinlight_glad_loader(twinlight_gl45 gl:core=4.5 tl45)

file(GLOB modern_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(twinlight_modern STATIC ${modern_sources})
add_library(twinlight::modern ALIAS twinlight_modern)
target_include_directories(twinlight_modern PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:include/twinlight>)
target_link_libraries(twinlight_modern PUBLIC twinlight_plan PRIVATE twinlight_gl45 twinlight_shaders)
set_target_properties(twinlight_modern PROPERTIES EXPORT_NAME modern POSITION_INDEPENDENT_CODE ON)
