# shaders: GLSL of the modern path, embedded into the binary at build time (embed.cmake writes
# one C++ string per file); the tests validate every file with glslangValidator.
file(GLOB shader_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
     ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} "-DFILES=${shader_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "embedding shaders" VERBATIM)
add_library(twinlight_shaders STATIC ${embedded})
target_include_directories(twinlight_shaders PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
set_target_properties(twinlight_shaders PROPERTIES POSITION_INDEPENDENT_CODE ON)
set(TWINLIGHT_SHADER_FILES ${shader_files} PARENT_SCOPE)
