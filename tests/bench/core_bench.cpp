// core_bench: Google Benchmark for the CPU side of a frame (what `plan_ms` in twinlight bench
// adds up). Speed is measured here, never asserted in a test. Run: build/default/tests/core_bench
#include <benchmark/benchmark.h>

#include "core/scene_io/builtin_scene.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/sh/environment.hpp"
#include "core/sh/rig.hpp"
#include "core/sh/sphere_lut.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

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

// --- culling (core/base/culling.hpp) and shadow planning: the throughput figures of docs/performance.md -----------
// items_per_second is sphere-frustum (box-frustum) tests per second on one core: objects times
// the 6 planes of a frustum count as one test per object. Bounds: builtin:town for 10k objects,
// synthetic (uniform in a 2 km square) for 1M.
}  // namespace

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/culling.hpp"
#include "core/plan/plan_cache.hpp"

namespace {

const core::Scene& town_10k() {
  // builtin:town has 27+ objects a block: 371 blocks give just over 10k objects.
  static const core::Scene s = core::make_builtin_scene("town?blocks=371").value();
  return s;
}

core::BoundsSoA synthetic_bounds(size_t n) {
  core::BoundsSoA b;
  b.reserve(n);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1000.0f, 1000.0f), e(0.1f, 4.0f);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 c(u(rng), 0.02f * u(rng), u(rng)), h(e(rng), e(rng), e(rng));
    b.push({c - h, c + h});
  }
  return b;
}

const core::BoundsSoA& bounds_for(int64_t n) {
  static const core::BoundsSoA town = core::object_bounds(town_10k());
  static const core::BoundsSoA million = synthetic_bounds(1000000);
  return n <= 20000 ? town : million;
}

core::Frustum bench_frustum(int64_t n) {
  const core::Scene& s = town_10k();
  const core::FramePlan p = core::plan_frame(s, s.camera, {});
  if (n <= 20000) return core::frustum_from_matrix(p.view_projection);
  // 1M: a camera over the synthetic field that sees a share of it.
  core::Camera c;
  c.position = {0, 200, 0};
  c.target = {300, 0, 300};
  c.far = 1500;
  const core::FramePlan q = core::plan_frame(s, c, {});
  return core::frustum_from_matrix(q.view_projection);
}

// One frustum test over range(0) objects: items processed = tests run.
template <class Cull>
void bench_cull(benchmark::State& state, Cull cull) {
  const core::BoundsSoA& b = bounds_for(state.range(0));
  const core::Frustum f = bench_frustum(state.range(0));
  std::vector<uint8_t> keep(b.size());
  size_t kept = 0;
  for (auto _ : state) {
    std::fill(keep.begin(), keep.end(), 1);
    kept = cull(b, f, keep.data());
    benchmark::DoNotOptimize(keep.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(b.size()));
  state.counters["objects"] = double(b.size());
  state.counters["kept"] = double(kept);
}

void BM_sphere_frustum(benchmark::State& state) {
  bench_cull(state, core::cull_spheres);
}
BENCHMARK(BM_sphere_frustum)->Arg(10000)->Arg(1000000);

void BM_box_frustum(benchmark::State& state) {
  bench_cull(state, core::cull_boxes);
}
BENCHMARK(BM_box_frustum)->Arg(10000)->Arg(1000000);

const core::Scene& town_116k() {
  // The game's scale: 4,000 blocks, about 116k objects.
  static const core::Scene s = core::make_builtin_scene("town?blocks=4000").value();
  return s;
}

// plan_frame over a town, with shadows (3 cascades, alternation through a cache, as a running
// game plans it) or without; planned for both backends (0), for the modern one alone (1, what
// `twinlight render --backend modern` plans) and for the legacy one alone (2). The first frame,
// which fills the cache (the legacy batches, the bounds, the tables), is planned before the
// clock starts: what is timed is a running game's frame.
void bench_plan_town(benchmark::State& state, const core::Scene& s) {
  core::PlanSettings ps;
  ps.shadows.enabled = state.range(0) != 0;
  ps.target = core::PlanTarget(state.range(1));
  core::PlanCache cache;
  benchmark::DoNotOptimize(core::plan_frame(s, s.camera, ps, &cache));
  for (auto _ : state) benchmark::DoNotOptimize(core::plan_frame(s, s.camera, ps, &cache));
  state.counters["objects"] = double(s.objects.size());
}

// The same, with shadows, the camera turning half a degree left and right of the scene's camera
// on alternate frames: the view changes every frame, so the legacy lookup tables are baked every
// frame (the cache keeps them only while the view's rotation, the rigs and the sun stay the same).
void bench_plan_town_turning(benchmark::State& state, const core::Scene& s) {
  core::PlanSettings ps;
  ps.target = core::PlanTarget(state.range(0));
  core::PlanCache cache;
  core::Camera cameras[2] = {s.camera, s.camera};
  for (int k = 0; k < 2; ++k) {
    const glm::mat4 turn =
        glm::rotate(glm::mat4(1.0f), glm::radians(k ? 0.5f : -0.5f), glm::vec3(0, 1, 0));
    cameras[k].target =
        s.camera.position + glm::vec3(turn * glm::vec4(s.camera.target - s.camera.position, 0));
  }
  for (const core::Camera& c : cameras) benchmark::DoNotOptimize(core::plan_frame(s, c, ps, &cache));
  int frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(core::plan_frame(s, cameras[frame++ % 2], ps, &cache));
  }
  state.counters["objects"] = double(s.objects.size());
}

void BM_plan_frame_town_10k(benchmark::State& state) {
  bench_plan_town(state, town_10k());
}
BENCHMARK(BM_plan_frame_town_10k)
    ->ArgNames({"shadows", "target"})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({0, 0})
    ->Unit(benchmark::kMillisecond);

void BM_plan_frame_town_116k(benchmark::State& state) {
  bench_plan_town(state, town_116k());
}
BENCHMARK(BM_plan_frame_town_116k)
    ->ArgNames({"shadows", "target"})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond);

void BM_plan_frame_town_10k_turning(benchmark::State& state) {
  bench_plan_town_turning(state, town_10k());
}
BENCHMARK(BM_plan_frame_town_10k_turning)->ArgName("target")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_plan_frame_town_116k_turning(benchmark::State& state) {
  bench_plan_town_turning(state, town_116k());
}
BENCHMARK(BM_plan_frame_town_116k_turning)->ArgName("target")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// --- environment rigs (core/sh/environment.hpp): the least-squares SH9 of a lat-long map, a
// reduction over rows; the load-time goal is a 4k map (4096 x 2048) in under a second, decode
// included (the decode is OpenImageIO's and is not timed here).
void BM_environment_projection(benchmark::State& state) {
  const int w = int(state.range(0)), h = w / 2;
  std::vector<float> rgb(size_t(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) rgb[(size_t(y) * w + x) * 3 + c] = 0.2f + 0.8f * float(h - y) / h;
  const core::LatLongMap map{w, h, rgb};
  for (auto _ : state) benchmark::DoNotOptimize(core::project_latlong(map));
  state.counters["texels"] = double(w) * h;
}
BENCHMARK(BM_environment_projection)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
