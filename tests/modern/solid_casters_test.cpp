// The cascades draw solids by their front faces alone (ShadowCascadePlan::front_faces_only) and
// the rest by both: the frame must equal the one that draws every caster by both faces, byte for
// byte, in colour and in the shadow AOVs. Along a ray from the sun the first surface of a closed,
// outward mesh is a front face, so the maps hold the same depths.
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/mesh_builder.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 320, kH = 240;
const std::vector<std::string> kAovs = {"shadow", "shadow_raw", "direct", "depth"};

struct Pair {
  core::Frame one_sided, both;
  int front_faces = 0, casters = 0;  // over the cascades of the one-sided plan
};

Pair render_both(const core::Scene& scene, core::Submission submission) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.target = core::PlanTarget::kModern;
  ps.submission = submission;
  ps.occlusion = core::Occlusion::kOff;
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  Pair r;
  const core::FramePlan one = core::plan_frame(scene, scene.camera, ps);
  for (const core::ShadowCascadePlan& c : one.shadows.cascades) {
    r.front_faces += c.front_faces_only;
    r.casters += int(c.casters.size());
  }
  r.one_sided = render_or_fail(session, one, kAovs);
  ps.shadows.solids_by_front_faces = false;
  r.both = render_or_fail(session, core::plan_frame(scene, scene.camera, ps), kAovs);
  return r;
}

void expect_same(const Pair& p, const char* what) {
  size_t shadowed = 0;
  for (float v : p.both.aovs.at(core::AovId::kShadowRaw).data) shadowed += v < 0.5f;
  std::printf("%s: %d of %d cascade casters by front faces, %zu px in shadow\n", what,
              p.front_faces, p.casters, shadowed);
  EXPECT_GT(shadowed, size_t(kW * kH / 50)) << what << ": the maps must shadow something";
  EXPECT_EQ(p.one_sided.color, p.both.color) << what;
  for (const auto& [name, aov] : p.both.aovs)
    EXPECT_EQ(p.one_sided.aovs.at(name).data, aov.data) << what << ": " << core::aov_name(name);
}

TEST(SolidCasters, builtin_default_and_a_town_draw_the_same_frame_by_front_faces) {
  const core::Scene town = core::load_scene("builtin:town?blocks=16&seed=1").value();
  for (auto submission : {core::Submission::kMultiDraw, core::Submission::kPerDraw}) {
    const bool multi = submission == core::Submission::kMultiDraw;
    const Pair d = render_both(default_scene(), submission);
    EXPECT_EQ(d.front_faces, d.casters) << "every mesh of builtin:default is closed";
    expect_same(d, multi ? "builtin:default, multi-draw" : "builtin:default, per draw");
    const Pair t = render_both(town, submission);
    EXPECT_EQ(t.front_faces, t.casters);
    expect_same(t, multi ? "town 16, multi-draw" : "town 16, per draw");
  }
}

// An open quad over the crate, facing away from the sun, and a mirrored crate: both are drawn by
// both faces, and the quad's shadow is there.
TEST(SolidCasters, open_and_mirrored_casters_keep_both_faces) {
  core::Scene s = default_scene();
  core::Mesh quad;
  quad.positions = {{-0.6f, 0, -0.6f}, {0.6f, 0, -0.6f}, {0.6f, 0, 0.6f}, {-0.6f, 0, 0.6f}};
  quad.normals.assign(4, glm::vec3(0, -1, 0));
  quad.indices = {0, 1, 2, 0, 2, 3};  // facing down: from the sun, its back face
  core::compute_bounds(quad);
  s.meshes.push_back(quad);
  s.objects.push_back({"Quad", int(s.meshes.size() - 1), 0,
                       glm::translate(glm::mat4(1.0f), {-1.5f, 1.4f, 1.5f})});
  s.objects.push_back({"Mirrored", s.objects[5].mesh, 0,
                       glm::scale(glm::translate(glm::mat4(1.0f), {-2.0f, 0.45f, 2.5f}),
                                  {-1.0f, 1.0f, 1.0f})});
  s.geometry_revision = core::next_geometry_revision();
  const Pair p = render_both(s, core::Submission::kMultiDraw);
  EXPECT_LT(p.front_faces, p.casters) << "the quad and the mirrored crate cast by both faces";
  expect_same(p, "builtin:default with an open quad and a mirrored crate");
  // Without the quad, fewer pixels are in shadow: it casts although it faces away from the sun.
  core::Scene without = s;
  without.objects.erase(without.objects.end() - 2);
  without.geometry_revision = core::next_geometry_revision();
  const Pair q = render_both(without, core::Submission::kMultiDraw);
  size_t with_quad = 0, without_quad = 0;
  for (float v : p.one_sided.aovs.at(core::AovId::kShadowRaw).data) with_quad += v < 0.5f;
  for (float v : q.one_sided.aovs.at(core::AovId::kShadowRaw).data) without_quad += v < 0.5f;
  std::printf("shadowed px: %zu with the quad, %zu without\n", with_quad, without_quad);
  EXPECT_GT(with_quad, without_quad + 100);
}

}  // namespace
