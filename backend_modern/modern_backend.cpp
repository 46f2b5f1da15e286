// modern_backend.cpp: core::Backend over GL 4.5 core. One frame: depth pre-pass (under Hi-Z its
// occluders, the pyramid and culling, then the rest of it), vo's depth layers, occlusion
// queries, volumes, SSAO, shadow cascades and mask, drop shadow, the bilateral filter, the main
// pass, readback; each pass lives in its own file.
#include "backend_modern/modern_backend.hpp"

#include <algorithm>
#include <functional>

#include "backend_modern/depth_prepass.hpp"
#include "backend_modern/draw_stream.hpp"
#include "backend_modern/drop_shadow_pass.hpp"
#include "backend_modern/forward_pass.hpp"
#include "backend_modern/gl_device.hpp"
#include "backend_modern/hiz_culling.hpp"
#include "backend_modern/mesh_cache.hpp"
#include "backend_modern/occlusion_queries.hpp"
#include "backend_modern/pixel_pack.hpp"
#include "backend_modern/render_targets.hpp"
#include "backend_modern/shadow_cascade_pass.hpp"
#include "backend_modern/shadow_mask_pass.hpp"
#include "backend_modern/ssao_pass.hpp"
#include "backend_modern/texture_cache.hpp"
#include "backend_modern/volume_pass.hpp"

namespace twinlight::modern {
namespace {

using core::AovId;
const core::AovSet kAovs = {AovId::kAmbient, AovId::kDirect, AovId::kNormal,      AovId::kDepth,
                            AovId::kVolume,  AovId::kAoRaw,  AovId::kAo,          AovId::kAoReference,
                            AovId::kShadow,  AovId::kShadowRaw};

GLADapiproc load_proc(void* user, const char* name) {
  return reinterpret_cast<GLADapiproc>((*static_cast<const core::GetProcAddress*>(user))(name));
}

// Reads one attachment into a top-row-first buffer of `channels` floats (or bytes for colour).
template <class T>
void read_rows(PixelPack& pack, GLuint fbo, int attachment, int w, int h, GLenum format,
               GLenum type, int channels, std::vector<T>& out) {
  out.resize(static_cast<size_t>(w) * h * channels);
  pack.read(fbo, attachment, w, h, format, type, sizeof(T) * channels, out.data());
}

class ModernBackend final : public core::Backend {
 public:
  ModernBackend()
      : meshes_(d_),
        textures_(d_),
        stream_(d_),
        targets_(d_),
        prepass_(d_),
        volumes_(d_),
        ssao_(d_),
        forward_(d_),
        cascades_(d_),
        mask_(d_),
        drop_(d_),
        queries_(d_),
        hiz_(d_),
        pack_(d_) {}

  core::Status init(const core::GetProcAddress& gpa) {
    const int version =
        gladLoadGLContextUserPtr(&d_.gl, load_proc, const_cast<core::GetProcAddress*>(&gpa));
    if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45) {
      return core::Error{"modern backend: the context does not give OpenGL 4.5",
                         core::ErrorKind::kNoGl};
    }
    d_.renderer = reinterpret_cast<const char*>(d_.gl.GetString(GL_RENDERER));
    d_.software = d_.renderer.find("llvmpipe") != std::string::npos ||
                  d_.renderer.find("softpipe") != std::string::npos;
    d_.install_debug_callback();
    for (auto ok : {forward_.init(), prepass_.init(), volumes_.init(), ssao_.init(),
                    cascades_.init(), mask_.init(), drop_.init(), queries_.init(), hiz_.init()}) {
      if (!ok) return ok.error();
    }
    if (auto e = d_.take_errors("modern init")) return core::Error{*e, core::ErrorKind::kNoGl};
    return {};
  }

  core::BackendKind kind() const override { return core::BackendKind::kModern; }
  core::AovSet supported_aovs() const override { return kAovs; }
  std::string timing_method() const override {
    return d_.software ? "glFinish+cpu_clock" : "GL_TIME_ELAPSED";
  }

