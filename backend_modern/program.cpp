#include "backend_modern/program.hpp"

#include <initializer_list>

#include "shaders/embedded.hpp"

namespace twinlight::modern {
namespace {

core::Result<GLuint> compile(GlDevice& d, GLenum stage, const char* name,
                             const std::string& defines) {
  const std::string_view text = shaders::source(name);
  if (text.empty())
    return core::Error{std::string("shader ") + name + " is not embedded", core::ErrorKind::kNoGl};
  std::string src(text);
  const size_t eol = src.find('\n');
  src.insert(eol + 1, defines);
  auto& gl = d.gl;
  const GLuint s = gl.CreateShader(stage);
  const char* p = src.c_str();
  gl.ShaderSource(s, 1, &p, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
    gl.DeleteShader(s);
    return core::Error{std::string("shader ") + name + " does not compile: " + log,
                       core::ErrorKind::kNoGl};
  }
  return s;
}

core::Result<GLuint> link(GlDevice& d, std::initializer_list<GLuint> shaders) {
  auto& gl = d.gl;
  const GLuint prog = gl.CreateProgram();
  for (GLuint s : shaders) gl.AttachShader(prog, s);
  gl.LinkProgram(prog);
  for (GLuint s : shaders) gl.DeleteShader(s);
  GLint ok = 0;
  gl.GetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetProgramInfoLog(prog, sizeof log, nullptr, log);
    gl.DeleteProgram(prog);
    return core::Error{std::string("program does not link: ") + log, core::ErrorKind::kNoGl};
  }
  return prog;
}

}  // namespace

core::Result<GLuint> build_program(GlDevice& d, const char* vertex_name, const char* fragment_name,
                                   const std::string& defines) {
  auto vs = compile(d, GL_VERTEX_SHADER, vertex_name, defines);
  if (!vs) return vs.error();
  auto fs = compile(d, GL_FRAGMENT_SHADER, fragment_name, defines);
  if (!fs) {
    d.gl.DeleteShader(*vs);
    return fs.error();
  }
  return link(d, {*vs, *fs});
}

core::Result<GLuint> build_compute_program(GlDevice& d, const char* name, const std::string& defines) {
  auto cs = compile(d, GL_COMPUTE_SHADER, name, defines);
  if (!cs) return cs.error();
  return link(d, {*cs});
}

}  // namespace twinlight::modern
