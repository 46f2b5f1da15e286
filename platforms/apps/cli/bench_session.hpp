// bench_session.hpp: the opening that `bench`, `bench --shadow-compare` and `bench --ssao-compare`
// share: --size, --frames and --ssao checked, the scene loaded, a session opened (the modern
// backend required where the comparison is the modern path's), its reason printed.
#pragma once

#include <utility>

#include "core/base/error.hpp"
#include "core/base/scene.hpp"
#include "core/ssao/ssao_plan.hpp"
#include "platforms/apps/cli/common.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::cli {

struct BenchSession {
  std::pair<int, int> size;
  core::SsaoMethod ssao = core::SsaoMethod::kOff;
  core::Scene scene;
  platform::Session session;
};

// `modern_only`: null, or the error's text when the backend opened is not the modern one.
// `camera_path`: the scene must have a camera_path (bench --path), checked before a session opens.
core::Result<BenchSession> open_bench_session(const SessionOptions& o, int frames,
                                              const char* modern_only = nullptr,
                                              bool camera_path = false);

}  // namespace twinlight::cli
