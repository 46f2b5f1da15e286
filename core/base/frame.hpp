// frame.hpp: what a backend hands back: the tone-mapped colour and the linear float AOVs of
// docs/aovs.md. Row 0 is the top of the picture in every buffer here.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/base/aov.hpp"
#include "core/base/pass.hpp"

namespace twinlight::core {

struct Aov {
  int channels = 1;
  std::vector<float> data;  // width * height * channels
};

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> color;  // RGBA8, sRGB-encoded
  std::map<AovId, Aov> aovs;
  std::map<Pass, double> pass_ms;  // per pass, when the request asked for timing
  // What the backend counted (draws culled by occlusion queries, ...), by name.
  std::map<std::string, double> counters;
};

}  // namespace twinlight::core
