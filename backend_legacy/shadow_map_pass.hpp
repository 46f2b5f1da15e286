// shadow_map_pass.hpp: the fixed-function path's depth maps (GL 1.4 core: depth textures,
// GL_COMPARE_R_TO_TEXTURE, eye-linear texgen; no framebuffer objects). Each map is rendered into
// the default framebuffer's depth buffer and copied into a depth texture by glCopyTexSubImage2D;
// a map larger than the framebuffer is rendered in square tiles, each through a tile matrix in
// front of the plan's projection. Two maps:
//   sun:  the one map core fits to the view (core/shadows/legacy_shadow_fit.hpp), every object that
//         keeps its own list and the depth batches core kept for it (plan.legacy_batches.sun_map), front
//         faces culled and a slope-scaled polygon offset (the depth bias of this path);
//   drop: the main character alone seen straight down through its drop-shadow box
//         (core/shadows/drop_shadow.hpp); it is no receiver of its own (shadow_passes.hpp).
// Looked up with hardware compare (LEQUAL, GL_LINEAR: 2x2 filtered compare where the driver
// offers it) and a border of depth 1, so that everything outside a map reads lit.
#pragma once

#include <array>
#include <functional>

#include <glm/glm.hpp>

#include "backend_legacy/display_lists.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

class ShadowMaps {
 public:
  explicit ShadowMaps(Gl14Device& d) : d_(d) {}
  ~ShadowMaps();
  ShadowMaps(const ShadowMaps&) = delete;
  ShadowMaps& operator=(const ShadowMaps&) = delete;
  // Both render over the framebuffer's contents: call them before the colour pass.
  void render_sun(const core::FramePlan& plan, const DisplayLists& lists, int fb_w, int fb_h);
  void render_drop(const core::FramePlan& plan, const DisplayLists& lists, int fb_w, int fb_h);
  GLuint sun() const { return sun_; }
  GLuint drop() const { return drop_; }

 private:
  GLuint ensure(GLuint& tex, int& size, int want);
  // `each(draw, tile_clip_from_world)` calls draw(display list, model) for every caster of a tile.
  using Draw = std::function<void(GLuint, const glm::mat4&)>;
  void render(const glm::mat4& world_to_clip, int size,
              const std::function<void(const Draw&, const glm::mat4&)>& each,
              int fb_w, int fb_h, GLenum cull, float factor, float units);
  Gl14Device& d_;
  GLuint sun_ = 0, drop_ = 0;
  int sun_size_ = 0, drop_size_ = 0;
};

// On `unit`: `tex` with hardware depth compare, looked up by eye-linear texgen on S, T, R, Q
// from `planes` (eye-space rows of the map's [0, 1]^3 coordinates, given under an identity
// modelview); `r_bias` is subtracted from R (a receiver this much deeper still reads lit).
void bind_shadow_lookup(Gl14Device& d, int unit, GLuint tex, const std::array<glm::vec4, 4>& planes,
                        float r_bias);
void unbind_shadow_lookup(Gl14Device& d, int unit);

}  // namespace twinlight::legacy
