// Occlusion culling of the main view, both ways (core::Occlusion): the talk's queries, issued
// after the depth pre-pass and read before the main pass, and the Hi-Z pyramid tested in a
// compute pass that writes the main pass's commands. A box hidden behind a wall is not drawn in
// the main pass, and the frame is the same, byte for byte, as the one drawn without culling; on
// builtin:default and on a town too, where Hi-Z finds no box the queries found visible.
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/mesh_builder.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 320, kH = 240;

core::Scene wall_scene() {
  core::Scene s = default_scene();
  s.meshes = {core::make_box({20.0f, 0.2f, 20.0f}), core::make_box({6.0f, 3.0f, 0.3f}),
              core::make_box(glm::vec3(1.0f))};
  s.objects.clear();
  s.volumes.clear();
  s.drop_shadow.reset();
  s.materials = {{"grey", glm::vec3(0.6f)}};
  auto at = [](glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); };
  s.objects.push_back({"floor", 0, 0, at({0, -0.1f, 0})});
  s.objects.push_back({"wall", 1, 0, at({0, 1.5f, 0})});
  s.objects.push_back({"hidden", 2, 0, at({0, 0.5f, -2.0f})});
  s.objects.push_back({"seen", 2, 0, at({2.0f, 0.5f, 2.5f})});
  s.camera.position = {0.0f, 1.4f, 7.0f};
  s.camera.target = {0.0f, 1.0f, 0.0f};
  s.camera.fov_y_deg = 50.0f;
  s.camera.near = 0.1f;
  s.camera.far = 60.0f;
  ++s.geometry_revision;
  return s;
}

struct Pair {
  core::Frame with, without;
};

// ssao: vo, and every AO AOV beside the others.
Pair render_both(const core::Scene& s, core::Occlusion with = core::Occlusion::kQueries,
                 bool ssao = false) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.occlusion = with;
  if (ssao) {
    ps.ssao = core::SsaoMethod::kVolumetric;
    ps.ssao_reference = true;
  }
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  std::vector<std::string> aovs = {"ambient", "direct", "depth", "normal", "shadow"};
  if (ssao) aovs.insert(aovs.end(), {"ao", "ao_raw", "ao_reference", "shadow_raw"});
  Pair r;
  r.with = render_or_fail(session, core::plan_frame(s, s.camera, ps), aovs);
  ps.occlusion = core::Occlusion::kOff;
  r.without = render_or_fail(session, core::plan_frame(s, s.camera, ps), aovs);
  return r;
}

// Something must be drawn for the equality to mean anything.
size_t covered(const core::Frame& f) {
  size_t n = 0;
  for (float d : f.aovs.at(core::AovId::kDepth).data) n += d > 0.0f;
  return n;
}

void expect_same(const Pair& p) {
  EXPECT_EQ(p.with.color, p.without.color);
  for (const auto& [name, aov] : p.without.aovs) {
    ASSERT_EQ(p.with.aovs.count(name), 1u) << core::aov_name(name);
    EXPECT_EQ(p.with.aovs.at(name).data, aov.data) << core::aov_name(name);
  }
}

TEST(OcclusionQueries, a_box_behind_a_wall_is_not_drawn_and_the_frame_is_unchanged) {
  const Pair p = render_both(wall_scene());
  ASSERT_EQ(p.with.counters.count("occluded"), 1u);
  std::printf("wall scene: %.0f queries, %.0f occluded; without queries: %zu counters\n",
              p.with.counters.at("occlusion_queries"), p.with.counters.at("occluded"),
              p.without.counters.size());
  EXPECT_EQ(p.with.counters.at("occlusion_queries"), 4.0);
  EXPECT_EQ(p.with.counters.at("occluded"), 1.0);  // "hidden", and nothing else
  EXPECT_EQ(p.without.counters.count("occluded"), 0u);
  expect_same(p);
}

TEST(OcclusionQueries, builtin_default_renders_the_same_with_and_without_queries) {
  const Pair p = render_both(default_scene());
  std::printf("builtin:default: %.0f queries, %.0f occluded\n",
              p.with.counters.at("occlusion_queries"), p.with.counters.at("occluded"));
  EXPECT_GT(p.with.counters.at("occlusion_queries"), 5.0);
  expect_same(p);
}

TEST(HizCulling, a_box_behind_a_wall_is_not_drawn_and_the_frame_is_unchanged) {
  const Pair p = render_both(wall_scene(), core::Occlusion::kHiZ);
  ASSERT_EQ(p.with.counters.count("hiz_tested"), 1u);
  std::printf("wall scene, Hi-Z: %.0f tested, %.0f occluded\n", p.with.counters.at("hiz_tested"),
              p.with.counters.at("occluded"));
  EXPECT_EQ(p.with.counters.at("hiz_tested"), 4.0);
  EXPECT_EQ(p.with.counters.at("occluded"), 1.0);  // "hidden", and nothing else
  // The floor and the wall are the pre-pass's occluders: the pyramid is built from them alone,
  // and "hidden" is left out of the pre-pass too, whose depth is still the full one.
  ASSERT_EQ(p.with.counters.count("prepass_occluders"), 1u);
  EXPECT_EQ(p.with.counters.at("prepass_occluders"), 2.0);
  EXPECT_EQ(p.with.counters.count("occlusion_queries"), 0u);
  EXPECT_EQ(p.without.counters.count("hiz_tested"), 0u);
  expect_same(p);
}

