// report_pictures.cpp: the pictures beside the report's page: each backend's colour, each AOV both
// produce (EXR, and a PNG by a stated mapping), the difference images, the SSAO frames and the
// ground truths.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/reference/ssao_error.hpp"
#include "core/scene_io/image_io.hpp"
#include "core/sh/tone_map.hpp"
#include "platforms/apps/cli/report/report.hpp"

namespace twinlight::cli {
namespace {

enum class Mapping { kColor, kNormal, kDepth, kGrey };

Mapping mapping_of(const std::string& aov) {
  if (aov == "ambient" || aov == "direct") return Mapping::kColor;
  if (aov == "normal") return Mapping::kNormal;
  if (aov == "depth") return Mapping::kDepth;
  return Mapping::kGrey;
}

struct DepthRange {
  float lo = 0.0f, hi = 1.0f;
};

DepthRange depth_range(const core::Aov& depth) {
  DepthRange r{1e30f, -1e30f};
  for (float d : depth.data) {
    if (d <= 0.0f) continue;
    r.lo = std::min(r.lo, d);
    r.hi = std::max(r.hi, d);
  }
  if (r.hi < r.lo) return {0.0f, 1.0f};
  if (r.hi == r.lo) r.hi = r.lo + 1.0f;
  return r;
}

std::vector<uint8_t> visualise(const core::Aov& aov, int w, int h, Mapping m, DepthRange dr = {}) {
  std::vector<uint8_t> rgba(static_cast<size_t>(w) * h * 4, 255);
  const auto to8 = [](float v) {
    return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  for (size_t p = 0; p < static_cast<size_t>(w) * h; ++p) {
    const float* v = aov.data.data() + p * aov.channels;
    for (int c = 0; c < 3; ++c) {
      const float x = v[std::min(c, aov.channels - 1)];
      float out = 0.0f;
      switch (m) {
        case Mapping::kColor:
          out = core::srgb_oetf(std::clamp(x, 0.0f, 1.0f));
          break;
        case Mapping::kNormal:
          out = 0.5f + 0.5f * x;
          break;
        case Mapping::kDepth:
          out = x <= 0.0f ? 0.0f : 1.0f - (x - dr.lo) / (dr.hi - dr.lo);
          break;
        case Mapping::kGrey:
          out = x;
          break;
      }
      rgba[p * 4 + c] = to8(out);
    }
  }
  return rgba;
}

// |a - b| * gain of two RGBA8 pictures (OIIO absdiff, then a gain), to a PNG.
core::Status write_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int w,
                              int h, float gain, const std::string& path) {
  namespace IBA = OIIO::ImageBufAlgo;
  const OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf ia(spec, const_cast<uint8_t*>(a.data())), ib(spec, const_cast<uint8_t*>(b.data()));
  OIIO::ImageBuf d = IBA::absdiff(IBA::channels(ia, 3, {0, 1, 2}), IBA::channels(ib, 3, {0, 1, 2}));
  d = IBA::mul(d, gain);
  d = IBA::clamp(d, 0.0f, 1.0f);
  if (!d.write(path, OIIO::TypeDesc::UINT8))
    return core::bad_input(path + ": cannot write: " + core::one_line(d.geterror()));
  return {};
}

// The ambient AOV's difference in linear units x 50 (as the README's picture).
std::vector<uint8_t> ambient_difference(const core::Aov& am, const core::Aov& al, int w, int h) {
  std::vector<uint8_t> d(static_cast<size_t>(w) * h * 4, 255);
  for (size_t p = 0; p < static_cast<size_t>(w) * h; ++p) {
    for (int c = 0; c < 3; ++c) {
      const float x = std::abs(am.data[p * 3 + c] - al.data[p * 3 + c]) * 50.0f;
      d[p * 4 + c] = static_cast<uint8_t>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255));
    }
  }
  return d;
}

}  // namespace

std::string mapping_text(const std::string& aov) {
  switch (mapping_of(aov)) {
    case Mapping::kColor:
      return "sRGB(clamp(v, 0, 1)) per channel, exposure 1";
    case Mapping::kNormal:
      return "0.5 + 0.5 n (view space: +x red, +y green, toward the camera blue)";
    case Mapping::kDepth:
      return "1 - (d - d<sub>min</sub>) / (d<sub>max</sub> - d<sub>min</sub>) over covered pixels "
             "(near white, far black; the range of the modern frame), background black";
    case Mapping::kGrey:
      return "grey = clamp(v, 0, 1), linear";
  }
  return "";
}

core::Status write_pictures(const ReportOptions& o, const Collected& c, const Metrics& m) {
  const int w = c.width, h = c.height;
  const auto out = [&](const std::string& name) {
    return (std::filesystem::path(o.out_dir) / name).string();
  };
  const auto png = [&](const std::string& name, const std::vector<uint8_t>& rgba) {
    return core::write_png_rgba8(out(name), w, h, rgba);
  };
  const BackendRun& mod = c.runs[0];
  const BackendRun& leg = c.runs[1];
  if (m.ao_truth) {
    if (auto r = png("ao_truth.png", visualise(*m.ao_truth, w, h, Mapping::kGrey)); !r) return r;
    const core::Aov v = core::ao_visibility(*m.ao_truth);
    if (auto r = png("v_truth.png", visualise(v, w, h, Mapping::kGrey)); !r) return r;
  }
  for (const SsaoRun& r : c.ssao) {
    if (!r.built) continue;
    const core::Aov& ao = r.frame.aovs.at(core::AovId::kAo);
    if (auto e = png("ao_" + r.method + ".png", visualise(ao, w, h, Mapping::kGrey)); !e) return e;
    const core::Aov v = core::ao_visibility(ao);
    if (auto e = png("v_" + r.method + ".png", visualise(v, w, h, Mapping::kGrey)); !e) return e;
  }
  for (const BackendRun& r : c.runs) {
    if (auto e = png("color_" + r.name + ".png", r.aov_frame.color); !e) return e;
  }
  if (auto e = write_difference(mod.aov_frame.color, leg.aov_frame.color, w, h, 10.0f,
                                out("diff_color_x10.png"));
      !e)
    return e;
  const DepthRange dr = mod.aov_frame.aovs.count(core::AovId::kDepth)
                            ? depth_range(mod.aov_frame.aovs.at(core::AovId::kDepth))
                            : DepthRange{};
  const core::AovSet both = mod.aovs & leg.aovs;
  for (const core::AovId id : both.ids()) {
    const std::string a(core::aov_name(id));
    for (const BackendRun& r : c.runs) {
      const core::Aov& aov = r.aov_frame.aovs.at(id);
      if (auto e = core::write_exr(out(a + "_" + r.name + ".exr"), w, h, aov); !e) return e;
      if (auto e = png(a + "_" + r.name + ".png", visualise(aov, w, h, mapping_of(a), dr)); !e)
        return e;
    }
  }
  if (both.has(core::AovId::kAmbient)) {
    if (auto e = png("diff_ambient_x50.png",
                     ambient_difference(mod.aov_frame.aovs.at(core::AovId::kAmbient),
                                        leg.aov_frame.aovs.at(core::AovId::kAmbient), w, h));
        !e)
      return e;
  }
  return png("shadow_reference.png", visualise(m.shadow_ref.visibility, w, h, Mapping::kGrey));
}

}  // namespace twinlight::cli
