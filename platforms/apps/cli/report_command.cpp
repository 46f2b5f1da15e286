// twinlight report: one self-contained HTML page (index.html, its PNGs beside it) with every
// figure the project measures for a scene: both backends' colour side by side, each AOV both
// produce (EXR beside a PNG made by a stated mapping), the difference images, the consistency
// figures (core/consistency.hpp, the tests' metric), each technique's error against its ground
// truth beside its cost, and plots (error against milliseconds; a bar per pass). A script in the
// page sets document.title to "report ok: N images" once every image has decoded, so a headless
// browser can check the page (tests/platforms/report_test.cpp).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/ao_truth.hpp"
#include "core/consistency.hpp"
#include "core/frame_plan.hpp"
#include "core/image_io.hpp"
#include "core/scene_loader.hpp"
#include "core/shadow_truth.hpp"
#include "core/tone_map.hpp"
#include "core/volume.hpp"
#include "platforms/cli/commands.hpp"
#include "platforms/cli/common.hpp"
#include "platforms/cli/plot_png.hpp"
#include "platforms/context/session.hpp"

namespace cli {
namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  std::string scene = "builtin:default";
  std::string out_dir = "report";
  std::string size = "640x480";
  std::string platform = "auto";
  int truth_samples = 64;
  bool allow_outside_files = false;
};

constexpr int kTimedFrames = 5;  // median of 5 after one warm-up frame

// How a float AOV becomes a PNG; the page states each mapping.
enum class Mapping { kColor, kNormal, kDepth, kGrey };

Mapping mapping_of(const std::string& aov) {
  if (aov == "ambient" || aov == "direct") return Mapping::kColor;
  if (aov == "normal") return Mapping::kNormal;
  if (aov == "depth") return Mapping::kDepth;
  return Mapping::kGrey;
}

std::string mapping_text(Mapping m) {
  switch (m) {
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

std::vector<uint8_t> visualise(const core::Aov& aov, int w, int h, Mapping m, DepthRange dr) {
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
core::Result<bool> write_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                                    int w, int h, float gain, const std::string& path) {
  namespace IBA = OIIO::ImageBufAlgo;
  const OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf ia(spec, const_cast<uint8_t*>(a.data())), ib(spec, const_cast<uint8_t*>(b.data()));
  OIIO::ImageBuf d = IBA::absdiff(IBA::channels(ia, 3, {0, 1, 2}), IBA::channels(ib, 3, {0, 1, 2}));
  d = IBA::mul(d, gain);
  d = IBA::clamp(d, 0.0f, 1.0f);
  if (!d.write(path, OIIO::TypeDesc::UINT8))
    return core::bad_input(path + ": cannot write: " + core::one_line(d.geterror()));
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Timed {
  double frame_ms = 0.0;
  std::map<std::string, double> pass_ms;  // medians
};

// Median frame and pass times of kTimedFrames colour frames after a warm-up frame.
core::Result<Timed> time_frames(core::Backend& b, const core::FramePlan& plan) {
  core::FrameRequest req;
  req.time_passes = true;
  std::vector<double> frame;
  std::map<std::string, std::vector<double>> passes;
  for (int i = 0; i <= kTimedFrames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto f = b.render(plan, req);
    if (!f) return f.error();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (i == 0) continue;
    frame.push_back(ms);
    for (const auto& [n, v] : f->pass_ms) passes[n].push_back(v);
  }
  Timed t;
  t.frame_ms = median(frame);
  for (auto& [n, v] : passes) t.pass_ms[n] = median(v);
  return t;
}

// Pixel-centre world positions from linear depth, then core::volumes_blend: the closed form the
// volume tests use. -1 where nothing was hit.
std::vector<float> volume_truth(const core::Scene& s, const core::FramePlan& plan,
                                const core::Aov& depth, int w, int h) {
  std::vector<float> out(depth.data.size(), -1.0f);
  const glm::mat4 inv_view = glm::inverse(plan.view);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float z = depth.data[static_cast<size_t>(y) * w + x];
      if (z <= 0.0f) continue;
      const glm::vec4 v =
          plan.inverse_projection * glm::vec4((x + 0.5f) / w * 2 - 1, 1 - (y + 0.5f) / h * 2, 1, 1);
      const glm::vec3 dir = glm::vec3(v) / v.w;
      const glm::vec3 p_view = dir * (z / -dir.z);
      out[static_cast<size_t>(y) * w + x] =
          core::volumes_blend(s.volumes, glm::vec3(inv_view * glm::vec4(p_view, 1)));
    }
  }
  return out;
}

// Mean |rendered - truth| where the truth is defined and either is above 0 (as volumes_test).
double mean_abs(const core::Aov& rendered, const std::vector<float>& truth) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t p = 0; p < truth.size(); ++p) {
    if (truth[p] < 0.0f || (truth[p] == 0.0f && rendered.data[p] == 0.0f)) continue;
    sum += std::abs(rendered.data[p] - truth[p]);
    ++n;
  }
  return n ? sum / n : 0.0;
}

