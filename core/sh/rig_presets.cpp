#include "core/sh/rig_presets.hpp"

#include <glm/geometric.hpp>

namespace twinlight::core {
namespace {

RigDesc axes(glm::vec3 px, glm::vec3 nx, glm::vec3 py, glm::vec3 ny, glm::vec3 pz, glm::vec3 nz) {
  RigDesc r;
  r.axes = {px, nx, py, ny, pz, nz};
  return r;
}

}  // namespace

RigDesc day_rig() {
  RigDesc l;
  l.axes[RigDesc::kPosY] = {0.42f, 0.48f, 0.62f};
  l.axes[RigDesc::kNegY] = {-0.10f, -0.09f, -0.08f};
  l.axes[RigDesc::kPosX] = {0.22f, 0.19f, 0.16f};
  l.axes[RigDesc::kNegX] = {0.16f, 0.16f, 0.18f};
  l.axes[RigDesc::kPosZ] = {0.20f, 0.18f, 0.16f};
  l.axes[RigDesc::kNegZ] = {0.14f, 0.15f, 0.18f};
  l.lights.push_back({glm::normalize(glm::vec3(-0.5f, 0.3f, 0.8f)), {1.0f, 0.85f, 0.7f}, 0.15f});
  return l;
}

const std::vector<RigPreset>& rig_presets() {
  static const std::vector<RigPreset> presets = [] {
    std::vector<RigPreset> p;
    p.push_back({"day", day_rig()});
    // Dusk: a warm low sky from +x, cool from the rest, the artists' negative light below.
    p.push_back(
        {"dusk", axes({0.45f, 0.25f, 0.12f}, {0.08f, 0.08f, 0.14f}, {0.22f, 0.18f, 0.22f},
                      {-0.06f, -0.05f, -0.04f}, {0.12f, 0.09f, 0.08f}, {0.07f, 0.07f, 0.10f})});
    // Night: dim and blue, with a stronger negative light that sinks the undersides.
    p.push_back(
        {"night", axes({0.04f, 0.05f, 0.09f}, {0.04f, 0.05f, 0.09f}, {0.08f, 0.10f, 0.20f},
                       {-0.05f, -0.05f, -0.06f}, {0.04f, 0.05f, 0.09f}, {0.04f, 0.05f, 0.09f})});
    // Overcast: nearly uniform grey light.
    p.push_back({"overcast", axes(glm::vec3(0.28f), glm::vec3(0.28f), glm::vec3(0.40f),
                                  glm::vec3(0.18f), glm::vec3(0.28f), glm::vec3(0.28f))});
    return p;
  }();
  return presets;
}

const RigDesc* find_rig_preset(const std::string& name) {
  for (const RigPreset& p : rig_presets()) {
    if (p.name == name) return &p.rig;
  }
  return nullptr;
}

}  // namespace twinlight::core