TEST(HizCulling, a_box_just_in_front_of_the_wall_is_drawn) {
  // The box moved to stand before the wall, half hidden by nothing: the test must keep it.
  core::Scene s = wall_scene();
  s.objects[2].world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f, 0.8f));
  const Pair p = render_both(s, core::Occlusion::kHiZ);
  EXPECT_EQ(p.with.counters.at("occluded"), 0.0);
  expect_same(p);
}

TEST(HizCulling, a_floor_reaching_behind_the_camera_is_drawn) {
  // Looking down at a floor that runs on behind the eye: some of its box's corners project
  // through w < 0, which no pixel rectangle describes. Such a box is drawn untested.
  core::Scene s = wall_scene();
  s.meshes[0] = core::make_box({60.0f, 0.2f, 60.0f});
  ++s.geometry_revision;
  s.camera.position = {0.0f, 4.0f, 6.0f};
  s.camera.target = {0.0f, 0.0f, 2.0f};
  const Pair p = render_both(s, core::Occlusion::kHiZ);
  EXPECT_GT(covered(p.without), size_t(kW * kH / 2));
  expect_same(p);
}

TEST(HizCulling, builtin_default_renders_the_same_with_and_without_it) {
  const Pair p = render_both(default_scene(), core::Occlusion::kHiZ);
  std::printf("builtin:default, Hi-Z: %.0f tested, %.0f occluded\n",
              p.with.counters.at("hiz_tested"), p.with.counters.at("occluded"));
  EXPECT_GT(p.with.counters.at("hiz_tested"), 5.0);
  expect_same(p);
}

TEST(HizCulling, a_town_renders_the_same_and_hiz_hides_no_draw_the_queries_keep) {
  // Hi-Z is the queries' test made coarser: a box behind the farthest depth over its rectangle
  // fails every per-pixel test of its query too. So what Hi-Z hides the queries hide, and the
  // frame is the unculled one.
  const core::Scene town = core::load_scene("builtin:town?blocks=16&seed=1").value();
  const Pair hiz = render_both(town, core::Occlusion::kHiZ);
  const Pair queries = render_both(town, core::Occlusion::kQueries);
  const double h = hiz.with.counters.at("occluded"), q = queries.with.counters.at("occluded");
  std::printf("town 16: %zu covered px; Hi-Z %.0f of %.0f tested occluded, queries %.0f of %.0f\n",
              covered(hiz.without), h, hiz.with.counters.at("hiz_tested"), q,
              queries.with.counters.at("occlusion_queries"));
  EXPECT_GT(covered(hiz.without), size_t(kW * kH / 4));
  EXPECT_GT(h, 0.0);
  EXPECT_LE(h, q);
  expect_same(hiz);
  expect_same(queries);
}

TEST(HizCulling, leaves_ssao_and_every_ao_aov_unchanged) {
  // vo's depth layers draw the draws whose box, grown by the SSAO radius, Hi-Z finds visible: a
  // draw farther than R from every visible point reaches no sample, so the AO is the unculled
  // one to the bit. On the town some layer draws must be culled for that to mean anything.
  for (const char* spec : {"builtin:default", "builtin:town?blocks=16&seed=1"}) {
    const core::Scene scene = core::load_scene(spec).value();
    const Pair p = render_both(scene, core::Occlusion::kHiZ, true);
    ASSERT_EQ(p.with.counters.count("layer_occluded"), 1u) << spec;
    const double main = p.with.counters.at("occluded"), layers = p.with.counters.at("layer_occluded");
    std::printf("%s with vo: Hi-Z %.0f of %.0f occluded, %.0f of them in the depth layers too\n",
                spec, main, p.with.counters.at("hiz_tested"), layers);
    EXPECT_LE(layers, main) << spec;  // a grown box hides no more than the box
    if (scene.objects.size() > 100) {
      EXPECT_GT(layers, 0.0) << spec;
    }
    EXPECT_EQ(p.with.aovs.size(), 9u) << spec;
    expect_same(p);
  }
}

TEST(HizCulling, a_plan_submitted_per_draw_is_refused) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.occlusion = core::Occlusion::kHiZ;
  ps.submission = core::Submission::kPerDraw;
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  const core::Scene s = default_scene();
  const auto frame = session.backend->render(core::plan_frame(s, s.camera, ps), {});
  ASSERT_FALSE(frame.ok());
  EXPECT_NE(frame.error().message.find("Hi-Z culling writes multi-draw commands"),
            std::string::npos)
      << frame.error().message;
}

}  // namespace
