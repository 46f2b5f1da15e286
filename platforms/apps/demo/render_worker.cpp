// render_worker.cpp: a backend on its own thread (render_worker.hpp).
#include "platforms/apps/demo/render_worker.hpp"

namespace twinlight::demo {

RenderWorker::RenderWorker(const platform::SessionDesc& desc) : thread_([this] { loop(); }) {
  run([this, desc] {
    auto s = platform::open_session(desc);
    if (!s) {
      error_ = s.error().message;
      return;
    }
    session_ = std::move(*s);
    opened_ = true;
    reason_ = session_.reason;
    name_ = session_.backend->name();
  });
}

RenderWorker::~RenderWorker() {
  run([this] {
    session_.backend.reset();
    session_.context.reset();
  });
  {
    std::lock_guard<std::mutex> lock(m_);
    quit_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void RenderWorker::run(std::function<void()> job) {
  std::unique_lock<std::mutex> lock(m_);
  job_ = std::move(job);
  has_job_ = true;
  done_ = false;
  cv_.notify_all();
  cv_.wait(lock, [this] { return done_; });
}

void RenderWorker::loop() {
  std::unique_lock<std::mutex> lock(m_);
  for (;;) {
    cv_.wait(lock, [this] { return has_job_ || quit_; });
    if (has_job_) {
      std::function<void()> job = std::move(job_);
      has_job_ = false;
      lock.unlock();
      job();
      lock.lock();
      done_ = true;
      cv_.notify_all();
      continue;
    }
    if (quit_) return;
  }
}

core::Result<core::Frame> RenderWorker::render(const core::FramePlan& plan,
                                               const core::FrameRequest& req) {
  if (!opened_) return core::Error{"no backend: " + error_, core::ErrorKind::kNoGl};
  core::Result<core::Frame> out = core::bad_input("render did not run");
  run([&] { out = session_.backend->render(plan, req); });
  return out;
}

}  // namespace twinlight::demo
