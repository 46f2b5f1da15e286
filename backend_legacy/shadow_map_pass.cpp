#include "backend_legacy/shadow_map_pass.hpp"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace twinlight::legacy {
namespace {

// Clip space of the whole map -> clip space of the tile whose pixels start at `origin` and span
// `extent` (the viewport): x' = (x * size / 2 + size / 2 - origin) * 2 / extent - 1.
glm::mat4 tile_matrix(int size, glm::ivec2 origin, glm::ivec2 extent) {
  const glm::vec2 scale = glm::vec2(float(size)) / glm::vec2(extent);
  const glm::vec2 shift =
      (glm::vec2(float(size)) - 2.0f * glm::vec2(origin)) / glm::vec2(extent) - glm::vec2(1.0f);
  return glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(shift, 0.0f)),
                    glm::vec3(scale, 1.0f));
}

}  // namespace

ShadowMaps::~ShadowMaps() {
  if (sun_) d_.gl.DeleteTextures(1, &sun_);
  if (drop_) d_.gl.DeleteTextures(1, &drop_);
}

GLuint ShadowMaps::ensure(GLuint& tex, int& size, int want) {
  auto& gl = d_.gl;
  if (!tex) gl.GenTextures(1, &tex);
  gl.BindTexture(GL_TEXTURE_2D, tex);
  if (size != want) {
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, want, want, 0, GL_DEPTH_COMPONENT,
                  GL_UNSIGNED_INT, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1, 1, 1, 1};
    gl.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    // Intensity: the compare in alpha too, where the sun pass carries its PCF mean.
    gl.TexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    size = want;
  }
  return tex;
}

void ShadowMaps::render(
    const glm::mat4& world_to_clip, int size,
    const std::function<void(const Draw&, const glm::mat4&)>& each, int fb_w,
    int fb_h, GLenum cull, float factor, float units) {
  auto& gl = d_.gl;
  // The map is drawn in framebuffer-sized tiles, each copied into its place (GL 1.4 has no
  // framebuffer object, and the Wii copied its EFB out the same way): one tile when it fits.
  const glm::ivec2 extent(std::min(size, fb_w), std::min(size, fb_h));
  const int nx = (size + extent.x - 1) / extent.x, ny = (size + extent.y - 1) / extent.y;
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_BLEND);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(cull);
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(factor, units);
  gl.Viewport(0, 0, extent.x, extent.y);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const glm::ivec2 origin(i * extent.x, j * extent.y);
      const glm::ivec2 copy = glm::min(extent, glm::ivec2(size) - origin);
      const glm::mat4 tile = tile_matrix(size, origin, extent);
      gl.Clear(GL_DEPTH_BUFFER_BIT);
      gl.MatrixMode(GL_PROJECTION);
      gl.LoadMatrixf(glm::value_ptr(tile * world_to_clip));
      gl.MatrixMode(GL_MODELVIEW);
      each(
          [&](GLuint list, const glm::mat4& model) {
            gl.LoadMatrixf(glm::value_ptr(model));
            gl.CallList(list);
          },
          tile * world_to_clip);
      gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, origin.x, origin.y, 0, 0, copy.x, copy.y);
    }
  }
  gl.LoadIdentity();
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.CullFace(GL_BACK);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

void ShadowMaps::render_sun(const core::FramePlan& plan, const DisplayLists& lists, int fb_w,
                            int fb_h) {
  const core::LegacyShadowPlan& s = plan.legacy_shadow;
  d_.gl.ActiveTexture(GL_TEXTURE0);
  ensure(sun_, sun_size_, s.resolution);
  render(
      s.world_to_light, s.resolution,
      [&](const Draw& draw, const glm::mat4& tile_clip_from_world) {
        for (const core::DrawItem& item : plan.draws) {
          if (!plan.legacy_batches.own_list(item.object)) continue;
          // The shadow cookie: the object's depth baked to the map's near plane (GL 1.0's
          // glDepthRange; the modern path does it in depth.vert).
          if (item.shadow_cookie) d_.gl.DepthRange(0.0, 0.0);
          draw(lists.mesh_depth_list(item.mesh), item.model);
          if (item.shadow_cookie) d_.gl.DepthRange(0.0, 1.0);
        }
        if (!plan.legacy_batches.batches) return;
        // A tile draws the batches that reach it (core culls; the tiling is this backend's).
        for (int b : core::depth_batches_in_clip(*plan.legacy_batches.batches,
                                                 plan.legacy_batches.sun_map, tile_clip_from_world))
          draw(lists.depth_batch_list(b), glm::mat4(1.0f));
      },
      fb_w, fb_h, GL_FRONT, s.polygon_offset_factor, s.polygon_offset_units);
}

void ShadowMaps::render_drop(const core::FramePlan& plan, const DisplayLists& lists, int fb_w,
                             int fb_h) {
  const core::DropShadowPlan& p = plan.drop_shadow;
  d_.gl.ActiveTexture(GL_TEXTURE0);
  ensure(drop_, drop_size_, p.resolution);
  render(
      p.box.world_to_box, p.resolution,
      [&](const Draw& draw, const glm::mat4&) {
        draw(lists.mesh_depth_list(p.caster_mesh), p.caster_model);
      },
      fb_w, fb_h, GL_BACK, 0.0f, 0.0f);
}

void bind_shadow_lookup(Gl14Device& d, int unit, GLuint tex, const std::array<glm::vec4, 4>& planes,
                        float r_bias) {
  auto& gl = d.gl;
  gl.ActiveTexture(GL_TEXTURE0 + unit);
  gl.Enable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, tex);
  gl.MatrixMode(GL_MODELVIEW);
  gl.PushMatrix();
  gl.LoadIdentity();  // GL_EYE_PLANE is taken through the inverse modelview: eye-space planes
  const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
  const GLenum enables[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                             GL_TEXTURE_GEN_Q};
  for (int c = 0; c < 4; ++c) {
    glm::vec4 p = planes[c];
    if (c == 2) p -= r_bias * planes[3];
    gl.TexGeni(coords[c], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    gl.TexGenfv(coords[c], GL_EYE_PLANE, glm::value_ptr(p));
    gl.Enable(enables[c]);
  }
  gl.PopMatrix();
  gl.MatrixMode(GL_TEXTURE);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
}

void unbind_shadow_lookup(Gl14Device& d, int unit) {
  auto& gl = d.gl;
  gl.ActiveTexture(GL_TEXTURE0 + unit);
  for (GLenum e : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q})
    gl.Disable(e);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.Disable(GL_TEXTURE_2D);
  gl.ActiveTexture(GL_TEXTURE0);
}

}  // namespace twinlight::legacy
