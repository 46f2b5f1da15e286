// gl_test_support.hpp: real contexts for GL tests. A context that cannot be made FAILS the test
// (it is never skipped): every machine here has Mesa's EGL and OSMesa.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/base/scene.hpp"
#include "platforms/context/session.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace testing_gl {

platform::Session open_or_fail(const std::string& backend, const std::string& platform, int w,
                               int h);
const core::Scene& default_scene();
core::FramePlan plan_for(const core::Scene& scene, int w, int h);
// Renders, failing the test on any error (a GL error during the frame is an error).
core::Frame render_or_fail(platform::Session& s, const core::FramePlan& plan,
                           const std::vector<std::string>& aovs);
// Runs the twinlight binary with arguments; returns its exit code and captures stdout+stderr.
int run_cli(const std::string& args, std::string* output, const std::string& env = "");
glm::vec3 rgb_at(const core::Aov& aov, int w, int x, int y);

}  // namespace testing_gl
