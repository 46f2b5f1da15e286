// draw_item.hpp: one object as a frame draws it: its matrices, material and visibility, written
// by plan_frame (core/plan/frame_plan.hpp) and read by the shadow plan and both backends.
#pragma once

#include <glm/glm.hpp>

namespace twinlight::core {

struct DrawItem {
  // User-provided, so that a vector of them (one per object, every frame) is not zeroed before
  // the member initialisers run. The matrices start as identities.
  DrawItem() : model(1.0f), model_view(1.0f), normal_view(1.0f), query_box_view(1.0f) {}
  // For plan_frame's loop over every object, which writes the matrices itself: they are left
  // unset here. Four dead 64-byte stores per object were a third of planning 10k objects.
  struct Unset {};
  explicit DrawItem(Unset) {}
  int object = 0;
  int mesh = 0;
  glm::mat4 model;
  glm::mat4 model_view;
  glm::mat3 normal_view;  // inverse transpose of model_view's 3x3
  glm::vec3 albedo{0.8f};
  int texture = -1;  // base colour, index into *FramePlan::textures (multiplies albedo), or -1
  bool shadow_cookie = false;  // baked to the near plane of every shadow map (Object)
  // Main-camera culling (PlanSettings::main_contribution_px): false, the main view's passes skip
  // it; shadow passes use their own lists.
  bool main_visible = true;
  // The occlusion query's box: the unit cube [-1, 1]^3 to view space (the world bounds, grown by
  // 1 % and 1 cm so that the box never lies behind its own surface), and whether to query at all
  // (not when the camera's near plane could cut the box: then it is taken as visible).
  glm::mat4 query_box_view;
  bool query = false;
  // A cheap, large surface (few triangles for its world box's area, kOccluderTrianglesPerM2):
  // under Hi-Z culling the depth pre-pass draws these first, builds the pyramid from them, and
  // draws the rest only where that pyramid does not hide them.
  bool occluder = false;
};

// Triangles a square metre of a draw's world-box surface, at most, for it to be an occluder: a
// house's box (12 triangles over some 300 m^2) is one; a tree's crown (168 over 47) is not.
inline constexpr float kOccluderTrianglesPerM2 = 1.0f;

}  // namespace twinlight::core
