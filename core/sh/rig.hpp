// rig.hpp: from an artist's light rig (axis lights, extra lights, or radiance SH) to ambient SH,
// in world space or, per frame, in view space as the talk does: transform the rig's lights into
// view space and re-project them (SH rotation only where the rig came as coefficients).
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "core/base/scene.hpp"
#include "core/sh/sh.hpp"

namespace twinlight::core {

// The unit direction of axis light `axis` (RigDesc::kPosX ...).
glm::vec3 rig_axis_direction(int axis);

// The rig's exact ambient for a normal: sum of I c max(0, n.l). For an sh9_radiance rig there is
// no closed form, so this is its SH evaluation.
glm::vec3 rig_exact_ambient(const RigDesc& rig, const glm::vec3& n);

// Ambient SH of the rig with every direction multiplied by `rotation` first (identity: world).
Sh9 rig_to_sh(const RigDesc& rig, const glm::mat3& rotation = glm::mat3(1.0f));

// The bound on |sh_eval(rig_to_sh(rig), n) - rig_exact_ambient(rig, n)| per channel:
// kClampedCosineMaxError times the sum of |radiance| over the rig's lights (triangle inequality).
glm::vec3 rig_truncation_bound(const RigDesc& rig);

}  // namespace twinlight::core
