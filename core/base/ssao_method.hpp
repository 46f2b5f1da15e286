// ssao_method.hpp: which screen-space obscurance a frame draws (modern path; core/ssao). Here
// in base because a scene's settings choose it (settings.ssao.method).
#pragma once

#include <optional>
#include <string_view>

namespace twinlight::core {

// kVolumetric: the talk's line integrals with paired samples, each line's occupied share taken
// between the front depth and the back-face depth (vo, the default). kVolumetricPlain: the talk's
// rule as it stands, occupied from the front depth on (vo_plain). kPoints: the classic rival, 16
// points in the sphere each fully occluded or not. kHorizon: a rival in the style of GTAO (Jimenez
// et al. 2016). kOff: none.
enum class SsaoMethod { kOff, kVolumetric, kPoints, kHorizon, kVolumetricPlain };

// "vo", "points", "horizon", "vo_plain", "off".
std::string_view ssao_method_name(SsaoMethod m);
std::optional<SsaoMethod> parse_ssao_method(std::string_view name);  // nullopt if unknown

}  // namespace twinlight::core
