// A model's units are its author's. The Box on a floor, with nothing in its scene file that names
// a size, is loaded at a millimetre, a metre and 10 km: the SSAO radius and the shadows' reach
// follow its size (core::fit_settings_to_scene_size), and the picture is the same picture on both
// backends: the same share of the floor in shadow, the same obscurance.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/scene_io/scene_file.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;

constexpr int kW = 240, kH = 180;

// The Box scaled by `s`, on a floor 8 of its sides wide, under a sun that throws its shadow
// toward the camera. Every length the file gives is scaled with it.
core::Scene box_at(double s) {
  char text[512];
  std::snprintf(text, sizeof text,
                R"({"gltf": "Box.gltf", "transform": {"scale": %.17g},
                    "floor": {"y": %.17g, "size": %.17g, "thickness": %.17g},
                    "sun": {"from": [-0.6, 0.6, 0.5]}})",
                s, -0.5 * s, 8 * s, 0.1 * s);
  auto scene = core::parse_scene_json(text, "box_scaled.scene.json",
                                      TWINLIGHT_ASSETS "/models/Box");
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  return scene.ok() ? std::move(*scene) : core::Scene{};
}

struct Figures {
  double shadowed = 0.0;  // share of covered pixels with shadow < 0.5
  double ao = 0.0;        // mean obscurance over covered pixels (modern)
};

Figures figures_of(const core::Frame& f, bool with_ao) {
  const auto& depth = f.aovs.at(core::AovId::kDepth).data;
  const auto& shadow = f.aovs.at(core::AovId::kShadow).data;
  Figures out;
  size_t covered = 0;
  for (size_t i = 0; i < depth.size(); ++i) {
    if (depth[i] <= 0.0f) continue;
    ++covered;
    out.shadowed += shadow[i] < 0.5f;
    if (with_ao) out.ao += f.aovs.at(core::AovId::kAo).data[i];
  }
  out.shadowed /= double(covered);
  out.ao /= double(covered);
  return out;
}

class ModelScale : public ::testing::TestWithParam<const char*> {};

// The fits snap each shadow map's size to an eighth of a power of two (so that a moving camera
// keeps its texels): a scale by a power of two keeps the same picture, to float noise, and any
// other scale moves the snap by up to 1/8, which moves the edge of a contact shadow.
TEST_P(ModelScale, millimetres_and_kilometres_light_as_metres_do) {
  const std::string backend = GetParam();
  const bool modern = backend == "modern";
  platform::Session s = open_or_fail(backend, modern ? "egl" : "osmesa", kW, kH);
  std::vector<std::string> aovs = {"shadow", "depth"};
  if (modern) aovs.push_back("ao");
  struct Case {
    double scale;
    double tolerance;  // of the shadowed share, against the metre's
  };
  // Measured: at most 0.0014 apart at powers of two (modern's float noise; legacy is identical),
  // 0.0025 otherwise (legacy at 1 mm); AO identical to four places.
  const Case cases[] = {{1.0, 0.0}, {0x1p-10, 0.002}, {0x1p13, 0.002}, {1e-3, 0.005}, {1e4, 0.005}};
  Figures metre;
  for (const Case& c : cases) {
    const core::Scene scene = box_at(c.scale);
    EXPECT_TRUE(scene.settings.ssao_radius_from_size && scene.settings.shadow_max_distance_from_size);
    EXPECT_NEAR(scene.settings.ssao_radius / c.scale, core::kSsaoRadiusPerDiagonal * std::sqrt(3.0),
                1e-5);
    core::PlanSettings ps;
    ps.width = kW;
    ps.height = kH;
    ps.ssao = modern ? core::SsaoMethod::kVolumetric : core::SsaoMethod::kOff;
    const Figures f =
        figures_of(render_or_fail(s, core::plan_frame(scene, scene.camera, ps), aovs), modern);
    std::printf("%s, scale %g: %.4f of covered pixels in shadow, mean ao %.4f\n", backend.c_str(),
                c.scale, f.shadowed, f.ao);
    if (c.scale == 1.0) {
      metre = f;
      EXPECT_GT(f.shadowed, 0.05) << "the metre box throws a shadow onto the floor";
      continue;
    }
    EXPECT_NEAR(f.shadowed, metre.shadowed, c.tolerance) << "scale " << c.scale;
    if (modern) {
      EXPECT_NEAR(f.ao, metre.ao, 0.002) << "scale " << c.scale;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, ModelScale, ::testing::Values("modern", "legacy"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
