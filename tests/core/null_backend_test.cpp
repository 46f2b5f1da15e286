// The null backend: it takes a FramePlan, records what each pass would draw, and hands back a
// frame of the plan's size with the requested AOVs at their background values. No GL.
#include <gtest/gtest.h>

#include "core/plan/null_backend.hpp"
#include "core/scene_io/builtin_scene.hpp"

namespace twinlight::core {
namespace {

FramePlan default_plan(PlanSettings ps = {}) {
  static const Scene scene = make_builtin_scene("default").value();
  return plan_frame(scene, scene.camera, ps);
}

TEST(NullBackend, records_what_the_plan_would_draw) {
  PlanSettings ps;
  ps.ssao = SsaoMethod::kVolumetric;
  const FramePlan plan = default_plan(ps);
  NullBackend b;
  FrameRequest req;
  req.aovs = {AovId::kDepth, AovId::kAo};
  req.time_passes = true;
  auto f = b.render(plan, req);
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_EQ(b.frames().size(), 1u);
  const NullFrameRecord& r = b.frames()[0];
  int visible = 0;
  for (const DrawItem& d : plan.draws) visible += d.main_visible;
  EXPECT_EQ(r.main_draws, visible);
  EXPECT_GT(r.main_draws, 0);
  ASSERT_EQ(r.cascade_draws.size(), plan.shadows.cascades.size());
  for (size_t c = 0; c < r.cascade_draws.size(); ++c)
    EXPECT_EQ(r.cascade_draws[c], int(plan.shadows.cascades[c].casters.size()));
  EXPECT_TRUE(r.ssao);
  EXPECT_EQ(r.drop_shadow, plan.drop_shadow.enabled);
  EXPECT_EQ(r.aovs, (AovSet{AovId::kDepth, AovId::kAo}));
  // The frame: the plan's size, black, the AOVs at the background (depth 0: nothing covered).
  EXPECT_EQ(f->width, 640);
  EXPECT_EQ(f->height, 480);
  ASSERT_EQ(f->color.size(), 640u * 480u * 4u);
  EXPECT_EQ(f->color[0], 0);
  EXPECT_EQ(f->color[3], 255);
  ASSERT_EQ(f->aovs.size(), 2u);
  EXPECT_EQ(f->aovs.at(AovId::kDepth).data.size(), 640u * 480u);
  EXPECT_EQ(f->aovs.at(AovId::kDepth).data[1000], 0.0f);
  EXPECT_EQ(f->counters.at("main_draws"), double(visible));
  EXPECT_TRUE(f->pass_ms.count(Pass::kSsao));
  EXPECT_TRUE(f->pass_ms.count(shadow_cascade_pass(0)));
}

TEST(NullBackend, refuses_what_a_gl_backend_would) {
  NullBackend b;
  FrameRequest ao;
  ao.aovs = {AovId::kAo};
  auto r = b.render(default_plan(), ao);  // SSAO off in the plan
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kBadInput);
  EXPECT_NE(r.error().message.find("'ao'"), std::string::npos) << r.error().message;
  FrameRequest truth;
  truth.aovs = {AovId::kAoTruth};  // computed on the CPU, never by a backend
  EXPECT_FALSE(b.render(default_plan(), truth).ok());
  FramePlan empty = default_plan();
  empty.width = 0;
  EXPECT_FALSE(b.render(empty, FrameRequest{}).ok());
  EXPECT_TRUE(b.frames().empty());  // nothing refused was recorded
}

TEST(AovNames, every_name_round_trips_and_unknown_names_are_refused) {
  for (AovId id : all_aovs()) {
    const auto back = parse_aov(aov_name(id));
    ASSERT_TRUE(back.has_value()) << aov_name(id);
    EXPECT_EQ(*back, id);
  }
  EXPECT_EQ(all_aovs().size(), size_t(kAovCount));
  EXPECT_FALSE(parse_aov("albedo").has_value());
  EXPECT_FALSE(parse_aov("").has_value());
  EXPECT_EQ(aov_channels(AovId::kNormal), 3);
  EXPECT_EQ(aov_channels(AovId::kDepth), 1);
  const AovSet s = {AovId::kAo, AovId::kDepth};
  EXPECT_TRUE(s.has(AovId::kAo));
  EXPECT_FALSE(s.has(AovId::kAmbient));
  EXPECT_EQ((s - AovSet{AovId::kAo}).ids(), std::vector<AovId>{AovId::kDepth});
  EXPECT_EQ(pass_name(Pass::kSunMap), "sun_map");
  EXPECT_EQ(pass_name(shadow_cascade_pass(2)), "shadow_cascade_3");
}

}  // namespace
}  // namespace twinlight::core
