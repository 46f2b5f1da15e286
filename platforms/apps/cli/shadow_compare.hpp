// shadow_compare.hpp: `twinlight bench --shadow-compare`: 512 against 2048 against the reference, in one process.
// The sun's cascades at 512x512 (the talk's low resolution) and at 2048x2048 on the same scene,
// their timed frames interleaved round-robin so that the machine's load falls on both alike; the
// cost is the sum of the shadow passes' medians (shadow_cascade_N + shadow_mask). Then one frame
// each gives the filtered `shadow` AOV, measured against core::shadow_reference (rays toward the
// sun, Embree) over the pixels where the backend and the rays see the same surface (depth within
// 0.5 %): the mean absolute error and the share of pixels on the wrong side of 0.5, in percent.
#pragma once

#include <string>

#include "platforms/apps/cli/common.hpp"

namespace twinlight::cli {

struct ShadowCompareOptions {
  int frames = 30;  // timed frames per resolution, after 3 warm-up frames each
  std::string json;
};

int run_shadow_compare(const SessionOptions& session, const ShadowCompareOptions& o);

}  // namespace twinlight::cli
