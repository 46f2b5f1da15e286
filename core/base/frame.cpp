#include "core/frame.hpp"

namespace core {

const std::vector<std::string>& all_aov_names() {
  static const std::vector<std::string> names = {
      "ao",     "ao_raw",  "ao_reference", "ao_truth", "shadow", "shadow_raw", "shadow_reference",
      "volume", "ambient", "direct",       "normal",   "depth"};
  return names;
}

int aov_channels(const std::string& name) {
  if (name == "ambient" || name == "direct" || name == "normal") return 3;
  for (const std::string& n : all_aov_names()) {
    if (n == name) return 1;
  }
  return 0;
}

}  // namespace core
