// aov.hpp: the AOVs a frame can carry (docs/aovs.md), as an enum and a set of them. Names are
// text only at the edges: the command line parses them once, files are written under them.
#pragma once

#include <bitset>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <vector>

namespace twinlight::core {

enum class AovId : uint8_t {
  kAo,               // obscurance after the bilateral filter (modern, with SSAO)
  kAoRaw,            // the same before the filter
  kAoReference,      // the estimator's dense limit (modern, on request)
  kAoTruth,          // ray-cast volumetric obscurance (core/reference, on the CPU)
  kShadow,           // sun visibility after the filter (1 lit, 0 shadowed)
  kShadowRaw,        // the same before the filter (modern)
  kShadowReference,  // rays toward the sun (core/reference, on the CPU)
  kVolume,           // the ambient-volume blend (0 light rig, 1 dark rig)
  kAmbient,          // SH ambient irradiance / pi, linear RGB
  kDirect,           // the sun term I c max(0, n.l), linear RGB, before the shadow
  kNormal,           // view-space unit normal
  kDepth,            // linear view depth in metres (0: background)
};
inline constexpr int kAovCount = 12;

std::string_view aov_name(AovId id);
std::optional<AovId> parse_aov(std::string_view name);  // nullopt for an unknown name
int aov_channels(AovId id);                             // 1 or 3
const std::vector<AovId>& all_aovs();                   // in enum order

// The SSAO family: ao, ao_raw, ao_reference, ao_truth.
bool is_ao(AovId id);

// A set of AOVs, iterated in enum order.
class AovSet {
 public:
  AovSet() = default;
  AovSet(std::initializer_list<AovId> ids) {
    for (AovId id : ids) add(id);
  }
  static AovSet all() {
    AovSet s;
    s.bits_.set();
    return s;
  }
  AovSet& add(AovId id) {
    bits_.set(size_t(id));
    return *this;
  }
  AovSet& remove(AovId id) {
    bits_.reset(size_t(id));
    return *this;
  }
  bool has(AovId id) const { return bits_.test(size_t(id)); }
  bool empty() const { return bits_.none(); }
  size_t size() const { return bits_.count(); }
  bool contains(const AovSet& other) const { return (other.bits_ & ~bits_).none(); }
  AovSet operator|(const AovSet& o) const { return AovSet(bits_ | o.bits_); }
  AovSet operator&(const AovSet& o) const { return AovSet(bits_ & o.bits_); }
  AovSet operator-(const AovSet& o) const { return AovSet(bits_ & ~o.bits_); }
  bool operator==(const AovSet& o) const { return bits_ == o.bits_; }
  std::vector<AovId> ids() const {
    std::vector<AovId> v;
    for (int i = 0; i < kAovCount; ++i)
      if (bits_.test(size_t(i))) v.push_back(AovId(i));
    return v;
  }

 private:
  explicit AovSet(std::bitset<kAovCount> b) : bits_(b) {}
  std::bitset<kAovCount> bits_;
};

}  // namespace twinlight::core
