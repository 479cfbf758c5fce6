// Shader loading: the file is read whole; a missing file or a compile/link failure throws with the GL log.
#include "render/shader.h"

#include <fstream>
#include <sstream>

namespace apex {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw RenderError(path + ": cannot open shader file");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

GLuint compile(GLenum type, const std::string& path) {
  const std::string src = read_file(path);
  const GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw RenderError(path + ": shader compile failed:\n" + log);
  }
  return s;
}

}  // namespace

Shader::Shader(const std::string& dir, const std::string& vert, const std::string& frag) {
  const GLuint v = compile(GL_VERTEX_SHADER, dir + "/" + vert);
  GLuint f = 0;
  try {
    f = compile(GL_FRAGMENT_SHADER, dir + "/" + frag);
  } catch (...) {
    glDeleteShader(v);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, v);
  glAttachShader(id_, f);
  glBindAttribLocation(id_, 0, "a_position");
  glBindAttribLocation(id_, 1, "a_normal");
  glBindAttribLocation(id_, 2, "a_uv");
  glBindAttribLocation(id_, 3, "a_tangent");
  glBindFragDataLocation(id_, 0, "o_color");
  glBindFragDataLocation(id_, 1, "o_velocity");
  glLinkProgram(id_);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    id_ = 0;
    throw RenderError(dir + "/" + vert + " + " + frag + ": shader link failed:\n" + log);
  }
}

Shader::~Shader() {
  if (id_) glDeleteProgram(id_);
}

Shader& Shader::operator=(Shader&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = o.id_;
    locs_ = std::move(o.locs_);
    o.id_ = 0;
  }
  return *this;
}

GLint Shader::loc(const char* name) const {
  auto it = locs_.find(name);
  if (it != locs_.end()) return it->second;
  const GLint l = glGetUniformLocation(id_, name);
  locs_.emplace(name, l);
  return l;
}

}  // namespace apex