  core::Result<core::Frame> render(const core::FramePlan& plan,
                                   const core::FrameRequest& req) override {
    for (AovId a : (req.aovs - kAovs).ids())
      return core::bad_input("modern backend: AOV '" + std::string(core::aov_name(a)) +
                             "' is not produced here");
    if (plan.target == core::PlanTarget::kLegacy) {
      return core::bad_input(
          "modern backend: the frame was planned for the legacy backend only (PlanTarget)");
    }
    if (plan.occlusion == core::Occlusion::kHiZ && plan.submission != core::Submission::kMultiDraw) {
      return core::bad_input(
          "modern backend: Hi-Z culling writes multi-draw commands; the plan submits per draw");
    }
    core::Frame frame;
    frame.width = plan.width;
    frame.height = plan.height;
    const bool aovs = !req.aovs.empty();
    meshes_.sync(*plan.meshes, plan.geometry_revision);
    stream_.upload(plan, plan.submission == core::Submission::kMultiDraw, meshes_.vao());
    textures_.sync(plan.textures, plan.geometry_revision);
    targets_.ensure(plan.width, plan.height);
    if (auto e = check_ao_request(plan, req); !e) return e.error();
    const bool ssao = plan.ssao.method != core::SsaoMethod::kOff;
    const bool shadows = plan.shadows.enabled && !plan.shadows.cascades.empty();
    if (auto e = check_shadow_request(shadows, req); !e) return e.error();
    const bool prepassed = !plan.volumes.empty() || ssao || shadows;
    // Hi-Z writes the main pass's commands now; the main pass draws them as they are.
    const bool hiz = plan.occlusion == core::Occlusion::kHiZ && prepassed &&
                     plan.submission == core::Submission::kMultiDraw;
    // Under Hi-Z with occluders and other draws, the pre-pass draws the occluders, the pyramid is
    // built from their depth, and the rest of the pre-pass draws what it does not hide.
    const core::MainCulling& main = plan.main_culling;
    const bool two_phase = hiz && main.occluders > 0 && main.occluders < main.drawn;
    if (two_phase) frame.counters["prepass_occluders"] = main.occluders;
    const bool back = ssao && plan.ssao.back_faces;
    const bool second = back && plan.ssao.second_front;
    if (prepassed) {
      PassTimer t(d_, &frame, core::Pass::kDepth, req.time_passes);
      prepass_.draw(plan, meshes_, stream_, two_phase);
    }
    if (hiz) {
      PassTimer t(d_, &frame, core::Pass::kHiZ, req.time_passes);
      forward_.set_visible(nullptr);  // not a former frame's query results
      // The depth layers draw the main list (every main-visible draw) culled by their own rule.
      forward_.prepare(plan, meshes_, stream_, {.layers = back, .prepass_rest = two_phase});
      hiz_.cull(plan, prepass_.depth_texture(), stream_, forward_.staged_slots());
    }
    if (two_phase) {
      PassTimer t(d_, &frame, core::Pass::kDepth, req.time_passes);
      prepass_.draw_rest(plan, meshes_, stream_);
    }
    if (back) {
      PassTimer t(d_, &frame, core::Pass::kDepthBack, req.time_passes);
      if (second) {
        prepass_.draw_back_and_second_front(plan, meshes_, stream_, hiz);
      } else {
        prepass_.draw_back(plan, meshes_, stream_, hiz);
      }
    }
    // With the second front layer, one texture holds both layers (r back, g second front).
    const GLuint back_layers = second ? prepass_.back_and_second_front_texture()
                                      : prepass_.back_texture();
    ssao_.set_back_depth(back ? back_layers : 0);
    ssao_.set_second_front(second ? back_layers : 0);
    // Issued now, read just before the main pass: the SSAO and shadow passes hide the wait.
    const bool query = plan.occlusion == core::Occlusion::kQueries && prepassed;
    if (query) {
      PassTimer t(d_, &frame, core::Pass::kOcclusionQueries, req.time_passes);
      queries_.issue(plan, prepass_.fbo());
    }
    GLuint keep = 0, ao = 0;
    if (!plan.volumes.empty()) {
      PassTimer t(d_, &frame, core::Pass::kVolumes, req.time_passes);
      volumes_.draw(plan, prepass_.depth_texture());
      keep = volumes_.keep_texture();
    }
    if (shadows) cascades_.draw(plan, meshes_, stream_, &frame, req.time_passes);
    const bool drop = shadows && plan.drop_shadow.enabled;  // b of the target the mask fills
    if (drop) drop_.draw_map(plan, meshes_, &frame, req.time_passes);
    if (ssao || shadows) {
      // The shadow mask goes into the shared target's g channel before the bilateral filter.
      std::function<void(GLuint)> write_shadows;
      if (shadows) {
        write_shadows = [&](GLuint target) {
          mask_.draw(plan, prepass_.depth_texture(), cascades_.depth_array(), ssao_.raw(), &frame,
                     req.time_passes);
          if (drop)
            drop_.draw_mask(plan, prepass_.depth_texture(), target, &frame, req.time_passes);
        };
      }
      ssao_.draw(plan, prepass_.depth_texture(), &frame, req.time_passes, write_shadows);
      if (ssao) ao = ssao_.filtered();
    }
    forward_.set_shadow(shadows ? ssao_.filtered() : 0);
    if (query) queries_.read(plan, &frame);
    forward_.set_visible(query ? &queries_.visible() : nullptr);
    targets_.use_depth(prepassed ? prepass_.depth_texture() : 0);
    {
      PassTimer t(d_, &frame, core::Pass::kMain, req.time_passes);
      forward_.draw(plan, meshes_, stream_, textures_, targets_, keep, ao, aovs);
    }
    if (hiz) hiz_.read_counts(&frame);
    {
      PassTimer t(d_, &frame, core::Pass::kReadback, req.time_passes);
      if (req.read_color) {
        read_rows(pack_, targets_.fbo(), kColor, plan.width, plan.height, GL_RGBA, GL_UNSIGNED_BYTE, 4,
                  frame.color);
      }
      for (AovId a : req.aovs.ids()) read_aov(plan, a, frame);
    }
    if (auto e = d_.take_errors("modern frame")) return core::Error{*e, core::ErrorKind::kNoGl};
    return frame;
  }

