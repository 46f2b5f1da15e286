// The fixed-function shadows (backend_legacy/shadow_map_pass.hpp, shadow_passes.hpp) against the
// ray-cast reference, and the drop shadow's three claims: it lies straight down under the main
// character, it shows inside world shadow, and it does not paint what lies beyond the box's
// thickness (a lower floor and a wall under an overhang).
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include <filesystem>

#include "core/scene_io/image_io.hpp"
#include "core/base/mesh_builder.hpp"
#include "core/reference/shadow_truth.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;

glm::mat4 at(glm::vec3 p) {
  return glm::translate(glm::mat4(1.0f), p);
}

// World position of every pixel from a linear-depth AOV (nullopt-like: w = 0 on background).
std::vector<glm::vec4> world_positions(const core::FramePlan& plan, const core::Aov& depth) {
  std::vector<glm::vec4> out(depth.data.size(), glm::vec4(0.0f));
  const glm::mat4 to_world = glm::inverse(plan.view);
  for (int y = 0; y < plan.height; ++y) {
    for (int x = 0; x < plan.width; ++x) {
      const float z = depth.data[size_t(y) * plan.width + x];
      if (z <= 0.0f) continue;
      const glm::vec4 v =
          plan.inverse_projection *
          glm::vec4((x + 0.5f) / plan.width * 2 - 1, 1 - (y + 0.5f) / plan.height * 2, 1, 1);
      const glm::vec3 d = glm::vec3(v) / v.w;
      out[size_t(y) * plan.width + x] =
          glm::vec4(glm::vec3(to_world * glm::vec4(d * (z / -d.z), 1.0f)), 1.0f);
    }
  }
  return out;
}

// A platform (top y = 1, edge at x = 0.15) over a lower floor (y = 0); on it, at its edge, a
// figure whose torso (0.6 x 0.4) overhangs the edge by 0.15 m on legs 0.2 x 0.2. With `roof`,
// a slab at y = 4 (above the drop-shadow box) puts it all in world shadow.
core::Scene overhang_scene(bool roof) {
  core::Scene s;
  s.source = "test:overhang";
  s.materials.push_back({"grey", glm::vec3(0.7f)});
  s.materials.push_back({"blue", glm::vec3(0.2f, 0.35f, 0.8f)});
  auto add = [&](const char* name, core::Mesh m, int mat, const glm::mat4& world) {
    m.name = name;
    s.meshes.push_back(std::move(m));
    s.objects.push_back({name, int(s.meshes.size() - 1), mat, world});
  };
  add("Floor", core::make_box({20, 1, 20}), 0, at({0, -0.5f, 0}));
  add("Platform", core::make_box({4, 1, 4}), 0, at({-1.85f, 0.5f, 0}));
  core::Mesh hero;
  core::append_mesh(hero, core::make_box({0.2f, 0.6f, 0.2f}), at({0, 0.3f, 0}));
  core::append_mesh(hero, core::make_box({0.6f, 0.6f, 0.4f}), at({0, 0.9f, 0}));
  add("Hero", hero, 1, at({0, 1.0f, 0}));
  if (roof) add("Roof", core::make_box({8, 0.2f, 8}), 0, at({0, 4.1f, 0}));
  s.drop_shadow = core::DropShadowDesc{"Hero", 0.8f, 2.0f};
  s.sun = {glm::normalize(glm::vec3(-0.5f, 0.75f, -0.45f)), glm::vec3(1.0f), 2.0f};
  s.camera.position = {1.6f, 1.9f, 1.3f};
  s.camera.target = {0.0f, 0.9f, 0.0f};
  s.light_rig.axes[core::RigDesc::kPosY] = glm::vec3(0.5f);
  s.light_rig.axes[core::RigDesc::kPosX] = glm::vec3(0.3f);
  s.light_rig.axes[core::RigDesc::kPosZ] = glm::vec3(0.3f);
  return s;
}

constexpr int kW = 400, kH = 300;

core::FramePlan plan_of(const core::Scene& s, bool drop) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.drop_shadow = drop;
  return core::plan_frame(s, s.camera, ps);
}