// RMSE over covered pixels (depth > 0), as `twinlight bench` computes it for SSAO.
double rmse_covered(const core::Aov& a, const core::Aov& truth, const core::Aov& depth) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t p = 0; p < truth.data.size(); ++p) {
    if (depth.data[p] <= 0.0f) continue;
    sum += std::pow(a.data[p] - truth.data[p], 2);
    ++n;
  }
  return n ? std::sqrt(sum / n) : 0.0;
}

std::string fmt(double v, int decimals = 3) {
  if (std::isinf(v)) return "&infin;";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

struct BackendRun {
  std::string name, reason;
  core::Frame aov_frame;  // colour + the AOVs
  Timed timed;            // volumes on
  Timed timed_no_volumes;
  Timed timed_no_shadows;
  std::vector<std::string> aovs;
};

struct SsaoRow {
  std::string method;
  bool built = false;
  std::string note;
  double rmse_raw = 0, rmse = 0, pass_ms = 0;
};

int run_report(const ReportOptions& o) {
  auto size = parse_size(o.size);
  if (!size) return report(size.error());
  const int w = size->first, h = size->second;
  if (o.truth_samples < 1 || o.truth_samples > 4096)
    return report(core::bad_input("--truth-samples must be 1..4096"));
  auto scene = core::load_scene(o.scene, core::LoadOptions{o.allow_outside_files});
  if (!scene) return report(scene.error());
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) return report(core::bad_input(o.out_dir + ": cannot create: " + ec.message()));
  const auto out = [&](const std::string& name) { return (fs::path(o.out_dir) / name).string(); };

  core::PlanSettings ps;
  ps.width = w;
  ps.height = h;
  const core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps);
  core::PlanSettings ps_nv = ps;
  ps_nv.volumes = false;
  const core::FramePlan plan_nv = core::plan_frame(*scene, scene->camera, ps_nv);
  core::PlanSettings ps_ns = ps;  // no shadow of any kind: cascades, the legacy map, drop shadow
  ps_ns.shadows.enabled = false;
  ps_ns.legacy_shadow.enabled = false;
  ps_ns.drop_shadow = false;
  const core::FramePlan plan_ns = core::plan_frame(*scene, scene->camera, ps_ns);
  const std::vector<std::string> want = {"ambient", "direct", "normal",
                                         "depth",   "volume", "shadow"};

  std::vector<BackendRun> runs;
  std::vector<SsaoRow> ssao_rows;
  core::Aov truth;
  bool have_truth = false;
  for (const std::string name : {"modern", "legacy"}) {
    auto session = platform::open_session({name, o.platform, w, h});
    if (!session) return report(session.error());
    std::printf("twinlight: report backend %s\n", session->reason.c_str());
    BackendRun run;
    run.name = name;
    run.reason = session->reason;
    const std::vector<std::string> supported = session->backend->supported_aovs();
    for (const std::string& a : want) {
      if (std::find(supported.begin(), supported.end(), a) != supported.end())
        run.aovs.push_back(a);
    }
    core::FrameRequest req;
    req.aovs = run.aovs;
    auto f = session->backend->render(plan, req);
    if (!f) return report(f.error());
    run.aov_frame = std::move(*f);
    auto t = time_frames(*session->backend, plan);
    if (!t) return report(t.error());
    run.timed = *t;
    if (!scene->volumes.empty()) {
      auto tn = time_frames(*session->backend, plan_nv);
      if (!tn) return report(tn.error());
      run.timed_no_volumes = *tn;
    }
    auto ts = time_frames(*session->backend, plan_ns);
    if (!ts) return report(ts.error());
    run.timed_no_shadows = *ts;
    // SSAO (modern only): each method the build has, against the ray-cast truth.
    if (name == "modern") {
      for (const std::string method : {"vo", "points", "horizon"}) {
        SsaoRow row;
        row.method = method;
        auto m = parse_ssao(method);
        if (!m) {
          row.note = m.error().message;
          ssao_rows.push_back(row);
          continue;
        }
        core::PlanSettings pss = ps;
        pss.ssao = *m;
        const core::FramePlan plan_s = core::plan_frame(*scene, scene->camera, pss);
        core::FrameRequest areq;
        areq.aovs = {"ao_raw", "ao", "depth"};
        auto af = session->backend->render(plan_s, areq);
        auto at = af ? time_frames(*session->backend, plan_s) : core::Result<Timed>(af.error());
        if (!af || !at) {
          row.note = (af ? at.error() : af.error()).message;
          ssao_rows.push_back(row);
          continue;
        }
        if (!have_truth) {
          truth = core::ao_truth(*scene, plan_s, af->aovs.at("depth"), scene->settings.ssao_radius,
                                 o.truth_samples);
          have_truth = true;
          if (auto r = core::write_png_rgba8(out("ao_truth.png"), w, h,
                                             visualise(truth, w, h, Mapping::kGrey, {}));
              !r)
            return report(r.error());
        }
        row.built = true;
        row.rmse_raw = rmse_covered(af->aovs.at("ao_raw"), truth, af->aovs.at("depth"));
        row.rmse = rmse_covered(af->aovs.at("ao"), truth, af->aovs.at("depth"));
        for (const auto& [pass, ms] : at->pass_ms) {
          if (pass == "ssao" || pass == "bilateral") row.pass_ms += ms;
        }
        if (auto r = core::write_png_rgba8(out("ao_" + method + ".png"), w, h,
                                           visualise(af->aovs.at("ao"), w, h, Mapping::kGrey, {}));
            !r)
          return report(r.error());
        ssao_rows.push_back(row);
      }
    }
    runs.push_back(std::move(run));
  }
  const BackendRun& mod = runs[0];
  const BackendRun& leg = runs[1];

  // Pictures.
  for (const BackendRun& r : runs) {
    if (auto e = core::write_png_rgba8(out("color_" + r.name + ".png"), w, h, r.aov_frame.color);
        !e)
      return report(e.error());
  }
  if (auto e = write_difference(mod.aov_frame.color, leg.aov_frame.color, w, h, 10.0f,
                                out("diff_color_x10.png"));
      !e)
    return report(e.error());
  std::vector<std::string> both;
  for (const std::string& a : mod.aovs) {
    if (std::find(leg.aovs.begin(), leg.aovs.end(), a) != leg.aovs.end()) both.push_back(a);
  }
  const DepthRange dr = mod.aov_frame.aovs.count("depth")
                            ? depth_range(mod.aov_frame.aovs.at("depth"))
                            : DepthRange{};
  std::map<std::string, std::vector<uint8_t>> vis_m, vis_l;
  for (const std::string& a : both) {
    for (const BackendRun& r : runs) {
      const core::Aov& aov = r.aov_frame.aovs.at(a);
      if (auto e = core::write_exr(out(a + "_" + r.name + ".exr"), w, h, aov); !e)
        return report(e.error());
      std::vector<uint8_t> v = visualise(aov, w, h, mapping_of(a), dr);
      if (auto e = core::write_png_rgba8(out(a + "_" + r.name + ".png"), w, h, v); !e)
        return report(e.error());
      (r.name == "modern" ? vis_m : vis_l)[a] = std::move(v);
    }
  }
  if (vis_m.count("ambient")) {
    // The ambient AOV's difference in linear units x 50 (as the README's picture).
    std::vector<uint8_t> zero(static_cast<size_t>(w) * h * 4, 0), d(zero.size(), 255);
    const core::Aov& am = mod.aov_frame.aovs.at("ambient");
    const core::Aov& al = leg.aov_frame.aovs.at("ambient");
    for (size_t p = 0; p < static_cast<size_t>(w) * h; ++p) {
      for (int c = 0; c < 3; ++c) {
        const float x = std::abs(am.data[p * 3 + c] - al.data[p * 3 + c]) * 50.0f;
        d[p * 4 + c] = static_cast<uint8_t>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255));
      }
    }
    if (auto e = core::write_png_rgba8(out("diff_ambient_x50.png"), w, h, d); !e)
      return report(e.error());
  }

  // Figures.
  const core::ConsistencyReport cr = core::compare_backends(mod.aov_frame, leg.aov_frame);
  std::printf("twinlight: report consistency %s\n", cr.summary().c_str());
  struct VolumeRow {
    std::string backend;
    double error = 0, added_ms = 0;
  };
  std::vector<VolumeRow> volume_rows;
  if (!scene->volumes.empty() && mod.aov_frame.aovs.count("depth")) {
    for (const BackendRun& r : runs) {
      if (!r.aov_frame.aovs.count("volume") || !r.aov_frame.aovs.count("depth")) continue;
      const std::vector<float> vt = volume_truth(*scene, plan, r.aov_frame.aovs.at("depth"), w, h);
      volume_rows.push_back({r.name, mean_abs(r.aov_frame.aovs.at("volume"), vt),
                             r.timed.frame_ms - r.timed_no_volumes.frame_ms});
    }
  }
  // Shadows: the shadow AOV against rays toward the sun (core::shadow_reference), over pixels
  // where the backend and the rays hit a surface at the same depth (0.5%).
  struct ShadowRow {
    std::string backend;
    double error = 0, added_ms = 0;
    size_t pixels = 0;
  };
  std::vector<ShadowRow> shadow_rows;
  const core::ShadowReference sref = core::shadow_reference(*scene, plan);
  if (auto e = core::write_png_rgba8(out("shadow_reference.png"), w, h,
                                     visualise(sref.visibility, w, h, Mapping::kGrey, {}));
      !e)
    return report(e.error());
  for (const BackendRun& r : runs) {
    if (!r.aov_frame.aovs.count("shadow") || !r.aov_frame.aovs.count("depth")) continue;
    const core::Aov& s = r.aov_frame.aovs.at("shadow");
    const core::Aov& d = r.aov_frame.aovs.at("depth");
    ShadowRow row{r.name, 0.0, r.timed.frame_ms - r.timed_no_shadows.frame_ms, 0};
    for (size_t q = 0; q < d.data.size(); ++q) {
      const float zr = sref.depth.data[q], zb = d.data[q];
      if (zr <= 0.0f || zb <= 0.0f || std::abs(zr - zb) > 0.005f * zr) continue;
      row.error += std::abs(s.data[q] - sref.visibility.data[q]);
      ++row.pixels;
    }
    if (row.pixels) row.error /= row.pixels;
    shadow_rows.push_back(row);
  }

  // Plots.
  platform::plot::ScatterDesc ssao_plot{"SSAO: RMSE of ao against ao_truth vs pass time (modern)",
                                        "ssao + bilateral passes (ms)",
                                        "RMSE",
                                        {}};
  const std::array<std::array<float, 3>, 3> colors{
      {{0.2f, 0.4f, 0.8f}, {0.85f, 0.45f, 0.15f}, {0.25f, 0.65f, 0.3f}}};
  for (size_t i = 0; i < ssao_rows.size(); ++i) {
    if (ssao_rows[i].built)
      ssao_plot.series.push_back(
          {ssao_rows[i].method, {{ssao_rows[i].pass_ms, ssao_rows[i].rmse}}, colors[i % 3]});
  }
  const bool have_ssao_plot = !ssao_plot.series.empty();
  if (have_ssao_plot) {
    if (auto e = platform::plot::write_scatter_png(ssao_plot, out("plot_ssao_error_ms.png")); !e)
      return report(e.error());
  }
  const bool have_volume_plot = !volume_rows.empty();
  if (have_volume_plot) {
    platform::plot::ScatterDesc vp{"Ambient volumes: mean |volume - closed form| vs added time",
                                   "frame time with volumes - without (ms)",
                                   "mean abs error",
                                   {}};
    for (size_t i = 0; i < volume_rows.size(); ++i)
      vp.series.push_back({volume_rows[i].backend,
                           {{std::max(0.0, volume_rows[i].added_ms), volume_rows[i].error}},
                           colors[i % 3]});
    if (auto e = platform::plot::write_scatter_png(vp, out("plot_volumes_error_ms.png")); !e)
      return report(e.error());
  }
  const bool have_shadow_plot = !shadow_rows.empty();
  if (have_shadow_plot) {
    platform::plot::ScatterDesc sp{"Shadows: mean |shadow - shadow_reference| vs added time",
                                   "frame time with shadows - without (ms)",
                                   "mean abs error",
                                   {}};
    for (size_t i = 0; i < shadow_rows.size(); ++i)
      sp.series.push_back({shadow_rows[i].backend,
                           {{std::max(0.0, shadow_rows[i].added_ms), shadow_rows[i].error}},
                           colors[i % 3]});
    if (auto e = platform::plot::write_scatter_png(sp, out("plot_shadows_error_ms.png")); !e)
      return report(e.error());
  }
  for (const BackendRun& r : runs) {
    platform::plot::BarDesc bd{r.name + " passes, " + o.scene + " " + o.size + " (median of " +
                                   std::to_string(kTimedFrames) + ")",
                               "ms",
                               {}};
    for (const auto& [pass, ms] : r.timed.pass_ms) bd.bars.push_back({pass, ms});
    if (bd.bars.empty()) continue;
    if (auto e = platform::plot::write_bar_png(bd, out("plot_passes_" + r.name + ".png")); !e)
      return report(e.error());
  }

  // The page.
  std::ostringstream p;
  p << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>twinlight report "
       "(loading)</title>\n<style>body{font-family:sans-serif;margin:20px;max-width:1400px}"
       "figure{display:inline-block;margin:6px;vertical-align:top;max-width:calc(33% - 14px)}"
       "figure.plot{max-width:calc(50% - 14px)}figcaption{font-size:13px}"
       "img{max-width:100%;border:1px solid #ccc}table{border-collapse:collapse;"
       "margin:8px 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}"
       "th{background:#eee}td:first-child{text-align:left}.note{color:#555;font-size:13px}"
       "</style>\n<script>\nwindow.addEventListener('load', function () {\n"
       "  var imgs = Array.prototype.slice.call(document.images);\n"
       "  var broken = imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })\n"
       "                   .map(function (i) { return i.getAttribute('src'); });\n"
       "  document.title = broken.length ? 'report broken: ' + broken.join(' ')\n"
       "                                 : 'report ok: ' + imgs.length + ' images';\n"
       "});\n</script></head><body>\n";
  const auto fig = [&](const std::string& src, const std::string& caption) {
    const bool plot = src.rfind("plot_", 0) == 0;
    p << "<figure" << (plot ? " class=\"plot\"" : "") << "><img src=\"" << src << "\" alt=\"" << src
      << "\"><figcaption>" << caption << "</figcaption></figure>\n";
  };
  p << "<h1>twinlight report: " << html_escape(o.scene) << ", " << w << "x" << h << "</h1>\n";
  p << "<p class=\"note\">" << html_escape(mod.reason) << "<br>" << html_escape(leg.reason)
    << "<br>" << scene->triangle_count() << " triangles, " << scene->volumes.size()
    << " ambient volume(s). Regenerate: <code>twinlight report --scene " << html_escape(o.scene)
    << " --size " << o.size << " --out-dir DIR</code>.</p>\n";
  p << "<h2>Colour</h2>\n";
  fig("color_modern.png", "modern (GL 4.5 core)");
  fig("color_legacy.png", "legacy (GL 1.4 fixed function)");
  fig("diff_color_x10.png", "|modern - legacy| of the sRGB colour, x 10 (OIIO absdiff)");
  // The AOVs go last: the figures come first, where a reader looks.
  const std::string head = p.str();
  p.str("");
  p << "<h2>AOVs both backends produce</h2>\n";
  for (const std::string& a : both) {
    p << "<h3>" << a << "</h3><p class=\"note\">PNG mapping: " << mapping_text(mapping_of(a))
      << ". Float data: <a href=\"" << a << "_modern.exr\">" << a << "_modern.exr</a>, <a href=\""
      << a << "_legacy.exr\">" << a << "_legacy.exr</a>.</p>\n";
    fig(a + "_modern.png", a + ", modern");
    fig(a + "_legacy.png", a + ", legacy");
    if (a == "ambient")
      fig("diff_ambient_x50.png", "|modern - legacy| of the linear ambient, x 50");
  }
  const std::string aov_part = p.str();
  p.str("");
  p << head;
  p << "<h2>Consistency (core::compare_backends, the tests' metric)</h2>\n"
       "<p class=\"note\">Pixels both backends saw at the same depth (0.5%) with normals within 25 "
       "degrees; front band: the modern normal's view z &ge; 0.3. PSNR peak: the reference's "
       "maximum over the mask.</p>\n<table><tr><th>AOV, band</th><th>pixels</th><th>PSNR "
       "(dB)</th><th>RMS</th><th>max abs error</th><th>mean abs error</th></tr>\n";
  const auto crow = [&](const std::string& name, const core::CompareStats& s) {
    p << "<tr><td>" << name << "</td><td>" << s.pixels << "</td><td>" << fmt(s.psnr_db, 1)
      << "</td><td>" << fmt(s.rms, 5) << "</td><td>" << fmt(s.max_error, 4) << "</td><td>"
      << fmt(s.mean_error, 5) << "</td></tr>\n";
  };
  crow("ambient, front", cr.ambient_front);
  crow("ambient, steep", cr.ambient_steep);
  crow("direct, front", cr.direct_front);
  crow("direct, all covered", cr.direct_all);
  p << "</table><p class=\"note\">covered " << cr.covered << " px, coverage mismatch "
    << cr.coverage_mismatch << " px.</p>\n";

  p << "<h2>Techniques: error against ground truth beside cost</h2>\n";
  p << "<h3>Screen-space obscurance (modern)</h3>\n<p class=\"note\">Truth: ao_truth, the "
       "scene's volumetric obscurance ray-cast with Embree, "
    << o.truth_samples
    << " Halton points a pixel; RMSE over covered pixels, as <code>twinlight bench</code>. Cost: "
       "the ssao and bilateral passes, median of "
    << kTimedFrames << " frames (glFinish + CPU clock).</p>\n";
  p << "<table><tr><th>method</th><th>RMSE ao_raw</th><th>RMSE ao</th><th>pass ms</th></tr>\n";
  for (const SsaoRow& r : ssao_rows) {
    if (r.built)
      p << "<tr><td>" << r.method << "</td><td>" << fmt(r.rmse_raw, 4) << "</td><td>"
        << fmt(r.rmse, 4) << "</td><td>" << fmt(r.pass_ms, 2) << "</td></tr>\n";
    else
      p << "<tr><td>" << r.method << "</td><td colspan=\"3\">not built: " << html_escape(r.note)
        << "</td></tr>\n";
  }
  p << "</table>\n";
  if (have_ssao_plot) fig("plot_ssao_error_ms.png", "SSAO error against milliseconds");
  for (const SsaoRow& r : ssao_rows) {
    if (r.built) fig("ao_" + r.method + ".png", "ao, " + r.method + " (grey = ao, 0.5 a plane)");
  }
  if (have_truth) fig("ao_truth.png", "ao_truth (ground truth)");
  p << "<h3>Ambient volumes</h3>\n";
  if (volume_rows.empty()) {
    p << "<p>This scene has no ambient volume.</p>\n";
  } else {
    p << "<p class=\"note\">Truth: core::volumes_blend at each pixel centre's surface point "
         "(from the depth AOV); mean |volume AOV - truth| where either is above 0. Cost: frame "
         "time with volumes minus without (median of "
      << kTimedFrames
      << " each; a difference of noisy medians).</p>\n<table><tr><th>backend</th><th>mean abs "
         "error</th><th>added ms</th></tr>\n";
    for (const VolumeRow& r : volume_rows)
      p << "<tr><td>" << r.backend << "</td><td>" << fmt(r.error, 5) << "</td><td>"
        << fmt(r.added_ms, 2) << "</td></tr>\n";
    p << "</table>\n";
    fig("plot_volumes_error_ms.png", "volumes error against milliseconds");
  }
  p << "<h3>Shadows</h3>\n";
  if (shadow_rows.empty()) {
    p << "<p>Neither backend produces the shadow AOV.</p>\n";
  } else {
    p << "<p class=\"note\">Truth: shadow_reference (core/shadow_truth.hpp: a ray from each "
         "pixel's surface toward the sun, Embree). Error: mean |shadow AOV - truth| over pixels "
         "where the backend and the primary ray hit the same depth (0.5%). Cost: frame time with "
         "every shadow (cascades or the legacy sun map, and the drop shadow) minus without, "
         "median of "
      << kTimedFrames
      << " each.</p>\n<table><tr><th>backend</th><th>pixels</th><th>mean abs error</th><th>added "
         "ms</th></tr>\n";
    for (const ShadowRow& r : shadow_rows)
      p << "<tr><td>" << r.backend << "</td><td>" << r.pixels << "</td><td>" << fmt(r.error, 4)
        << "</td><td>" << fmt(r.added_ms, 2) << "</td></tr>\n";
    p << "</table>\n";
    fig("plot_shadows_error_ms.png", "shadows error against milliseconds");
    fig("shadow_reference.png", "shadow_reference (1 lit, 0 shadowed)");
  }
  p << "<h2>Frame time per pass</h2>\n<table><tr><th>backend</th><th>frame ms</th><th>passes "
       "(ms)</th></tr>\n";
  for (const BackendRun& r : runs) {
    p << "<tr><td>" << r.name << "</td><td>" << fmt(r.timed.frame_ms, 2) << "</td><td>";
    for (const auto& [pass, ms] : r.timed.pass_ms) p << pass << " " << fmt(ms, 2) << " ";
    p << "</td></tr>\n";
  }
  p << "</table>\n";
  for (const BackendRun& r : runs) {
    if (!r.timed.pass_ms.empty())
      fig("plot_passes_" + r.name + ".png", r.name + ": a bar per pass (Frame::pass_ms)");
  }
  p << aov_part << "</body></html>\n";
  std::ofstream f(out("index.html"));
  if (!(f << p.str())) return report(core::bad_input(out("index.html") + ": cannot write"));
  std::printf("twinlight: report wrote %s\n", out("index.html").c_str());
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "an HTML page of both backends, every AOV, the differences and the figures");
  cmd->add_option("--scene", o->scene, "builtin:NAME, FILE.scene.json, FILE.gltf or FILE.glb")
      ->capture_default_str();
  cmd->add_option("--out-dir", o->out_dir, "folder for index.html and its PNGs")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--platform", o->platform, "auto|egl|osmesa")->capture_default_str();
  cmd->add_option("--truth-samples", o->truth_samples, "ao_truth points a pixel")
      ->capture_default_str();
  add_allow_outside_files(cmd, o->allow_outside_files);
  cmd->callback([o, exit_code] { *exit_code = run_report(*o); });
}

}  // namespace cli
