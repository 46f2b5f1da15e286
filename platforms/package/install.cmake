# The installed package: `cmake --install BUILD --prefix P` gives P/include/twinlight/..., the
# static libraries, the `twinlight` command and P/lib/cmake/twinlight/twinlightConfig.cmake, so
# that `find_package(twinlight REQUIRED CONFIG)` and `twinlight::twinlight` work (examples/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# twinlight::twinlight: everything an application needs, behind <twinlight/twinlight.hpp>.
add_library(twinlight_all INTERFACE)
add_library(twinlight::twinlight ALIAS twinlight_all)
target_include_directories(twinlight_all INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/platforms/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(twinlight_all INTERFACE twinlight_core twinlight_modern twinlight_legacy
                      twinlight_platform twinlight_reference)
set_target_properties(twinlight_all PROPERTIES EXPORT_NAME twinlight)

set(twinlight_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/twinlight)
install(TARGETS twinlight_all twinlight_core twinlight_base twinlight_sh twinlight_ssao
                twinlight_shadows twinlight_plan twinlight_scene_io twinlight_reference
                twinlight_modern twinlight_legacy twinlight_platform
                twinlight_gl45 twinlight_gl14 twinlight_shaders
        EXPORT twinlightTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS twinlight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Public headers keep their source paths under include/twinlight/ (the targets add that folder,
# so "core/plan/frame_plan.hpp" resolves there as in the source tree). Backends install only
# their entry header; their passes are private.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/twinlight/core
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_SOURCE_DIR}/backend_modern/modern_backend.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/twinlight/backend_modern)
install(FILES ${PROJECT_SOURCE_DIR}/backend_legacy/legacy_backend.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/twinlight/backend_legacy)
install(FILES ${PROJECT_SOURCE_DIR}/platforms/context/gl_context.hpp
              ${PROJECT_SOURCE_DIR}/platforms/context/session.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/twinlight/platforms/context)
install(FILES ${PROJECT_SOURCE_DIR}/platforms/include/twinlight/twinlight.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/twinlight)

install(EXPORT twinlightTargets NAMESPACE twinlight:: DESTINATION ${twinlight_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/twinlightConfig.cmake.in
  ${PROJECT_BINARY_DIR}/twinlightConfig.cmake INSTALL_DESTINATION ${twinlight_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/twinlightConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/twinlightConfig.cmake ${PROJECT_BINARY_DIR}/twinlightConfigVersion.cmake
        DESTINATION ${twinlight_cmake_dir})
