// pcf_taps.hpp: percentage-closer filtering of the sun map in one fixed-function pass. The same
// depth texture sits on units first .. first+n-1, each under its own eye-linear texgen planes from core
// (LegacyShadowPlan::tap_planes: the map's coordinates moved by the tap's offset), each a 2x2
// filtered hardware compare. The combiners keep a running mean in RGB and alpha both:
//   unit 0: the first compare;  unit k: INTERPOLATE(compare k, previous, 1 / (k + 1)).
// Two taps by default (core's LegacyShadowSettings::pcf_taps says why: on llvmpipe a third
// shadow unit made the sun pass 5 ms dearer).
// After unit n - 1, RGB and alpha hold the mean of the n taps: the sun's visibility.
#pragma once

#include "backend_legacy/shadow_map_pass.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

// Where the running mean goes: RGB and alpha (the sun pass, whose blender reads alpha), or alpha
// alone with RGB passed through from the unit before the taps (the one-pass lit chain).
enum class PcfInto { kRgbAndAlpha, kAlpha };
// Sets up the taps on units [first_unit, first_unit + n) and returns n (0 when the plan has no
// sun map).
int bind_pcf_taps(Gl14Device& d, const core::FramePlan& plan, const ShadowMaps& maps,
                  int first_unit = 0, PcfInto into = PcfInto::kRgbAndAlpha);
void unbind_pcf_taps(Gl14Device& d, int taps, int first_unit = 0);

}  // namespace twinlight::legacy
