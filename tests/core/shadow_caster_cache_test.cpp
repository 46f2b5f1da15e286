// The alternation's cache (core/shadows/shadow_caster_cache.hpp): handles, deferred deletion, camera
// cuts and level changes. Run under ASan too (build-h5a-asan): a record freed while cached must
// never be read.
#include <cstdio>

#include <gtest/gtest.h>

#include "core/scene_io/builtin_scene.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/shadows/shadow_caster_cache.hpp"

namespace twinlight::core {
namespace {

TEST(ShadowCasterCache, an_object_deleted_while_cached_is_never_drawn) {
  ShadowCasterCache cache;
  const glm::vec3 eye(0.0f);
  cache.begin_frame(1, eye, 3, true, 4.0f);
  std::vector<ObjectHandle> all;
  for (int i = 0; i < 10; ++i) all.push_back(cache.table().create(i));
  for (int c = 0; c < 3; ++c) cache.store(c, all);
  cache.end_frame();
  // Object 4 dies while every cascade holds it; its record is freed two end_frames later.
  cache.table().destroy(all[4]);
  for (int frame = 0; frame < 4; ++frame) {
    cache.begin_frame(1, eye, 3, true, 4.0f);
    for (int c = 0; c < 3; ++c) {
      int stale = 0;
      const std::vector<int> list = cache.cached(c, &stale);
      EXPECT_EQ(list.size(), 9u);
      EXPECT_EQ(stale, 1);
      for (int o : list) EXPECT_NE(o, 4);
    }
    // Its slot is reused after the free: a new object there must not revive the old handle.
    if (frame == 2) {
      const ObjectHandle fresh = cache.table().create(42);
      std::printf("slot %u reused at generation %u (the cached handle had %u)\n", fresh.index,
                  fresh.generation, all[4].generation);
      EXPECT_EQ(fresh.index, all[4].index);
      EXPECT_NE(fresh.generation, all[4].generation);
      EXPECT_FALSE(cache.table().valid(all[4]));
    }
    cache.end_frame();
  }
}

TEST(ShadowCasterCache, a_record_is_freed_one_frame_late) {
  ObjectTable t;
  const ObjectHandle h = t.create(7);
  t.destroy(h);
  EXPECT_FALSE(t.valid(h));
  t.end_frame();  // the frame of the deletion ends: still held
  const ObjectHandle other = t.create(8);
  EXPECT_NE(other.index, h.index);  // not reused yet
  t.end_frame();                    // one frame later: freed, reusable
  const ObjectHandle again = t.create(9);
  EXPECT_EQ(again.index, h.index);
  EXPECT_EQ(t.scene_object(again), 9);
}

// The cull decisions of n frames for 3 cascades, as a string per cascade ("x" culled, "." reused).
std::vector<std::string> pattern(ShadowCasterCache& cache, int frames, glm::vec3 step,
                                 int cut_frame = -1) {
  std::vector<std::string> out(3);
  glm::vec3 eye(0.0f);
  for (int f = 0; f < frames; ++f) {
    eye += (f == cut_frame) ? glm::vec3(50, 0, 0) : step;
    cache.begin_frame(1, eye, 3, true, 4.0f);
    for (int c = 0; c < 3; ++c) {
      out[c] += cache.cull_due(c) ? 'x' : '.';
      if (cache.cull_due(c)) cache.store(c, {});
    }
    cache.end_frame();
  }
  return out;
}

TEST(ShadowCasterCache, alternation_culls_cascades_2_and_3_on_alternate_frames_only) {
  ShadowCasterCache cache;
  const std::vector<std::string> p = pattern(cache, 8, glm::vec3(0.1f, 0, 0));
  std::printf("cascade 1 %s\ncascade 2 %s\ncascade 3 %s\n", p[0].c_str(), p[1].c_str(),
              p[2].c_str());
  EXPECT_EQ(p[0], "xxxxxxxx");
  EXPECT_EQ(p[1], "x.x.x.x.");  // even frames
  EXPECT_EQ(p[2], "xx.x.x.x");  // frame 0 culls everything (nothing cached yet); then odd frames
}

TEST(ShadowCasterCache, a_camera_cut_refreshes_every_cascade) {
  ShadowCasterCache cache;
  const std::vector<std::string> p = pattern(cache, 8, glm::vec3(0.1f, 0, 0), 5);
  std::printf("cut at frame 5:\ncascade 1 %s\ncascade 2 %s\ncascade 3 %s\n", p[0].c_str(),
              p[1].c_str(), p[2].c_str());
  for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c][5], 'x');
  EXPECT_EQ(p[1], "x.x.xxx.");  // frame 5 is odd: cascade 2 culled out of turn
  EXPECT_EQ(p[2], "xx.x.x.x");
  ShadowCasterCache other;
  const std::vector<std::string> q = pattern(other, 8, glm::vec3(0.1f, 0, 0), 4);
  std::printf("cut at frame 4: cascade 3 %s\n", q[2].c_str());
  EXPECT_EQ(q[2], "xx.xxx.x");  // frame 4 is even: cascade 3 culled out of turn
}

TEST(ShadowCasterCache, a_level_change_refreshes_every_cascade_in_plan_frame) {
  const Scene town = make_builtin_scene("town?blocks=4").value();
  ShadowCasterCache cache;
  PlanSettings ps;
  std::string culled;
  for (int f = 0; f < 4; ++f) {
    const FramePlan p = plan_frame(town, town.camera, ps, &cache);
    for (const ShadowCascadePlan& c : p.shadows.cascades) culled += c.culled_this_frame ? 'x' : '.';
    culled += ' ';
    for (const ShadowCascadePlan& c : p.shadows.cascades) {
      EXPECT_EQ(c.drawn + c.removed_frustum + c.removed_contribution + c.removed_alternation,
                int(town.objects.size()));
    }
  }
  const Scene other = make_builtin_scene("town?blocks=5").value();
  const FramePlan p = plan_frame(other, other.camera, ps, &cache);
  for (const ShadowCascadePlan& c : p.shadows.cascades) culled += c.culled_this_frame ? 'x' : '.';
  std::printf("frames (cascades 1 2 3), then a level change: %s\n", culled.c_str());
  EXPECT_EQ(culled, "xxx x.x xx. x.x xxx");
  // A reused list is the list culled the frame before, and its casters are drawn.
  const FramePlan a = plan_frame(other, other.camera, ps, &cache);
  const FramePlan b = plan_frame(other, other.camera, ps, &cache);
  EXPECT_TRUE(a.shadows.cascades[1].culled_this_frame != b.shadows.cascades[1].culled_this_frame);
  EXPECT_EQ(a.shadows.cascades[1].casters, b.shadows.cascades[1].casters);
}

}  // namespace
}  // namespace twinlight::core