TEST(LegacyShadow, default_scene_agrees_with_the_ray_cast_reference_away_from_edges) {
  const core::FramePlan plan = plan_for(default_scene(), 640, 480);
  platform::Session s = open_or_fail("legacy", "osmesa", 640, 480);
  const core::Frame f = render_or_fail(s, plan, {"shadow", "depth"});
  ASSERT_EQ(f.aovs.count(core::AovId::kShadow), 1u);
  // The reference has no drop shadow: compare the legacy world shadow alone too.
  const core::Frame w = render_or_fail(s,
                                       core::plan_frame(default_scene(), default_scene().camera,
                                                        [] {
                                                          core::PlanSettings p;
                                                          p.width = 640;
                                                          p.height = 480;
                                                          p.drop_shadow = false;
                                                          return p;
                                                        }()),
                                       {"shadow", "depth"});
  const core::ShadowReference ref = core::shadow_reference(default_scene(), plan);
  const core::ShadowAgreement a = core::shadow_agreement(w.aovs.at(core::AovId::kShadow), w.aovs.at(core::AovId::kDepth),
                                                         ref.visibility, ref.depth, 640, 480, 3);
  const core::ShadowAgreement d = core::shadow_agreement(f.aovs.at(core::AovId::kShadow), f.aovs.at(core::AovId::kDepth),
                                                         ref.visibility, ref.depth, 640, 480, 3);
  std::printf(
      "legacy shadow vs shadow_reference, builtin:default 640x480, > 3 px from an edge: "
      "%.3f %% of %zu px agree (%zu disagree; %zu px near an edge); with the drop shadow: %.3f "
      "%%\n",
      100.0 * a.share(), a.pixels, a.pixels - a.agree, a.near_edge, 100.0 * d.share());
  std::printf("compared px in shadow in the reference: %zu\n", a.shadowed_b);
  EXPECT_GT(a.pixels, 150000u);
  EXPECT_GT(a.shadowed_b, 10000u);
  EXPECT_GE(a.share(), 0.97);
  EXPECT_GE(d.share(), 0.95);
}

TEST(LegacyShadow, box_on_a_floor_under_three_sun_angles_is_wrong_on_at_most_2_percent) {
  platform::Session s = open_or_fail("legacy", "osmesa", kW, kH);
  const glm::vec3 suns[] = {{0.45f, 0.8f, 0.35f}, {-0.3f, 0.5f, 0.6f}, {0.9f, 0.35f, -0.2f}};
  for (const glm::vec3& sun : suns) {
    core::Scene scene;
    scene.materials.push_back({"grey", glm::vec3(0.5f)});
    scene.meshes.push_back(core::make_box({30, 1, 30}));
    scene.objects.push_back({"Floor", 0, 0, at({0, -0.5f, 0})});
    scene.meshes.push_back(core::make_box({1, 1, 1}));
    scene.objects.push_back({"Box", 1, 0, at({0, 0.5f, 0})});
    scene.sun.from = glm::normalize(sun);
    scene.camera.position = {0.3f, 6.0f, 2.0f};
    scene.camera.target = {0.0f, 0.0f, -0.2f};
    const core::FramePlan plan = plan_of(scene, false);
    const core::Frame f = render_or_fail(s, plan, {"shadow", "depth"});
    const core::ShadowReference ref = core::shadow_reference(scene, plan);
    // Floor pixels only (world y ~ 0), more than 3 px from an edge of either image.
    core::Aov depth_floor = ref.depth;
    const std::vector<glm::vec4> wp = world_positions(plan, ref.depth);
    for (size_t i = 0; i < wp.size(); ++i)
      if (wp[i].w == 0 || std::abs(wp[i].y) > 1e-3f) depth_floor.data[i] = 0;
    const core::ShadowAgreement a = core::shadow_agreement(f.aovs.at(core::AovId::kShadow), f.aovs.at(core::AovId::kDepth),
                                                           ref.visibility, depth_floor, kW, kH, 3);
    std::printf(
        "sun (%.2f %.2f %.2f): floor %zu px, %.3f %% wrong (%zu near an edge), map texel "
        "%.4f m\n",
        scene.sun.from.x, scene.sun.from.y, scene.sun.from.z, a.pixels, 100.0 * (1.0 - a.share()),
        a.near_edge, plan.legacy_shadow.texel_world);
    EXPECT_GT(a.pixels, 50000u);
    EXPECT_LE(1.0 - a.share(), 0.02);
  }
}

struct DropRun {
  core::FramePlan with, without;
  core::Frame on, off;
};

