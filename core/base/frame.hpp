// frame.hpp: what a backend hands back: the tone-mapped colour and the linear float AOVs of
// DESIGN.md ("Outputs"). Row 0 is the top of the picture in every buffer here.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace core {

struct Aov {
  int channels = 1;
  std::vector<float> data;  // width * height * channels
};

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> color;  // RGBA8, sRGB-encoded
  std::map<std::string, Aov> aovs;
  std::map<std::string, double> pass_ms;  // per pass, when the request asked for timing
  // What the backend counted (draws culled by occlusion queries, ...), by name.
  std::map<std::string, double> counters;
};

// The AOVs of DESIGN.md with their channel counts.
int aov_channels(const std::string& name);  // 0 for an unknown name
const std::vector<std::string>& all_aov_names();

}  // namespace core
