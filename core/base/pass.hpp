// pass.hpp: the passes a backend times (Frame::pass_ms). The names are what bench JSON and the
// report print.
#pragma once

#include <cstdint>
#include <string_view>

namespace twinlight::core {

enum class Pass : uint8_t {
  kDepth,             // modern: the depth pre-pass
  kOcclusionQueries,  // modern: one query per main draw after the pre-pass
  kVolumes,           // modern: ambient-volume proxies into the blend buffer
  kSsao,              // modern: line-integral obscurance
  kBilateral,         // modern: the 5x5 cross-bilateral filter (AO and shadows)
  kSsaoReference,     // modern: the dense ao_reference
  kShadowCascade1,    // modern: cascade k is kShadowCascade1 + k (up to kMaxCascades)
  kShadowCascade2,
  kShadowCascade3,
  kShadowCascade4,
  kShadowCascade5,
  kShadowCascade6,
  kShadowCascade7,
  kShadowCascade8,
  kShadowMask,  // modern: PCF over the cascades into the mask
  kSunMap,      // legacy: the one sun shadow map (tiles of the framebuffer)
  kDropShadow,  // both: the box under the hero
  kMain,        // both: the lit colour pass
  kReadback,    // both: colour back to the CPU
  kAovs,        // legacy: one pass per AOV, read back
  kDepthBack,   // modern: the back-face depth layer for vo (SsaoPlan::back_faces)
  kHiZ,         // modern: the Hi-Z pyramid and the compute pass culling the main draws against it
};

std::string_view pass_name(Pass p);
inline Pass shadow_cascade_pass(int cascade) { return Pass(int(Pass::kShadowCascade1) + cascade); }

}  // namespace twinlight::core
