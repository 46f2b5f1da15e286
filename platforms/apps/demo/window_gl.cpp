// window_gl.cpp: the window's own GL entry points (window_gl.hpp).
#include "platforms/apps/demo/window_gl.hpp"

#include <GLFW/glfw3.h>

#include <type_traits>

namespace twinlight::demo {

bool load_window_gl(WindowGl* gl, const char** missing) {
  bool ok = true;
  const auto load = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(glfwGetProcAddress(name));
    if (!fn && ok) {
      ok = false;
      *missing = name;
    }
  };
  load(gl->GenTextures, "glGenTextures");
  load(gl->DeleteTextures, "glDeleteTextures");
  load(gl->BindTexture, "glBindTexture");
  load(gl->TexParameteri, "glTexParameteri");
  load(gl->TexImage2D, "glTexImage2D");
  load(gl->TexSubImage2D, "glTexSubImage2D");
  load(gl->PixelStorei, "glPixelStorei");
  load(gl->Viewport, "glViewport");
  load(gl->ClearColor, "glClearColor");
  load(gl->Clear, "glClear");
  load(gl->ReadBuffer, "glReadBuffer");
  load(gl->ReadPixels, "glReadPixels");
  load(gl->GetError, "glGetError");
  load(gl->Finish, "glFinish");
  return ok;
}

}  // namespace twinlight::demo
