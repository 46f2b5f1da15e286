# platforms: where the program meets a machine. context/ makes GL contexts (EGL and OSMesa, both
# dlopen'ed, never linked) and opens the backend chosen at run time; apps/ holds the programs on
# top (the `twinlight` command line and the desktop demo).
add_library(twinlight_platform STATIC context/gl_context.cpp context/egl_context.cpp
            context/osmesa_context.cpp context/session.cpp context/frame_memory.cpp
            context/heap_retention.cpp)
add_library(twinlight::platform ALIAS twinlight_platform)
target_include_directories(twinlight_platform PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:include/twinlight>)
target_link_libraries(twinlight_platform PUBLIC twinlight_plan PRIVATE twinlight_modern twinlight_legacy
                      ${CMAKE_DL_LIBS})
set_target_properties(twinlight_platform PROPERTIES EXPORT_NAME platform POSITION_INDEPENDENT_CODE ON)

add_subdirectory(apps)
