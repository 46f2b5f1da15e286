// ssao_compare.hpp: `twinlight bench --ssao-compare`: the SSAO figures of docs/ssao.md in one process. The
// methods off (the baseline), vo, points and horizon run on the same scene, their timed frames
// interleaved round-robin so that the machine's load falls on all alike; then one frame each gives
// ao_raw and ao, measured against the ray-cast references of the same depth buffer: ao_truth
// (volumetric, core/reference/ao_truth.hpp) for vo and points, ao_cosine_truth (cosine-weighted visibility
// within R, core/reference/ao_cosine_truth.hpp) for horizon, which estimates that and not volume. Prints a
// table, writes the JSON and, with a path, a PNG plot of RMSE against milliseconds.
#pragma once

#include <string>

#include "platforms/apps/cli/common.hpp"

namespace twinlight::cli {

struct SsaoCompareOptions {
  int frames = 60;         // timed frames per method, after 3 warm-up frames each
  int truth_samples = 256;  // per pixel, for both references
  std::string json, plot;  // output paths; empty: not written
  float connect = 0.0f;    // core::SsaoPlan::connect for vo (0: the plain pair rule)
};

int run_ssao_compare(const SessionOptions& session, const SsaoCompareOptions& o);

}  // namespace twinlight::cli
