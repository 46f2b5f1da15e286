// twinlight.hpp: the one header an application includes. It loads a scene, opens a backend on a
// platform chosen at run time, plans a frame and renders it, and reads the frame's AOVs:
//
//   auto scene = twinlight::core::load_scene("builtin:default");
//   auto session = twinlight::platform::open_session({});  // auto backend on auto platform
//   twinlight::core::PlanSettings ps;
//   ps.target = twinlight::core::plan_target(session->backend->kind());
//   auto plan = twinlight::core::plan_frame(*scene, scene->camera, ps);
//   twinlight::core::FrameRequest req;
//   req.aovs = {twinlight::core::AovId::kDepth};
//   auto frame = session->backend->render(plan, req);
//
// Errors are values (core::Result, core::Status): nothing throws, and each message is one line
// naming the file and the problem. docs/architecture.md has the whole picture.
#pragma once

#include "core/base/aov.hpp"
#include "core/base/camera_path.hpp"
#include "core/base/error.hpp"
#include "core/base/frame.hpp"
#include "core/base/scene.hpp"
#include "core/plan/backend.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/plan/null_backend.hpp"
#include "core/scene_io/image_io.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "platforms/context/session.hpp"
