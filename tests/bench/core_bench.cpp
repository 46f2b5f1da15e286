// core_bench: Google Benchmark for the CPU side of a frame (what `plan_ms` in twinlight bench
// adds up). Speed is measured here, never asserted in a test. Run: build/default/tests/core_bench
#include <benchmark/benchmark.h>

#include "core/builtin_scene.hpp"
#include "core/frame_plan.hpp"
#include "core/rig.hpp"
#include "core/sphere_lut.hpp"

namespace {

const core::Scene& scene() {
  static const core::Scene s = core::make_builtin_scene("default").value();
  return s;
}

void BM_rig_to_view_space_sh(benchmark::State& state) {
  const glm::mat3 r(core::plan_frame(scene(), scene().camera, {}).view);
  for (auto _ : state) benchmark::DoNotOptimize(core::rig_to_sh(scene().light_rig, r));
}
BENCHMARK(BM_rig_to_view_space_sh);

void BM_sh_rotate(benchmark::State& state) {
  const core::Sh9 c = core::rig_to_sh(scene().light_rig);
  const glm::mat3 r(core::plan_frame(scene(), scene().camera, {}).view);
  for (auto _ : state) benchmark::DoNotOptimize(core::sh_rotate(c, r));
}
BENCHMARK(BM_sh_rotate);

void BM_bake_sphere_table(benchmark::State& state) {
  const core::Sh9 c = core::rig_to_sh(scene().light_rig);
  for (auto _ : state)
    benchmark::DoNotOptimize(core::bake_sphere_lut_range(c, int(state.range(0))));
}
BENCHMARK(BM_bake_sphere_table)->Arg(32)->Arg(64)->Arg(128);

void BM_plan_frame_default(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(core::plan_frame(scene(), scene().camera, {}));
}
BENCHMARK(BM_plan_frame_default);

}  // namespace

BENCHMARK_MAIN();
