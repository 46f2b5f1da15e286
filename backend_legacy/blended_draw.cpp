#include "backend_legacy/blended_draw.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_legacy/base_color_textures.hpp"
#include "backend_legacy/scene_draw.hpp"

namespace twinlight::legacy {

void draw_blended(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                  const VertexColor& color,
                  const std::function<void(const core::DrawItem&)>& per_draw, DrawSet set) {
  auto& gl = d.gl;
  std::vector<glm::vec4> colors;
  gl.MatrixMode(GL_MODELVIEW);
  auto object = [&](const core::DrawItem& item, size_t i) {
    per_draw(item);
    gl.LoadMatrixf(glm::value_ptr(item.model_view));
    const std::vector<float>& blend = plan.vertex_blend[i];
    if (blend.empty()) {
      gl.Color4fv(glm::value_ptr(color(item, 0.0f)));
      lists.call(item.mesh);
      return;
    }
    const core::Mesh& mesh = (*plan.meshes)[item.mesh];
    colors.resize(blend.size());
    for (size_t v = 0; v < blend.size(); ++v) colors[v] = color(item, blend[v]);
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_NORMAL_ARRAY);
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.VertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    gl.NormalPointer(GL_FLOAT, 0, mesh.normals.data());
    gl.ColorPointer(4, GL_FLOAT, 0, colors.data());
    const bool uv = mesh.uvs.size() == mesh.positions.size();
    if (uv) {
      gl.ClientActiveTexture(GL_TEXTURE0 + kBaseColorUnit);
      gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
      gl.TexCoordPointer(2, GL_FLOAT, 0, mesh.uvs.data());
    }
    gl.DrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT,
                    mesh.indices.data());
    if (uv) {
      gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
      gl.ClientActiveTexture(GL_TEXTURE0);
    }
    gl.DisableClientState(GL_COLOR_ARRAY);
    gl.DisableClientState(GL_NORMAL_ARRAY);
    gl.DisableClientState(GL_VERTEX_ARRAY);
  };
  // No volume reaches a batch's members (core/plan/batch_eligibility.hpp): blend 0 throughout.
  auto batch = [&](const core::DrawItem& b) {
    per_draw(b);
    gl.LoadMatrixf(glm::value_ptr(b.model_view));
    gl.Color4fv(glm::value_ptr(color(b, 0.0f)));
    lists.call_batch(b.mesh);
  };
  for_each_main_draw(plan, object, batch, set);
  gl.LoadIdentity();
}

}  // namespace twinlight::legacy