DropRun render_drop(const core::Scene& scene, const std::vector<std::string>& aovs,
                    const std::string& backend = "legacy") {
  DropRun r{plan_of(scene, true), plan_of(scene, false), {}, {}};
  platform::Session s = open_or_fail(backend, backend == "legacy" ? "osmesa" : "egl", kW, kH);
  r.on = render_or_fail(s, r.with, aovs);
  r.off = render_or_fail(s, r.without, aovs);
  const std::filesystem::path dir = std::filesystem::path(TWINLIGHT_OUT) / "legacy_drop_shadow";
  std::filesystem::create_directories(dir);
  const std::string name = backend + (scene.objects.size() > 3 ? "_roof" : "_open");
  (void)core::write_png_rgba8((dir / (name + "_with.png")).string(), kW, kH, r.on.color);
  (void)core::write_png_rgba8((dir / (name + "_without.png")).string(), kW, kH, r.off.color);
  return r;
}

// Both backends: the drop shadow is planned in core, drawn by each (modern: drop_shadow_pass).
class DropShadow : public ::testing::TestWithParam<std::string> {};

TEST_P(DropShadow, lies_straight_down_under_hero_and_not_beyond_the_box_thickness) {
  const core::Scene scene = overhang_scene(false);
  const DropRun r = render_drop(scene, {"shadow", "depth"}, GetParam());
  ASSERT_TRUE(r.with.drop_shadow.enabled);
  const core::DropShadowBox& box = r.with.drop_shadow.box;
  const std::vector<glm::vec4> wp = world_positions(r.with, r.on.aovs.at(core::AovId::kDepth));
  const float slack = 0.03f;  // texels of the 128-texel map (6 mm) and pixel footprints
  int dropped = 0, outside_torso = 0, beyond_thickness = 0, overhang_visible = 0;
  for (size_t i = 0; i < wp.size(); ++i) {
    if (wp[i].w == 0) continue;
    const glm::vec3 p(wp[i]);
    const bool under_torso = std::abs(p.x) < 0.3f - slack && std::abs(p.z) < 0.2f - slack;
    if (under_torso && p.y < box.bottom_y - slack) ++overhang_visible;  // floor below, or the wall
    const bool drop =
        r.on.aovs.at(core::AovId::kShadow).data[i] < 0.5f && r.off.aovs.at(core::AovId::kShadow).data[i] >= 0.5f;
    if (!drop) continue;
    ++dropped;
    outside_torso += std::abs(p.x) > 0.3f + slack || std::abs(p.z) > 0.2f + slack;
    beyond_thickness += p.y < box.bottom_y - slack || p.y > box.top_y + slack;
  }
  std::printf(
      "%s: ground y %.3f, box y [%.3f, %.3f]; drop-shadowed px %d: %d outside the torso's "
      "straight-down footprint, %d beyond the thickness (%d visible px under the "
      "overhang below the box)\n",
      GetParam().c_str(), box.ground.point.y, box.bottom_y, box.top_y, dropped, outside_torso,
      beyond_thickness, overhang_visible);
  EXPECT_NEAR(box.ground.point.y, 1.0f, 1e-4f);
  EXPECT_GT(dropped, 200);
  EXPECT_EQ(outside_torso, 0);
  EXPECT_GT(overhang_visible, 100);  // the test sees what the thickness check must spare
  EXPECT_EQ(beyond_thickness, 0);
}

TEST_P(DropShadow, shows_inside_world_shadow) {
  const core::Scene scene = overhang_scene(true);
  const DropRun r = render_drop(scene, {"shadow", "depth"}, GetParam());
  const std::vector<glm::vec4> wp = world_positions(r.with, r.on.aovs.at(core::AovId::kDepth));
  double on = 0, off = 0;
  int in_world_shadow = 0, under = 0, changed_outside = 0;
  for (size_t i = 0; i < wp.size(); ++i) {
    if (wp[i].w == 0) continue;
    const glm::vec3 p(wp[i]);
    const bool world_shadow = r.off.aovs.at(core::AovId::kShadow).data[i] < 0.5f;
    in_world_shadow += world_shadow;
    const uint8_t* a = &r.on.color[4 * i];
    const uint8_t* b = &r.off.color[4 * i];
    const int diff = std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
    const bool in_box = std::abs(p.x) < 0.4f + 0.03f && std::abs(p.z) < 0.4f + 0.03f;
    if (!in_box) changed_outside += diff > 3;
    // The platform top under the torso, away from the legs.
    const bool ring = std::abs(p.y - 1.0f) < 0.01f && std::abs(p.x) < 0.27f &&
                      std::abs(p.z) < 0.17f && (std::abs(p.x) > 0.13f || std::abs(p.z) > 0.13f);
    if (!ring || !world_shadow) continue;
    ++under;
    on += a[0] + a[1] + a[2];
    off += b[0] + b[1] + b[2];
  }
  const double ratio = off > 0 ? on / off : 1.0;
  std::printf(
      "%s: %d px in world shadow; %d px of it under the torso: colour (sRGB sum) with the drop "
      "shadow / without = %.3f; %d px changed outside the box\n",
      GetParam().c_str(), in_world_shadow, under, ratio, changed_outside);
  EXPECT_GT(under, 200);
  EXPECT_LT(ratio, 0.8);  // strength 0.6 of linear light: ~0.66 in sRGB
  EXPECT_EQ(changed_outside, 0);
}

