# backend_modern: OpenGL 4.5 core, one pass a file, through its own glad loader (tl45_*).
twinlight_glad_loader(twinlight_gl45 gl:core=4.5 tl45)

file(GLOB modern_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(twinlight_modern STATIC ${modern_sources})
target_include_directories(twinlight_modern PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twinlight_modern PUBLIC twinlight_core PRIVATE twinlight_gl45 twinlight_shaders)
