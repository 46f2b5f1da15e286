// legacy_backend.cpp: core::Backend over GL 1.4 fixed function: display lists, the per-frame
// sphere tables, the colour pass, and one extra pass per requested AOV.
#include "backend_legacy/legacy_backend.hpp"

#include <algorithm>

#include "backend_legacy/aov_passes.hpp"
#include "backend_legacy/base_color_pass.hpp"
#include "backend_legacy/base_color_textures.hpp"
#include "backend_legacy/color_pass.hpp"
#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/lit_pass.hpp"
#include "backend_legacy/gl14_device.hpp"
#include "backend_legacy/lookup_textures.hpp"
#include "backend_legacy/shadow_map_pass.hpp"
#include "backend_legacy/shadow_passes.hpp"
#include "backend_legacy/sun_pass.hpp"
#include "core/sh/tone_map.hpp"

namespace twinlight::legacy {
namespace {

using core::AovId;
const core::AovSet kAovs = {AovId::kAmbient, AovId::kDirect, AovId::kNormal,
                            AovId::kDepth,   AovId::kVolume, AovId::kShadow};

GLADapiproc load_proc(void* user, const char* name) {
  return reinterpret_cast<GLADapiproc>((*static_cast<const core::GetProcAddress*>(user))(name));
}

class LegacyBackend final : public core::Backend {
 public:
  LegacyBackend() : lists_(d_), textures_(d_), base_colors_(d_), shadows_(d_) {}

  core::Status init(const core::GetProcAddress& gpa) {
    const int version =
        gladLoadGLContextUserPtr(&d_.gl, load_proc, const_cast<core::GetProcAddress*>(&gpa));
    if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 14 ||
        !d_.gl.TexGeni) {
      return core::Error{
          "legacy backend: the context gives no OpenGL 1.4 fixed-function pipeline "
          "(a core profile has none)",
          core::ErrorKind::kNoGl};
    }
    const char* version_string = reinterpret_cast<const char*>(d_.gl.GetString(GL_VERSION));
    if (version_string && std::string(version_string).find("Core Profile") != std::string::npos) {
      return core::Error{std::string("legacy backend: a core-profile context (") + version_string +
                             ") has no fixed-function pipeline; it needs a compatibility context",
                         core::ErrorKind::kNoGl};
    }
    // The sun pass's four PCF taps and its sun unit, then the base-colour unit; the one-pass
    // chain's ambient, four taps, lit cube and albedo unit: within the Wii's eight texture
    // coordinates.
    GLint units = 0;
    d_.gl.GetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    const int needed = std::max(kBaseColorUnit + 1, lit_pass_units(4));
    if (units < needed) {
      return core::Error{"legacy backend: the context has " + std::to_string(units) +
                             " texture units; the lighting passes need " + std::to_string(needed),
                         core::ErrorKind::kNoGl};
    }
    GLint viewport[4] = {};
    d_.gl.GetIntegerv(GL_VIEWPORT, viewport);
    fb_width_ = viewport[2];
    fb_height_ = viewport[3];
    textures_.init();
    if (auto e = d_.take_errors("legacy init")) return core::Error{*e, core::ErrorKind::kNoGl};
    return {};
  }

  core::BackendKind kind() const override { return core::BackendKind::kLegacy; }
  core::AovSet supported_aovs() const override { return kAovs; }
  std::string timing_method() const override { return "glFinish+cpu_clock"; }

  core::Result<core::Frame> render(const core::FramePlan& plan,
                                   const core::FrameRequest& req) override {
    for (AovId a : (req.aovs - kAovs).ids())
      return core::bad_input("legacy backend: AOV '" + std::string(core::aov_name(a)) +
                             "' is not produced here");
    if (plan.target == core::PlanTarget::kModern) {
      return core::bad_input(
          "legacy backend: the frame was planned for the modern backend only (PlanTarget)");
    }
    if (plan.width > fb_width_ || plan.height > fb_height_) {
      return core::bad_input("legacy backend: frame " + std::to_string(plan.width) + "x" +
                             std::to_string(plan.height) +
                             " is larger than the context's framebuffer");
    }
    core::Frame frame;
    frame.width = plan.width;
    frame.height = plan.height;
    lists_.sync(*plan.meshes, plan.geometry_revision);
    lists_.sync_batches(plan.legacy_batches.batches);
    base_colors_.sync(plan.textures, plan.geometry_revision);
    if (auto e = render_shadow_maps(plan, frame, req.time_passes))
      return core::Error{*e, core::ErrorKind::kNoGl};
    {
      PassTimer t(d_, &frame, core::Pass::kMain, req.time_passes);
      textures_.upload(Table::kLightColor, plan.ambient_lut_color);
      // One pass for the draws no volume reaches where the plan baked the lit cube; the colour
      // and sun passes for the rest (every draw without the cube).
      const bool one_pass = plan.legacy_one_pass();
      const DrawSet rest = one_pass ? DrawSet::kBlended : DrawSet::kAll;
      if (one_pass) {
        textures_.upload(SunTable::kLit, plan.lit_cube.table);
        lit_pass(d_, plan, lists_, textures_, shadows_);
      }
      if (!one_pass || plan.vertex_blend.filled() > 0) {
        if (!plan.volumes.empty()) textures_.upload(Table::kDarkColor, plan.dark_lut_color);
        textures_.upload(SunTable::kColor, plan.sun_cube_color);
        color_pass(d_, plan, lists_, textures_, rest);
        sun_pass(d_, plan, lists_, textures_, shadows_, rest);
      }
      base_color_pass(d_, plan, lists_, base_colors_);
    }
    if (plan.drop_shadow.enabled) {
      PassTimer t(d_, &frame, core::Pass::kDropShadow, req.time_passes);
      drop_shadow_pass(d_, plan, lists_, shadows_, plan.drop_shadow.strength);
    }
    if (auto e = d_.take_errors("legacy colour and shadow passes"))
      return core::Error{*e, core::ErrorKind::kNoGl};
    if (req.read_color) {
      PassTimer t(d_, &frame, core::Pass::kReadback, req.time_passes);
      const std::vector<uint16_t>& linear =
          read_rgba16_bottom_up(d_, plan.width, plan.height, readback_);
      const auto& table = core::linear16_to_srgb8_table();
      const size_t row = static_cast<size_t>(plan.width) * 4;
      frame.color.resize(linear.size());
      for (int y = 0; y < plan.height; ++y) {
        const uint16_t* src = &linear[(plan.height - 1 - y) * row];
        uint8_t* dst = &frame.color[y * row];
        for (size_t i = 0; i < row; i += 4) {
          for (int c = 0; c < 3; ++c) dst[i + c] = table[src[i + c]];
          dst[i + 3] = 255;
        }
      }
    }
    if (!req.aovs.empty()) render_aovs(plan, req, frame);
    if (auto e = d_.take_errors("legacy frame")) return core::Error{*e, core::ErrorKind::kNoGl};
    return frame;
  }

