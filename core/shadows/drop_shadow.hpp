// drop_shadow.hpp: the main character's drop shadow, as the talk builds it: find the ground and
// its normal under the node by one ray cast straight down, stand a box of the artist's width x
// width x height on that point, and project the node's depth straight down inside it. Receivers
// outside the box's thickness (its height, plus the slack a sloped ground needs under the
// footprint) are rejected, so a pit below or a wall the box clips is not painted. The box's
// numbers live here, on the CPU; backends only draw them (docs/architecture.md, "The one rule").
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/scene.hpp"

namespace twinlight::core {

struct GroundHit {
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit, facing up
  int object = -1;                     // the object hit
};

// Straight down from just above `object`'s lowest point (its world bounds' centre in x and z),
// against every other object's triangles (the CPU mesh data): the highest surface below.
std::optional<GroundHit> find_ground(const Scene& scene, int object);

struct DropShadowBox {
  int caster = -1;  // the node's object index
  GroundHit ground;
  float width = 0.8f, height = 2.0f;
  float bottom_y = 0.0f, top_y = 0.0f;  // the thickness range, world y
  // World -> the box's clip space: a straight-down orthographic projection whose [-1, 1]^3 is
  // the box (x: world +X, y: world -Z, depth: top of the box -1 to its bottom +1).
  glm::mat4 world_to_box{1.0f};
};

// Metres the box reaches below the ground point on flat ground (contact tolerance).
inline constexpr float kDropShadowBelow = 0.05f;

// nullopt when the node is missing or nothing lies under it.
std::optional<DropShadowBox> build_drop_shadow_box(const Scene& scene, const DropShadowDesc& desc);

// What a backend needs to draw it this frame (FramePlan::drop_shadow).
struct DropShadowPlan {
  bool enabled = false;
  DropShadowBox box;
  int caster_mesh = -1;          // what is rendered from above: the node's mesh...
  glm::mat4 caster_model{1.0f};  // ...placed in the world
  std::vector<int> receivers;    // objects whose bounds meet the box, the caster left out
                                 // (ascending object indices)
  int resolution = 128;          // the straight-down depth map, texels a side
  float strength = 0.6f;     // the share of the light it removes in the colour (ambient included,
                             // so that it shows inside world shadow: the talk's platforming cue)
  float depth_bias = 0.02f;  // metres: a receiver this close below the caster's depth is lit
  glm::mat4 view_to_box{1.0f};               // view space -> the box's clip space
  glm::mat4 box_model_view{1.0f};            // the unit cube [-1, 1]^3 -> the box, in view space
  std::array<glm::vec4, 4> texgen_planes{};  // eye space -> [0, 1]^3 map coords (S, T, R, Q)
  glm::vec4 clip_bottom_view{0.0f}, clip_top_view{0.0f};  // eye planes, >= 0 inside the thickness
  // The pixels the box can darken, [x0, y0) to [x1, y1) in window coordinates (origin bottom
  // left), for a scissor: outside them every receiver reads the map's lit border. The box grown
  // by two map texels (the filter's reach), projected; the whole frame when a corner of it lies
  // behind the camera's near plane.
  glm::ivec4 screen_rect{0};
};

DropShadowPlan plan_drop_shadow(const Scene& scene, const glm::mat4& view);

// DropShadowPlan::screen_rect for a frame of `width` x `height` seen through `projection`.
glm::ivec4 drop_shadow_screen_rect(const DropShadowPlan& p, const glm::mat4& projection,
                                   int width, int height);

// Rows of `m` as eye-linear texgen planes (S, T, R, Q).
std::array<glm::vec4, 4> matrix_rows(const glm::mat4& m);
// The [-1, 1] -> [0, 1] bias of a projective texture lookup.
glm::mat4 texture_bias();

}  // namespace twinlight::core
