// demo_window.cpp: the demo's window, frame loop, keys and script (demo_window.hpp).
#include "platforms/apps/demo/demo_window.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <vector>

#include "core/scene_io/image_io.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "platforms/apps/demo/demo_panel.hpp"
#include "platforms/apps/demo/demo_script.hpp"
#include "platforms/apps/demo/demo_state.hpp"
#include "platforms/apps/demo/render_worker.hpp"
#include "platforms/apps/demo/scene_watch.hpp"
#include "platforms/apps/demo/window_gl.hpp"

#ifndef GL_CLAMP_TO_EDGE
#define GL_CLAMP_TO_EDGE 0x812F
#endif

namespace twinlight::demo {
namespace {

std::string g_glfw_error;

void on_glfw_error(int code, const char* text) {
  g_glfw_error = std::string(text ? text : "") + " (GLFW error " + std::to_string(code) + ")";
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Smooth {
  double v = 0.0;
  void add(double x) { v = v == 0.0 ? x : 0.9 * v + 0.1 * x; }
};

// Per backend: the frames it drew (the first after it was opened is left out: it includes the
// opening).
struct BackendStats {
  std::vector<double> frame_ms, render_ms, plan_ms;
};

// Key edges: true on the frame a key goes down.
class Keys {
 public:
  explicit Keys(GLFWwindow* w) : w_(w) {}
  bool pressed(int key) {
    const bool down = glfwGetKey(w_, key) == GLFW_PRESS;
    const bool was = prev_[key];
    prev_[key] = down;
    return down && !was;
  }
  bool down(int key) const { return glfwGetKey(w_, key) == GLFW_PRESS; }

 private:
  GLFWwindow* w_;
  std::map<int, bool> prev_;
};

// Every backend asked for so far, kept alive so Tab is instant after the first time.
class Backends {
 public:
  Backends(const WindowDesc& d) : d_(d) {}
  // Opens (or finds) `name` ("auto", "modern", "legacy", as a script names it) and makes it
  // current.
  core::Status use(const std::string& name) {
    for (auto& [n, w] : workers_) {
      if (n == name) {
        current_ = n;
        return {};
      }
    }
    const auto choice = platform::parse_backend_choice(name);
    if (!choice || *choice == platform::BackendChoice::kNull)
      return core::bad_input("demo: backend '" + name + "' is not auto, modern or legacy");
    auto w = std::make_unique<RenderWorker>(
        platform::SessionDesc{*choice, d_.platform, d_.width, d_.height});
    if (!w->ok())
      return core::Error{"demo: cannot open the " + name + " backend: " + w->error(),
                         core::ErrorKind::kNoGl};
    std::printf("twinlight: demo backend %s\n", w->reason().c_str());
    current_ = w->backend_name();
    just_opened_ = true;
    workers_.emplace_back(current_, std::move(w));
    return {};
  }
  core::Status toggle() { return use(current_ == "modern" ? "legacy" : "modern"); }
  RenderWorker& current() {
    for (auto& [n, w] : workers_) {
      if (n == current_) return *w;
    }
    return *workers_.front().second;
  }
  const std::string& name() const { return current_; }
  bool take_just_opened() { return std::exchange(just_opened_, false); }

 private:
  const WindowDesc& d_;
  std::vector<std::pair<std::string, std::unique_ptr<RenderWorker>>> workers_;
  std::string current_;
  bool just_opened_ = false;
};

core::Status write_screenshot(const WindowGl& gl, int w, int h, const std::string& path) {
  std::vector<uint8_t> rows(static_cast<size_t>(w) * h * 4), flipped(rows.size());
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadBuffer(GL_BACK);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const size_t stride = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::copy_n(rows.data() + (h - 1 - y) * stride, stride, flipped.data() + y * stride);
  for (size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;
  return core::write_png_rgba8(path, w, h, flipped);
}

class Window {
 public:
  ~Window() {
    if (imgui_gl_) ImGui_ImplOpenGL3_Shutdown();
    if (imgui_glfw_) ImGui_ImplGlfw_Shutdown();
    if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
    if (window_) glfwDestroyWindow(window_);
    if (glfw_) glfwTerminate();
  }
  core::Status open(int width, int height) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
      const char* display = std::getenv("DISPLAY");
      return core::Error{"demo: no window: GLFW cannot start on X11 (DISPLAY=" +
                             std::string(display ? display : "unset") + "): " + g_glfw_error,
                         core::ErrorKind::kNoGl};
    }
    glfw_ = true;
    window_ = glfwCreateWindow(width, height, "twinlight demo", nullptr, nullptr);
    if (!window_)
      return core::Error{"demo: cannot create the window: " + g_glfw_error, core::ErrorKind::kNoGl};
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(0);  // the frame time shown is the work's, not the display's
    const char* missing = "";
    if (!load_window_gl(&gl_, &missing))
      return core::Error{std::string("demo: the window's context lacks ") + missing,
                         core::ErrorKind::kNoGl};
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
    ImGui::StyleColorsDark();
    imgui_glfw_ = ImGui_ImplGlfw_InitForOpenGL(window_, true);
    imgui_gl_ = imgui_glfw_ && ImGui_ImplOpenGL3_Init("#version 130");
    if (!imgui_gl_)
      return core::Error{"demo: Dear ImGui cannot start on the window's context (GL 3.0 needed)",
                         core::ErrorKind::kNoGl};
    gl_.GenTextures(1, &texture_);
    gl_.BindTexture(GL_TEXTURE_2D, texture_);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   nullptr);
    tex_w_ = width;
    tex_h_ = height;
    return {};
  }
  void upload(const core::Frame& f) {
    gl_.BindTexture(GL_TEXTURE_2D, texture_);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, std::min(f.width, tex_w_), std::min(f.height, tex_h_),
                      GL_RGBA, GL_UNSIGNED_BYTE, f.color.data());
  }
  // The frame's texture, 1:1 when the window has the frame's size, else scaled to fit.
  void queue_image() {
    int fw = 0, fh = 0;
    glfwGetWindowSize(window_, &fw, &fh);
    const float s = std::min(static_cast<float>(fw) / tex_w_, static_cast<float>(fh) / tex_h_);
    const float w = tex_w_ * s, h = tex_h_ * s;
    const ImVec2 p0((fw - w) * 0.5f, (fh - h) * 0.5f);
    ImGui::GetBackgroundDrawList()->AddImage(
        reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)), p0,
        ImVec2(p0.x + w, p0.y + h));
  }
  void draw() {
    ImGui::Render();
    glfwGetFramebufferSize(window_, &fb_w_, &fb_h_);
    gl_.Viewport(0, 0, fb_w_, fb_h_);
    gl_.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
  GLFWwindow* handle() const { return window_; }
  const WindowGl& gl() const { return gl_; }
  int fb_w() const { return fb_w_; }
  int fb_h() const { return fb_h_; }

 private:
  bool glfw_ = false, imgui_glfw_ = false, imgui_gl_ = false;
  GLFWwindow* window_ = nullptr;
  WindowGl gl_;
  GLuint texture_ = 0;
  int tex_w_ = 0, tex_h_ = 0, fb_w_ = 0, fb_h_ = 0;
};

}  // namespace