 private:
  // The sun's one map and the drop shadow's, before the colour pass (they use the framebuffer).
  std::optional<std::string> render_shadow_maps(const core::FramePlan& plan, core::Frame& frame,
                                                bool time) {
    if (plan.legacy_shadow.enabled) {
      PassTimer t(d_, &frame, core::Pass::kSunMap, time);
      shadows_.render_sun(plan, lists_, fb_width_, fb_height_);
    }
    if (plan.drop_shadow.enabled) {
      PassTimer t(d_, &frame, core::Pass::kDropShadow, time);
      shadows_.render_drop(plan, lists_, fb_width_, fb_height_);
    }
    return d_.take_errors("legacy shadow maps");
  }

  void render_aovs(const core::FramePlan& plan, const core::FrameRequest& req, core::Frame& frame) {
    PassTimer t(d_, &frame, core::Pass::kAovs, req.time_passes);
    const int w = plan.width, h = plan.height;
    const std::vector<float> depth = read_depth(d_, w, h);  // the colour pass's depth buffer
    auto wants = [&](AovId id) { return req.aovs.has(id); };
    if (wants(AovId::kDepth)) frame.aovs[AovId::kDepth] = decode_depth(depth, plan.near, plan.far);
    if (wants(AovId::kAmbient)) {
      textures_.upload(Table::kLightAov, plan.ambient_lut_aov);
      textures_.upload(Table::kDarkAov, plan.dark_lut_aov);
      ambient_pass(d_, plan, lists_, textures_);
      frame.aovs[AovId::kAmbient] = decode_ambient(read_rgba8(d_, w, h), depth, plan.ambient_lut_aov);
    }
    if (wants(AovId::kDirect)) {
      textures_.upload(SunTable::kAov, plan.sun_cube_aov);
      direct_pass(d_, plan, lists_, textures_);
      frame.aovs[AovId::kDirect] = decode_direct(read_rgba8(d_, w, h), depth, plan.direct_aov_gain);
    }
    if (wants(AovId::kVolume)) {
      volume_pass(d_, plan, lists_);
      frame.aovs[AovId::kVolume] = decode_volume(read_rgba8(d_, w, h), depth);
    }
    if (wants(AovId::kNormal)) {
      normal_pass(d_, plan, lists_, textures_);
      frame.aovs[AovId::kNormal] = decode_normal(read_rgba8(d_, w, h), depth);
    }
    if (wants(AovId::kShadow)) {
      sun_shadow_aov_pass(d_, plan, lists_, shadows_, textures_);
      drop_shadow_pass(d_, plan, lists_, shadows_, 1.0f);
      frame.aovs[AovId::kShadow] = decode_shadow(read_rgba8(d_, w, h), depth);
    }
  }

  Gl14Device d_;
  DisplayLists lists_;
  LookupTextures textures_;
  BaseColorTextures base_colors_;
  ShadowMaps shadows_;
  int fb_width_ = 0, fb_height_ = 0;
  std::vector<uint16_t> readback_;  // the colour readback's buffer, kept across frames
};

}  // namespace

core::Result<std::unique_ptr<core::Backend>> create_backend(const core::GetProcAddress& gpa) {
  auto b = std::make_unique<LegacyBackend>();
  auto ok = b->init(gpa);
  if (!ok) return ok.error();
  return std::unique_ptr<core::Backend>(std::move(b));
}

}  // namespace twinlight::legacy
