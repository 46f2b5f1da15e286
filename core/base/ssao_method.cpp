#include "core/base/ssao_method.hpp"

namespace twinlight::core {

std::string_view ssao_method_name(SsaoMethod m) {
  switch (m) {
    case SsaoMethod::kVolumetric: return "vo";
    case SsaoMethod::kPoints: return "points";
    case SsaoMethod::kHorizon: return "horizon";
    case SsaoMethod::kVolumetricPlain: return "vo_plain";
    case SsaoMethod::kOff: break;
  }
  return "off";
}

std::optional<SsaoMethod> parse_ssao_method(std::string_view name) {
  for (SsaoMethod m : {SsaoMethod::kOff, SsaoMethod::kVolumetric, SsaoMethod::kPoints,
                       SsaoMethod::kHorizon, SsaoMethod::kVolumetricPlain}) {
    if (ssao_method_name(m) == name) return m;
  }
  return std::nullopt;
}

}  // namespace twinlight::core
