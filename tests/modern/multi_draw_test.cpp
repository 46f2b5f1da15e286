// Multi-draw submission (backend_modern/draw_stream.hpp) draws the same frame as a call per
// object: colour and every modern AOV, byte for byte. Both read the same matrices and colours,
// the one from uniforms and the other from the per-draw buffer, and run the same arithmetic, so
// nothing may differ. The main pass keeps plan order (a call for each run of one texture), so
// even coplanar surfaces tie the same way.
#include <cstdio>

#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 240, kH = 180;

const std::vector<std::string> kAllAovs = {"ambient", "direct", "normal", "depth",      "volume",
                                           "ao_raw",  "ao",     "ao_reference", "shadow", "shadow_raw"};

struct Pair {
  core::Frame multi, each;
};

Pair render_both(const core::Scene& scene, bool queries = true) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.ssao = core::SsaoMethod::kVolumetric;  // the pre-pass and its back-face layer too
  ps.ssao_reference = true;
  ps.occlusion = queries ? core::Occlusion::kQueries : core::Occlusion::kOff;
  ps.target = core::PlanTarget::kModern;
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  Pair r;
  ps.submission = core::Submission::kMultiDraw;
  r.multi = render_or_fail(session, core::plan_frame(scene, scene.camera, ps), kAllAovs);
  ps.submission = core::Submission::kPerDraw;
  r.each = render_or_fail(session, core::plan_frame(scene, scene.camera, ps), kAllAovs);
  return r;
}

void expect_same(const Pair& p) {
  ASSERT_FALSE(p.each.color.empty());
  EXPECT_EQ(p.multi.color, p.each.color);
  EXPECT_EQ(p.multi.aovs.size(), kAllAovs.size());
  for (const auto& [name, aov] : p.each.aovs) {
    ASSERT_EQ(p.multi.aovs.count(name), 1u) << core::aov_name(name);
    EXPECT_EQ(p.multi.aovs.at(name).data, aov.data) << core::aov_name(name);
  }
  EXPECT_EQ(p.multi.counters, p.each.counters);
}

// Something must be drawn for the equality to mean anything: count the covered pixels.
size_t covered(const core::Frame& f) {
  size_t n = 0;
  for (float d : f.aovs.at(core::AovId::kDepth).data) n += d > 0.0f;
  return n;
}

TEST(MultiDraw, builtin_default_draws_the_same_frame_as_a_call_per_object) {
  const Pair p = render_both(default_scene());
  std::printf("builtin:default: %zu covered px\n", covered(p.each));
  EXPECT_GT(covered(p.each), size_t(kW * kH / 4));
  expect_same(p);
}

TEST(MultiDraw, a_small_town_draws_the_same_frame_with_and_without_queries) {
  const core::Scene town = core::load_scene("builtin:town?blocks=4&seed=1").value();
  for (bool queries : {true, false}) {
    const Pair p = render_both(town, queries);
    std::printf("town, queries %s: %zu covered px, %.0f occluded\n", queries ? "on" : "off",
                covered(p.each),
                p.each.counters.count("occluded") ? p.each.counters.at("occluded") : 0.0);
    EXPECT_GT(covered(p.each), size_t(kW * kH / 4));
    expect_same(p);
  }
}

TEST(MultiDraw, shadow_cookies_are_flattened_per_draw_in_the_cascades) {
  const core::Scene sliver =
      core::load_scene(std::string(TWINLIGHT_TEST_SCENES) + "/sliver.scene.json").value();
  bool cookie = false;
  for (const core::Object& o : sliver.objects) cookie |= o.shadow_cookie;
  ASSERT_TRUE(cookie) << "the scene must have a shadow cookie";
  expect_same(render_both(sliver));
}

// Two textures over the default scene's objects, alternating, so the main pass splits its
// commands by texture and binds each in turn.
TEST(MultiDraw, objects_of_different_textures_draw_the_same_as_a_call_each) {
  core::Scene s = default_scene();
  for (core::Mesh& m : s.meshes) {
    m.uvs.clear();
    for (const glm::vec3& p : m.positions) m.uvs.push_back({p.x + p.z, p.y});
  }
  const auto checker = [](const std::string& name, glm::ivec3 c) {
    core::Texture t{name, 4, 4, {}};
    for (int i = 0; i < 16; ++i) {
      const bool dark = ((i % 4) + (i / 4)) % 2;
      t.rgba.insert(t.rgba.end(), {uint8_t(dark ? c.r : 255), uint8_t(dark ? c.g : 255),
                                   uint8_t(dark ? c.b : 255), 255});
    }
    return t;
  };
  s.textures = {checker("red", {200, 40, 30}), checker("blue", {30, 60, 200})};
  const size_t base = s.materials.size();
  s.materials.push_back({"red", glm::vec3(0.9f), 0});
  s.materials.push_back({"blue", glm::vec3(0.7f), 1});
  for (size_t i = 0; i < s.objects.size(); ++i) {
    if (i % 3 != 2) s.objects[i].material = int(base + i % 3);  // every third keeps its own
  }
  s.geometry_revision = core::next_geometry_revision();
  const Pair p = render_both(s);
  expect_same(p);
  EXPECT_NE(p.each.color, render_both(default_scene()).each.color) << "the textures show";
}

}  // namespace