 private:
  // AO AOVs exist only where the plan has SSAO (and ao_reference only where it asked for it).
  static core::Status check_ao_request(const core::FramePlan& plan, const core::FrameRequest& req) {
    for (AovId a : req.aovs.ids()) {
      if (!core::is_ao(a)) continue;
      if (plan.ssao.method == core::SsaoMethod::kOff) {
        return core::bad_input("modern backend: AOV '" + std::string(core::aov_name(a)) +
                               "' needs SSAO on (--ssao vo)");
      }
      if (a == AovId::kAoReference && !plan.ssao.reference) {
        return core::bad_input(
            "modern backend: AOV 'ao_reference' was not planned (PlanSettings::ssao_reference)");
      }
    }
    return {};
  }

  static core::Status check_shadow_request(bool shadows, const core::FrameRequest& req) {
    if (shadows || !(req.aovs.has(AovId::kShadow) || req.aovs.has(AovId::kShadowRaw))) return {};
    return core::bad_input("modern backend: AOV 'shadow' needs shadows on (PlanSettings::shadows)");
  }

  void read_texture_red(GLuint tex, int w, int h, std::vector<float>& out, int channel = 0) {
    std::vector<float> rgba(static_cast<size_t>(w) * h * 4);
    d_.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    d_.gl.GetTextureImage(tex, 0, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * sizeof(float)),
                          rgba.data());
    out.assign(static_cast<size_t>(w) * h, 0.0f);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x)
        out[(h - 1 - y) * size_t(w) + x] = rgba[4 * (y * size_t(w) + x) + channel];
    }
  }

  void read_aov(const core::FramePlan& plan, AovId name, core::Frame& frame) {
    core::Aov aov;
    if (name == AovId::kShadow || name == AovId::kShadowRaw) {
      // g (world) x b (drop) of the AO/shadow target: after the bilateral filter, or before it.
      const GLuint tex = name == AovId::kShadow ? ssao_.filtered() : ssao_.raw();
      read_texture_red(tex, plan.width, plan.height, aov.data, 1);
      std::vector<float> drop;
      read_texture_red(tex, plan.width, plan.height, drop, 2);
      for (size_t i = 0; i < aov.data.size(); ++i) aov.data[i] *= drop[i];
      frame.aovs[name] = std::move(aov);
      return;
    }
    if (core::is_ao(name)) {
      const GLuint tex = name == AovId::kAoRaw ? ssao_.raw()
                         : name == AovId::kAo  ? ssao_.filtered()
                                               : ssao_.reference();
      read_texture_red(tex, plan.width, plan.height, aov.data);
      frame.aovs[name] = std::move(aov);
      return;
    }
    std::vector<float> rgba;
    const int w = plan.width, h = plan.height;
    if (name == AovId::kDepth || name == AovId::kVolume) {
      aov.channels = 1;
      const int att = name == AovId::kDepth ? kDepthLinear : kVolume;
      read_rows(pack_, targets_.fbo(), att, w, h, GL_RED, GL_FLOAT, 1, aov.data);
    } else {
      const int att = name == AovId::kAmbient ? kAmbient : name == AovId::kDirect ? kDirect : kNormal;
      read_rows(pack_, targets_.fbo(), att, w, h, GL_RGB, GL_FLOAT, 3, aov.data);
      aov.channels = 3;
    }
    frame.aovs[name] = std::move(aov);
  }

  GlDevice d_;
  MeshCache meshes_;
  TextureCache textures_;
  DrawStream stream_;
  RenderTargets targets_;
  DepthPrepass prepass_;
  VolumePass volumes_;
  SsaoPass ssao_;
  ForwardPass forward_;
  ShadowCascadePass cascades_;
  ShadowMaskPass mask_;
  DropShadowPass drop_;
  OcclusionQueries queries_;
  HizCulling hiz_;
  PixelPack pack_;
};

}  // namespace

core::Result<std::unique_ptr<core::Backend>> create_backend(const core::GetProcAddress& gpa) {
  auto b = std::make_unique<ModernBackend>();
  auto ok = b->init(gpa);
  if (!ok) return ok.error();
  return std::unique_ptr<core::Backend>(std::move(b));
}

}  // namespace twinlight::modern
