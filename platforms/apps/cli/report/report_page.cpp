// report_page.cpp: index.html of `twinlight report`: the embedded template page.html with the
// body filled in: the colour, the consistency table, each technique's error beside its cost with
// its plot inline as SVG (platforms/apps/plot/plot_svg.hpp), the pass times, then the AOVs.
// Numbers go through {fmt}; a NaN (nothing to measure) reads "n/a".
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>

#include "platforms/apps/cli/report/report.hpp"
#include "platforms/apps/plot/plot_svg.hpp"

namespace twinlight::cli {
namespace {

constexpr std::array<std::array<float, 3>, 3> kColors{
    {{0.2f, 0.4f, 0.8f}, {0.85f, 0.45f, 0.15f}, {0.25f, 0.65f, 0.3f}}};

class Html {
 public:
  template <typename... Args>
  void operator()(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(s_), f, std::forward<Args>(args)...);
  }
  void img(const std::string& src, const std::string& caption) {
    (*this)("<figure><img src=\"{0}\" alt=\"{0}\"><figcaption>{1}</figcaption></figure>\n",
            html_escape(src), caption);
  }
  // An inline SVG plot, or a note saying why there is none.
  void plot(const core::Result<std::string>& svg, const std::string& caption) {
    if (svg)
      (*this)("<figure class=\"plot\">{}<figcaption>{}</figcaption></figure>\n", *svg, caption);
    else
      (*this)("<p class=\"note\">No plot: {}</p>\n", html_escape(svg.error().message));
  }
  std::string take() { return std::exchange(s_, {}); }

