# core: the math and the data, with no GL (docs/architecture.md). One static library a folder;
# only scene_io and reference link OpenImageIO, and only reference links Embree.
function(twinlight_core_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(twinlight_${name} STATIC ${sources})
  add_library(twinlight::${name} ALIAS twinlight_${name})
  target_include_directories(twinlight_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                       $<INSTALL_INTERFACE:include/twinlight>)
  set_target_properties(twinlight_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
endfunction()

twinlight_core_library(base)       # errors, frames, the scene model, view space, culling
twinlight_core_library(sh)         # SH, rigs and presets, the sphere table, volumes, tone map
twinlight_core_library(ssao)       # the obscurance pattern and its per-frame plan
twinlight_core_library(shadows)    # cascades, caster lists and cache, drop shadow, legacy fit
twinlight_core_library(plan)       # FramePlan and the Backend interface both backends implement
twinlight_core_library(scene_io)   # builtin scenes, scene files, glTF, textures, image files
twinlight_core_library(reference)  # ground truths and the comparison metrics

target_link_libraries(twinlight_base PUBLIC glm::glm)
target_link_libraries(twinlight_sh PUBLIC twinlight_base)
target_link_libraries(twinlight_ssao PUBLIC twinlight_base PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(twinlight_shadows PUBLIC twinlight_base)
target_link_libraries(twinlight_plan PUBLIC twinlight_sh twinlight_ssao twinlight_shadows)
target_link_libraries(twinlight_scene_io PUBLIC twinlight_sh
                      PRIVATE nlohmann_json::nlohmann_json PkgConfig::OIIO Threads::Threads)
find_package(embree 3 REQUIRED)
target_link_libraries(twinlight_reference PUBLIC twinlight_plan
                      PRIVATE PkgConfig::OIIO embree Threads::Threads)

# The culling loops are written for the vectoriser (base/culling.hpp), and plan_frame's per-draw
# and per-vertex loops, the bounds cache's check of every object and the lookup-table bake run
# every frame: -O3 even in RelWithDebInfo.
set_source_files_properties(base/culling.cpp base/object_bounds_cache.cpp plan/frame_plan.cpp
                            sh/sphere_lut.cpp sh/sun_cube.cpp sh/volume.cpp
                            PROPERTIES COMPILE_OPTIONS -O3)

# twinlight::core: all of core an application needs to load a scene and plan its frames.
add_library(twinlight_core INTERFACE)
add_library(twinlight::core ALIAS twinlight_core)
target_link_libraries(twinlight_core INTERFACE twinlight_plan twinlight_scene_io)
set_target_properties(twinlight_core PROPERTIES EXPORT_NAME core)

# core must never see a GL header: fail the build if a source includes one.
add_custom_target(core_has_no_gl ALL
  COMMAND ! grep -rnE "include[[:space:]]*[<\"](GL|EGL|GLES|glad|KHR)/" ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "checking that core includes no GL header" VERBATIM)