core::Status run_window(const WindowDesc& d) {
  auto steps = parse_script(d.script);
  if (!steps) return steps.error();
  const bool scripted = !d.script.empty();
  auto scene = core::load_scene(d.scene, core::LoadOptions{d.allow_outside_files});
  if (!scene) return scene.error();
  DemoState state(std::move(*scene));
  state.set_toggle("ssao", d.ssao);
  SceneWatch watch(d.scene, 0.25, d.allow_outside_files);

  Window window;
  if (auto r = window.open(d.width, d.height); !r) return r;
  Backends backends(d);
  if (auto r = backends.use(std::string(platform::to_string(d.backend))); !r) return r;

  Keys keys(window.handle());
  std::map<std::string, BackendStats> stats;
  Smooth frame_s, render_s, plan_s;
  PanelInfo info;
  info.scene = d.scene;
  info.watching = watch.watching();
  info.width = d.width;
  info.height = d.height;
  bool panel = true, quit = false, skip_stats = true;
  size_t step = 0;
  int wait = 0;
  std::string pending_shot;
  double last_now = 0.0;
  double last_mx = 0.0, last_my = 0.0;
  auto last_frame = std::chrono::steady_clock::now();
  const auto switch_backend = [&](const std::string& name) -> core::Status {
    auto r = name == "tab" ? backends.toggle() : backends.use(name);
    if (!r) info.error = r.error().message;
    return r;
  };

  for (int frame_index = 0; !quit && !glfwWindowShouldClose(window.handle()); ++frame_index) {
    glfwPollEvents();
    const double now = scripted ? frame_index / 30.0 : glfwGetTime();
    const float dt = static_cast<float>(std::clamp(now - last_now, 0.0, 0.1));
    last_now = now;

    if (scripted) {
      if (wait > 0) {
        --wait;
      } else {
        while (step < steps->size()) {
          const ScriptStep& s = (*steps)[step++];
          if (apply_state_step(s, state, now)) continue;
          if (s.command == "wait") {
            wait = std::max(0, std::atoi(s.args[0].c_str()) - 1);
            break;
          }
          if (s.command == "shot") {
            pending_shot = s.args[0];
            break;
          }
          if (s.command == "quit") {
            step = steps->size();
            break;
          }
          if (s.command == "panel") panel = s.args[0] == "on";
          if (s.command == "backend") {
            if (auto r = switch_backend(s.args[0]); !r) return r;
          }
        }
      }
      if (step >= steps->size() && wait == 0) quit = true;  // after this frame
    }

    // Keys, unless the panel is typing.
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureKeyboard) {
      if (keys.pressed(GLFW_KEY_TAB)) (void)switch_backend("tab");
      for (int i = 0; i < kRigCount; ++i) {
        if (keys.pressed(GLFW_KEY_1 + i)) state.select_rig(i, now);
      }
      if (keys.pressed(GLFW_KEY_V)) state.set_toggle("volumes", !state.toggle("volumes"));
      if (keys.pressed(GLFW_KEY_O)) state.set_toggle("ssao", !state.toggle("ssao"));
      if (keys.pressed(GLFW_KEY_X)) state.set_toggle("shadows", !state.toggle("shadows"));
      if (keys.pressed(GLFW_KEY_H)) panel = !panel;
      if (keys.pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window.handle(), GLFW_TRUE);
      const float speed = 2.0f * dt * (keys.down(GLFW_KEY_LEFT_SHIFT) ? 4.0f : 1.0f);
      const auto axis = [&](int plus, int minus) {
        return (keys.down(plus) ? 1.0f : 0.0f) - (keys.down(minus) ? 1.0f : 0.0f);
      };
      const glm::vec3 move(axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_E, GLFW_KEY_Q),
                           axis(GLFW_KEY_W, GLFW_KEY_S));
      float yaw = 1.5f * dt * axis(GLFW_KEY_RIGHT, GLFW_KEY_LEFT);
      float pitch = 1.5f * dt * axis(GLFW_KEY_UP, GLFW_KEY_DOWN);
      double mx = 0, my = 0;
      glfwGetCursorPos(window.handle(), &mx, &my);
      if (!io.WantCaptureMouse &&
          glfwGetMouseButton(window.handle(), GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
        yaw += 0.005f * static_cast<float>(mx - last_mx);
        pitch -= 0.005f * static_cast<float>(my - last_my);
      }
      last_mx = mx;
      last_my = my;
      state.fly(move * speed, yaw, pitch);
    }
    if (auto reloaded = watch.poll(glfwGetTime())) {
      state.replace_scene(std::move(*reloaded));
      std::printf("twinlight: demo reloaded %s\n", d.scene.c_str());
    }
    info.reloads = watch.reloads();
    if (!watch.last_error().empty()) info.error = watch.last_error();

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    info.backend = backends.name();
    info.reason = backends.current().reason();
    info.frame_ms = frame_s.v;
    info.render_ms = render_s.v;
    info.plan_ms = plan_s.v;
    if (panel && draw_panel(state, info, now).switch_backend) (void)switch_backend("tab");
    if (backends.take_just_opened()) skip_stats = true;

    state.update(now);
    const auto t0 = std::chrono::steady_clock::now();
    const core::FramePlan plan = state.plan(d.width, d.height);
    const double plan_ms = ms_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    auto frame = backends.current().render(plan, core::FrameRequest{});
    const double render_ms = ms_since(t1);
    if (!frame) {
      if (scripted) return frame.error();
      info.error = frame.error().message;
    } else {
      window.upload(*frame);
    }
    window.queue_image();
    window.draw();
    if (!pending_shot.empty()) {
      if (auto r = write_screenshot(window.gl(), window.fb_w(), window.fb_h(), pending_shot); !r)
        return r;
      std::printf("twinlight: demo screenshot %s (%dx%d, %s)\n", pending_shot.c_str(),
                  window.fb_w(), window.fb_h(), backends.name().c_str());
      pending_shot.clear();
    }
    if (const GLenum e = window.gl().GetError(); e != GL_NO_ERROR) {
      const std::string msg = "demo: GL error 0x" + [&] {
        char b[16];
        std::snprintf(b, sizeof b, "%04x", e);
        return std::string(b);
      }() + " in the window's context";
      if (scripted) return core::bad_input(msg);
      info.error = msg;
    }
    glfwSwapBuffers(window.handle());

    const double frame_ms = ms_since(last_frame);
    last_frame = std::chrono::steady_clock::now();
    if (frame_index > 0) frame_s.add(frame_ms);
    render_s.add(render_ms);
    plan_s.add(plan_ms);
    if (!skip_stats && frame_index > 0) {
      BackendStats& b = stats[backends.name()];
      b.frame_ms.push_back(frame_ms);
      b.render_ms.push_back(render_ms);
      b.plan_ms.push_back(plan_ms);
    }
    skip_stats = false;
  }
  for (const auto& [name, b] : stats) {
    std::printf(
        "twinlight: demo %s: %zu frames at %dx%d, median frame %.1f ms (%.0f fps), render %.1f "
        "ms, plan %.2f ms\n",
        name.c_str(), b.frame_ms.size(), d.width, d.height, median(b.frame_ms),
        1000.0 / std::max(1e-6, median(b.frame_ms)), median(b.render_ms), median(b.plan_ms));
  }
  return {};
}

}  // namespace twinlight::demo