INSTANTIATE_TEST_SUITE_P(Backends, DropShadow, ::testing::Values("legacy", "modern"));

// The legacy overlay is scissored to DropShadowPlan::screen_rect (core): the frame is the same,
// colour and shadow AOV byte for byte, as with the scissor at the whole frame, and the rectangle
// is a part of the frame.
TEST(LegacyDropShadow, the_scissor_to_the_box_on_screen_changes_no_pixel) {
  platform::Session s = open_or_fail("legacy", "osmesa", kW, kH);
  // `most`: the rectangle's largest share of the frame (the overhang scene's box is near).
  auto check = [&](const core::Scene& scene, const char* name, double most) {
    SCOPED_TRACE(name);
    const core::FramePlan cut = plan_of(scene, true);
    ASSERT_TRUE(cut.drop_shadow.enabled);
    core::FramePlan whole = cut;
    whole.drop_shadow.screen_rect = glm::ivec4(0, 0, kW, kH);
    const glm::ivec4 r = cut.drop_shadow.screen_rect;
    const double share = double(r.z - r.x) * double(r.w - r.y) / (double(kW) * kH);
    std::printf("%s: the box's rectangle [%d, %d] to [%d, %d], %.1f %% of the frame\n", name, r.x,
                r.y, r.z, r.w, 100.0 * share);
    EXPECT_GT(share, 0.0);
    EXPECT_LT(share, most);
    const core::Frame a = render_or_fail(s, cut, {"shadow"});
    const core::Frame b = render_or_fail(s, whole, {"shadow"});
    EXPECT_EQ(a.color, b.color);
    EXPECT_EQ(a.aovs.at(core::AovId::kShadow).data, b.aovs.at(core::AovId::kShadow).data);
  };
  check(default_scene(), "builtin:default", 0.1);
  check(overhang_scene(true), "overhang", 0.5);
}

}  // namespace

namespace {

TEST(ShadowReferenceCli, render_writes_the_ray_cast_shadow_reference_next_to_the_backend_shadow) {
  const std::filesystem::path dir = std::filesystem::path(TWINLIGHT_OUT) / "shadow_reference_cli";
  std::string out;
  const int rc =
      testing_gl::run_cli("render --scene builtin:default --backend legacy --size 320x240 --out " +
                              (dir / "color.png").string() +
                              " --aov shadow,shadow_reference,depth --aov-dir " + dir.string(),
                          &out);
  ASSERT_EQ(rc, 0) << out;
  int w = 0, h = 0;
  auto ref = core::read_image_float((dir / "shadow_reference.exr").string(), &w, &h);
  auto sh = core::read_image_float((dir / "shadow.exr").string(), &w, &h);
  auto depth = core::read_image_float((dir / "depth.exr").string(), &w, &h);
  ASSERT_TRUE(ref.ok() && sh.ok() && depth.ok()) << out;
  ASSERT_EQ(w, 320);
  const core::ShadowAgreement a = core::shadow_agreement(*sh, *depth, *ref, *depth, w, h, 3);
  std::printf(
      "twinlight render --aov shadow_reference (320x240): legacy agrees on %.2f %% of %zu "
      "px (%zu in shadow)\n",
      100.0 * a.share(), a.pixels, a.shadowed_b);
  EXPECT_GT(a.shadowed_b, 1000u);
  EXPECT_GE(a.share(), 0.95);
}

}  // namespace
