// render_worker.hpp: one backend and its headless context on a thread of their own. The demo's
// window context is current on the main thread; each backend's EGL or OSMesa context stays current
// on its worker, so no thread ever switches between window systems (libglvnd refuses an EGL
// context while a GLX one is current, and OSMesa would bypass it). The backend renders exactly as
// `twinlight render` does (platform::open_session) and hands back a core::Frame.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "core/base/frame.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::demo {

class RenderWorker {
 public:
  // Opens the session on the worker thread; check ok() / error() afterwards.
  explicit RenderWorker(const platform::SessionDesc& desc);
  ~RenderWorker();  // destroys backend and context on the worker thread, then joins it
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  bool ok() const { return opened_; }
  const std::string& error() const { return error_; }
  const std::string& reason() const { return reason_; }
  const std::string& backend_name() const { return name_; }

  // Renders on the worker and waits for it. The plan's meshes must outlive the call.
  core::Result<core::Frame> render(const core::FramePlan& plan, const core::FrameRequest& req);

 private:
  void run(std::function<void()> job);  // runs `job` on the worker, returns when it is done
  void loop();

  std::mutex m_;
  std::condition_variable cv_;
  std::function<void()> job_;
  bool has_job_ = false, done_ = false, quit_ = false;
  platform::Session session_;
  bool opened_ = false;
  std::string error_, reason_, name_;
  std::thread thread_;
};

}  // namespace twinlight::demo
