#include "core/base/frame.hpp"

#include <array>

namespace twinlight::core {
namespace {

constexpr std::array<std::string_view, kAovCount> kAovNames = {
    "ao",     "ao_raw",  "ao_reference", "ao_truth", "shadow", "shadow_raw", "shadow_reference",
    "volume", "ambient", "direct",       "normal",   "depth"};

constexpr std::array<std::string_view, 22> kPassNames = {
    "depth",            "occlusion_queries", "volumes",          "ssao",
    "bilateral",        "ssao_reference",    "shadow_cascade_1", "shadow_cascade_2",
    "shadow_cascade_3", "shadow_cascade_4",  "shadow_cascade_5", "shadow_cascade_6",
    "shadow_cascade_7", "shadow_cascade_8",  "shadow_mask",      "sun_map",
    "drop_shadow",      "main",              "readback",         "aovs",
    "depth_back",       "hiz"};
static_assert(size_t(Pass::kHiZ) + 1 == kPassNames.size());

}  // namespace

std::string_view aov_name(AovId id) { return kAovNames[size_t(id)]; }

std::optional<AovId> parse_aov(std::string_view name) {
  for (size_t i = 0; i < kAovNames.size(); ++i) {
    if (kAovNames[i] == name) return AovId(i);
  }
  return std::nullopt;
}

int aov_channels(AovId id) {
  return id == AovId::kAmbient || id == AovId::kDirect || id == AovId::kNormal ? 3 : 1;
}

const std::vector<AovId>& all_aovs() {
  static const std::vector<AovId> ids = [] {
    std::vector<AovId> v;
    for (int i = 0; i < kAovCount; ++i) v.push_back(AovId(i));
    return v;
  }();
  return ids;
}

bool is_ao(AovId id) {
  return id == AovId::kAo || id == AovId::kAoRaw || id == AovId::kAoReference ||
         id == AovId::kAoTruth;
}

std::string_view pass_name(Pass p) { return kPassNames[size_t(p)]; }

}  // namespace twinlight::core