 private:
  std::string s_;
};

// A scatter of one point a row: (max(0, added ms), error).
template <typename Row>
plot::ScatterDesc cost_scatter(std::string title, std::string x_label, std::string y_label,
                               const std::vector<Row>& rows) {
  plot::ScatterDesc d{std::move(title), std::move(x_label), std::move(y_label), {}};
  for (size_t i = 0; i < rows.size(); ++i)
    d.series.push_back({rows[i].backend, {{std::max(0.0, rows[i].added_ms), rows[i].error}},
                        kColors[i % kColors.size()]});
  return d;
}

void header(Html& p, const ReportOptions& o, const Collected& c) {
  p("<h1>twinlight report: {}, {}x{}</h1>\n", html_escape(o.scene), c.width, c.height);
  p("<p class=\"note\">{}<br>{}<br>{} triangles, {} ambient volume(s). Regenerate: "
    "<code>twinlight report --scene {} --size {} --out-dir DIR</code>.</p>\n",
    html_escape(c.runs[0].reason), html_escape(c.runs[1].reason), c.scene.triangle_count(),
    c.scene.volumes.size(), html_escape(o.scene), html_escape(o.size));
  p("<h2>Colour</h2>\n");
  p.img("color_modern.png", "modern (GL 4.5 core)");
  p.img("color_legacy.png", "legacy (GL 1.4 fixed function)");
  p.img("diff_color_x10.png", "|modern - legacy| of the sRGB colour, x 10 (OIIO absdiff)");
}

void consistency(Html& p, const core::ConsistencyReport& cr) {
  p("<h2>Consistency (core::compare_backends, the tests' metric)</h2>\n"
    "<p class=\"note\">Pixels both backends saw at the same depth (0.5%) with normals within 25 "
    "degrees; front band: the modern normal's view z &ge; 0.3. PSNR peak: the reference's "
    "maximum over the mask.</p>\n<table><tr><th>AOV, band</th><th>pixels</th><th>PSNR "
    "(dB)</th><th>RMS</th><th>max abs error</th><th>mean abs error</th></tr>\n");
  const auto row = [&](const char* name, const core::CompareStats& s) {
    p("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", name,
      s.pixels, num(s.psnr_db, 1), num(s.rms, 5), num(s.max_error, 4), num(s.mean_error, 5));
  };
  row("ambient, front", cr.ambient_front);
  row("ambient, steep", cr.ambient_steep);
  row("direct, front", cr.direct_front);
  row("direct, all covered", cr.direct_all);
  p("</table><p class=\"note\">covered {} px, coverage mismatch {} px.</p>\n", cr.covered,
    cr.coverage_mismatch);
}

void ssao(Html& p, const ReportOptions& o, const Metrics& m) {
  p("<h2>Techniques: error against ground truth beside cost</h2>\n");
  p("<h3>Screen-space obscurance (modern)</h3>\n<p class=\"note\">Truth: ao_truth, the scene's "
    "volumetric obscurance ray-cast with Embree, {} Halton points a pixel; RMSE over covered "
    "pixels (core::rmse_covered, as <code>twinlight bench</code>). Cost: the ssao and bilateral "
    "passes, median of {} frames (glFinish + CPU clock).</p>\n",
    o.truth_samples, kTimedFrames);
  p("<p class=\"note\">The picture uses visibility v = clamp(2 (1 - ao), 0, 1), which hides every "
    "ao below 0.5: RMSE v (filtered ao, against v of the truth) is the error that shows, beside "
    "the raw ao RMSE. Horizon estimates cosine-weighted visibility and is measured against its "
    "own reference, ao_cosine_truth.</p>\n");
  p("<table><tr><th>method</th><th>RMSE v</th><th>RMSE ao_raw</th><th>RMSE ao</th><th>against</th>"
    "<th>pass ms</th></tr>\n");
  plot::ScatterDesc sp{"SSAO: RMSE of v against v(truth) vs pass time (modern)",
                       "ssao + bilateral passes (ms)", "RMSE", {}};
  for (size_t i = 0; i < m.ssao_rows.size(); ++i) {
    const SsaoRow& r = m.ssao_rows[i];
    if (!r.built) {
      p("<tr><td>{}</td><td colspan=\"5\">not built: {}</td></tr>\n", html_escape(r.method),
        html_escape(r.note));
      continue;
    }
    p("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
      html_escape(r.method), num(r.rmse_v, 4), num(r.rmse_raw, 4), num(r.rmse, 4),
      html_escape(r.against), num(r.pass_ms, 2));
    sp.series.push_back({r.method, {{r.pass_ms, r.rmse_v}}, kColors[i % kColors.size()]});
  }
  p("</table>\n");
  if (!sp.series.empty())
    p.plot(plot::scatter_svg(sp, "plot_ssao_error_ms"), "SSAO error against milliseconds");
  for (const SsaoRow& r : m.ssao_rows) {
    if (r.built) p.img("ao_" + r.method + ".png", "ao, " + html_escape(r.method) + " (grey = ao, 0.5 a plane)");
  }
  if (m.ao_truth) p.img("ao_truth.png", "ao_truth (ground truth)");
  for (const SsaoRow& r : m.ssao_rows) {
    if (r.built) p.img("v_" + r.method + ".png", "v, " + html_escape(r.method) + " (white = fully visible)");
  }
  if (m.ao_truth) p.img("v_truth.png", "v(ao_truth), what the picture would use");
}

void volumes(Html& p, const Metrics& m) {
  p("<h3>Ambient volumes</h3>\n");
  if (m.volume_rows.empty()) {
    p("<p>This scene has no ambient volume.</p>\n");
    return;
  }
  p("<p class=\"note\">Truth: core::volumes_blend at each pixel centre's surface point (from the "
    "depth AOV); mean |volume AOV - truth| where either is above 0. Cost: frame time with volumes "
    "minus without (median of {} each; a difference of noisy medians).</p>\n<table><tr><th>"
    "backend</th><th>mean abs error</th><th>added ms</th></tr>\n",
    kTimedFrames);
  for (const VolumeRow& r : m.volume_rows)
    p("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n", r.backend, num(r.error, 5),
      num(r.added_ms, 2));
  p("</table>\n");
  p.plot(plot::scatter_svg(cost_scatter("Ambient volumes: mean |volume - closed form| vs added time",
                                        "frame time with volumes - without (ms)", "mean abs error",
                                        m.volume_rows),
                           "plot_volumes_error_ms"),
         "volumes error against milliseconds");
}

void shadows(Html& p, const Metrics& m) {
  p("<h3>Shadows</h3>\n");
  if (m.shadow_rows.empty()) {
    p("<p>Neither backend produces the shadow AOV.</p>\n");
    return;
  }
  p("<p class=\"note\">Truth: shadow_reference (core/reference/shadow_truth.hpp: a ray from each pixel's "
    "surface toward the sun, Embree). Error: mean |shadow AOV - truth| over pixels where the "
    "backend and the primary ray hit the same depth (0.5%) and the surface faces the sun "
    "(direct &gt; 0), where a shadow reaches the picture; beside it, raw, over every covered "
    "pixel, back faces included. Cost: frame time with every shadow (cascades or the legacy sun map, "
    "and the drop shadow) minus without, median of {} each.</p>\n"
    "<table><tr><th>backend</th><th>pixels facing the sun</th><th>mean abs error</th>"
    "<th>raw: every covered pixel</th><th>added ms</th></tr>\n",
    kTimedFrames);
  for (const ShadowRow& r : m.shadow_rows)
    p("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", r.backend, r.pixels,
      num(r.error, 4), num(r.error_all, 4), num(r.added_ms, 2));
  p("</table>\n");
  p.plot(plot::scatter_svg(cost_scatter("Shadows: mean |shadow - shadow_reference| vs added time",
                                        "frame time with shadows - without (ms)", "mean abs error",
                                        m.shadow_rows),
                           "plot_shadows_error_ms"),
         "shadows error against milliseconds");
  p.img("shadow_reference.png", "shadow_reference (1 lit, 0 shadowed)");
}

void passes(Html& p, const ReportOptions& o, const Collected& c) {
  p("<h2>Frame time per pass</h2>\n<table><tr><th>backend</th><th>frame ms</th><th>passes "
    "(ms)</th></tr>\n");
  for (const BackendRun& r : c.runs) {
    p("<tr><td>{}</td><td>{}</td><td>", r.name, num(r.timed.frame_ms, 2));
    for (const auto& [pass, ms] : r.timed.pass_ms) p("{} {} ", core::pass_name(pass), num(ms, 2));
    p("</td></tr>\n");
  }
  p("</table>\n");
  for (const BackendRun& r : c.runs) {
    if (r.timed.pass_ms.empty()) continue;
    plot::BarDesc bd{fmt::format("{} passes, {} {} (median of {})", r.name, o.scene, o.size,
                                 kTimedFrames),
                     "ms", {}};
    for (const auto& [pass, ms] : r.timed.pass_ms)
      bd.bars.push_back({std::string(core::pass_name(pass)), ms});
    p.plot(plot::bar_svg(bd, "plot_passes_" + r.name), r.name + ": a bar per pass (Frame::pass_ms)");
  }
}

void aovs(Html& p, const Collected& c) {
  p("<h2>AOVs both backends produce</h2>\n");
  for (const core::AovId id : (c.runs[0].aovs & c.runs[1].aovs).ids()) {
    const std::string a(core::aov_name(id));
    p("<h3>{0}</h3><p class=\"note\">PNG mapping: {1}. Float data: <a href=\"{0}_modern.exr\">"
      "{0}_modern.exr</a>, <a href=\"{0}_legacy.exr\">{0}_legacy.exr</a>.</p>\n",
      a, mapping_text(a));
    p.img(a + "_modern.png", a + ", modern");
    p.img(a + "_legacy.png", a + ", legacy");
    if (a == "ambient") p.img("diff_ambient_x50.png", "|modern - legacy| of the linear ambient, x 50");
  }
}

}  // namespace

// HTML text and attribute values escape as XML's do.
std::string html_escape(std::string_view s) { return plot::xml_escape(std::string(s)); }

std::string num(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "&infin;" : "-&infin;";
  return fmt::format("{:.{}f}", v, decimals);
}

core::Result<std::string> page(const ReportOptions& o, const Collected& c, const Metrics& m) {
  Html p;
  // The figures come first, where a reader looks; the AOVs go last.
  header(p, o, c);
  consistency(p, m.consistency);
  ssao(p, o, m);
  volumes(p, m);
  shadows(p, m);
  passes(p, o, c);
  aovs(p, c);
  // Each placeholder once, found in the template itself (so nothing inserted is ever read as one).
  const std::string_view t = report_page_template();
  const size_t title_at = t.find("{{title}}"), body_at = t.find("{{body}}");
  if (title_at == std::string_view::npos || body_at == std::string_view::npos || body_at < title_at)
    return core::bad_input("report: the embedded page template lacks {{title}} or {{body}}");
  std::string html(t.substr(0, title_at));
  html += html_escape(o.scene + ", " + o.size);
  html += t.substr(title_at + 9, body_at - title_at - 9);
  html += p.take();
  html += t.substr(body_at + 8);
  return html;
}

}  // namespace twinlight::cli
