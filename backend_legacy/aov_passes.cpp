#include "backend_legacy/aov_passes.hpp"

#include <cstring>

#include "backend_legacy/blended_draw.hpp"
#include "backend_legacy/color_pass.hpp"
#include "backend_legacy/scene_draw.hpp"
#include "core/base/view.hpp"

namespace twinlight::legacy {
namespace {

void replace_with_texture(Gl14Device& d, GLenum target, GLuint texture) {
  auto& gl = d.gl;
  gl.ActiveTexture(GL_TEXTURE0);
  gl.Enable(target);
  gl.BindTexture(target, texture);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

// Disables `target` and texgen on the active unit, then makes unit 0 active.
void end_texture(Gl14Device& d, GLenum target) {
  unbind_texgen(d);
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  d.gl.BindTexture(target, 0);
  d.gl.Disable(target);
  d.gl.ActiveTexture(GL_TEXTURE0);
}

template <class T>
std::vector<T> flip_rows(std::vector<T> raw, int width, int height, int channels) {
  std::vector<T> out(raw.size());
  const size_t row = static_cast<size_t>(width) * channels;
  for (int y = 0; y < height; ++y)
    std::memcpy(&out[(height - 1 - y) * row], &raw[y * row], row * sizeof(T));
  return out;
}

core::Aov decode_rgb(const std::vector<uint8_t>& rgba, const std::vector<float>& depth,
                     const std::function<glm::vec3(const uint8_t*)>& f) {
  core::Aov aov{3, std::vector<float>(depth.size() * 3, 0.0f)};
  for (size_t p = 0; p < depth.size(); ++p) {
    if (depth[p] >= 1.0f) continue;
    const glm::vec3 v = f(&rgba[4 * p]);
    aov.data[3 * p + 0] = v.r;
    aov.data[3 * p + 1] = v.g;
    aov.data[3 * p + 2] = v.b;
  }
  return aov;
}

}  // namespace

void ambient_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                  const LookupTextures& tex) {
  begin_pass(d, plan);
  disable_lighting(d);
  replace_with_texture(d, GL_TEXTURE_2D, tex.get(Table::kLightAov));
  bind_sphere_texgen(d);
  if (plan.volumes.empty()) {
    draw_all(d, plan, lists, [](const core::DrawItem&) {});
  } else {
    // Both AOV tables share one encoding (core), so the mix decodes with either's range.
    unit_mix_toward_texture_by_primary_alpha(d, 1, tex.get(Table::kDarkAov));
    draw_blended(
        d, plan, lists, [](const core::DrawItem&, float b) { return glm::vec4(1, 1, 1, b); },
        [](const core::DrawItem&) {});
    end_texture(d, GL_TEXTURE_2D);  // unit 1
  }
  end_texture(d, GL_TEXTURE_2D);
}

void volume_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists) {
  begin_pass(d, plan);
  disable_lighting(d);
  draw_blended(
      d, plan, lists, [](const core::DrawItem&, float b) { return glm::vec4(b, b, b, 1); },
      [](const core::DrawItem&) {});
}

void direct_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                 const LookupTextures& tex) {
  begin_pass(d, plan);
  disable_lighting(d);
  // The sun cube at the AOV's gain (core/sh/sun_cube.hpp): I c max(0, n.l) per pixel, unshadowed.
  d.gl.ActiveTexture(GL_TEXTURE0);
  d.gl.Enable(GL_TEXTURE_CUBE_MAP);
  d.gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.get(SunTable::kAov));
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  bind_cube_texgen(d);
  draw_all(d, plan, lists, [](const core::DrawItem&) {});
  end_texture(d, GL_TEXTURE_CUBE_MAP);
}

void normal_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                 const LookupTextures& tex) {
  begin_pass(d, plan);
  disable_lighting(d);
  replace_with_texture(d, GL_TEXTURE_CUBE_MAP, tex.normal_cube());
  bind_cube_texgen(d);
  draw_all(d, plan, lists, [](const core::DrawItem&) {});
  end_texture(d, GL_TEXTURE_CUBE_MAP);
}

std::vector<uint8_t> read_rgba8(Gl14Device& d, int width, int height) {
  std::vector<uint8_t> raw(static_cast<size_t>(width) * height * 4);
  d.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  d.gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  return flip_rows(std::move(raw), width, height, 4);
}

const std::vector<uint16_t>& read_rgba16_bottom_up(Gl14Device& d, int width, int height,
                                                   std::vector<uint16_t>& buffer) {
  buffer.resize(static_cast<size_t>(width) * height * 4);
  d.gl.PixelStorei(GL_PACK_ALIGNMENT, 2);
  d.gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_SHORT, buffer.data());
  return buffer;
}

std::vector<float> read_depth(Gl14Device& d, int width, int height) {
  std::vector<float> raw(static_cast<size_t>(width) * height);
  d.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  d.gl.ReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, raw.data());
  return flip_rows(std::move(raw), width, height, 1);
}

core::Aov decode_ambient(const std::vector<uint8_t>& rgba, const std::vector<float>& depth,
                         const core::SphereLut& lut) {
  return decode_rgb(rgba, depth, [&](const uint8_t* c) { return lut.decode(c); });
}

core::Aov decode_direct(const std::vector<uint8_t>& rgba, const std::vector<float>& depth,
                        float gain) {
  return decode_rgb(
      rgba, depth, [&](const uint8_t* c) { return glm::vec3(c[0], c[1], c[2]) / (255.0f * gain); });
}

core::Aov decode_normal(const std::vector<uint8_t>& rgba, const std::vector<float>& depth) {
  return decode_rgb(rgba, depth, [](const uint8_t* c) {
    return glm::normalize(glm::vec3(c[0], c[1], c[2]) / 127.5f - 1.0f);
  });
}

core::Aov decode_depth(const std::vector<float>& depth, float near, float far) {
  core::Aov aov{1, std::vector<float>(depth.size(), 0.0f)};
  for (size_t p = 0; p < depth.size(); ++p) {
    if (depth[p] < 1.0f) aov.data[p] = core::linear_depth_from_window(depth[p], near, far);
  }
  return aov;
}

}  // namespace twinlight::legacy

namespace twinlight::legacy {

core::Aov decode_volume(const std::vector<uint8_t>& rgba, const std::vector<float>& depth) {
  core::Aov aov{1, std::vector<float>(depth.size(), 0.0f)};
  for (size_t p = 0; p < depth.size(); ++p) {
    if (depth[p] < 1.0f) aov.data[p] = rgba[4 * p] / 255.0f;
  }
  return aov;
}

}  // namespace twinlight::legacy
