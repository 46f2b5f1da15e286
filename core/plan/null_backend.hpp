// null_backend.hpp: a Backend that draws nothing. It takes a FramePlan, checks it as a GL backend
// would (size, target, AOVs), records what each pass would draw, and hands back a Frame of the
// plan's size: black colour, and each requested AOV at its background value. The command line,
// bench and report run on it without GL (sokol_gfx's dummy backend, Filament's Noop driver).
#pragma once

#include <memory>
#include <vector>

#include "core/plan/backend.hpp"

namespace twinlight::core {

// What one frame would have drawn, pass by pass.
struct NullFrameRecord {
  int width = 0, height = 0;
  int main_draws = 0;              // draws the main view keeps (DrawItem::main_visible)
  int occlusion_queries = 0;       // draws that would be queried (modern plans)
  int hiz_tested = 0;              // draws whose box Hi-Z would test (modern plans)
  std::vector<int> cascade_draws;  // casters per cascade (modern plans)
  int volumes = 0;                 // volume proxies (modern) or blended draws (legacy)
  bool ssao = false, drop_shadow = false, legacy_sun_map = false;
  AovSet aovs;                     // what the request asked for
};

class NullBackend final : public Backend {
 public:
  BackendKind kind() const override { return BackendKind::kNull; }
  // Every AOV a GL backend makes (the CPU truths, ao_truth and shadow_reference, are no backend's).
  AovSet supported_aovs() const override;
  std::string timing_method() const override { return "none (null backend)"; }
  Result<Frame> render(const FramePlan& plan, const FrameRequest& request) override;

  const std::vector<NullFrameRecord>& frames() const { return frames_; }

 private:
  std::vector<NullFrameRecord> frames_;
};

std::unique_ptr<Backend> create_null_backend();

}  // namespace twinlight::core
