// rig_presets.hpp: four light rigs standing for the talk's four lighting types, which gameplay
// (and the player) switched between. Switching or blending them is only a change of the SH in the
// FramePlan (PlanSettings::light_blend): no backend does any extra work for it.
#pragma once

#include <string>
#include <vector>

#include "core/base/scene.hpp"

namespace twinlight::core {

struct RigPreset {
  std::string name;  // "day", "dusk", "night", "overcast"
  RigDesc rig;
};

// The day rig, builtin:default's light rig: a blue sky above, warm bounce from the sides, and a
// NEGATIVE light from below (-y), as the talk's artists used to darken the undersides.
RigDesc day_rig();

const std::vector<RigPreset>& rig_presets();
const RigDesc* find_rig_preset(const std::string& name);  // nullptr when unknown

}  // namespace twinlight::core
