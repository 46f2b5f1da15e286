// window_gl.hpp: the few GL 1.1-level entry points the demo window itself calls (the frame's
// texture, clearing, the screenshot), loaded from the window's own context through
// glfwGetProcAddress. Nothing links libGL: GLFW and ImGui's OpenGL 3 renderer load it at run
// time, as the EGL and OSMesa contexts are.
#pragma once

#include <GL/gl.h>

namespace twinlight::demo {

struct WindowGl {
  void (*GenTextures)(GLsizei, GLuint*) = nullptr;
  void (*DeleteTextures)(GLsizei, const GLuint*) = nullptr;
  void (*BindTexture)(GLenum, GLuint) = nullptr;
  void (*TexParameteri)(GLenum, GLenum, GLint) = nullptr;
  void (*TexImage2D)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum,
                     const void*) = nullptr;
  void (*TexSubImage2D)(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum,
                        const void*) = nullptr;
  void (*PixelStorei)(GLenum, GLint) = nullptr;
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;
  void (*ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat) = nullptr;
  void (*Clear)(GLbitfield) = nullptr;
  void (*ReadBuffer)(GLenum) = nullptr;
  void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;
  GLenum (*GetError)() = nullptr;
  void (*Finish)() = nullptr;
};

// Loads every entry point from the current context; false names the first one missing.
bool load_window_gl(WindowGl* gl, const char** missing);

}  // namespace twinlight::demo
