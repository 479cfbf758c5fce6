// GLSL programs loaded at run time from shaders/, with errors that name the file and carry the GL log.
#pragma once
#include <Eigen/Core>
#include <string>
#include <unordered_map>

#include "render/gl.h"

namespace apex {

class Shader {
 public:
  Shader() = default;
  /// Compiles dir/vert and dir/frag (GLSL 330 core) and links them; throws RenderError naming the file.
  Shader(const std::string& dir, const std::string& vert, const std::string& frag);
  ~Shader();
  Shader(Shader&& o) noexcept { *this = std::move(o); }
  Shader& operator=(Shader&& o) noexcept;
  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;

  void use() const { glUseProgram(id_); }
  GLuint id() const { return id_; }
  GLint loc(const char* name) const;
  void set(const char* n, int v) const { glUniform1i(loc(n), v); }
  void set(const char* n, float v) const { glUniform1f(loc(n), v); }
  void set(const char* n, const Eigen::Vector2f& v) const { glUniform2fv(loc(n), 1, v.data()); }
  void set(const char* n, const Eigen::Vector3f& v) const { glUniform3fv(loc(n), 1, v.data()); }
  void set(const char* n, const Eigen::Vector4f& v) const { glUniform4fv(loc(n), 1, v.data()); }
  void set(const char* n, const Eigen::Matrix4f& m) const { glUniformMatrix4fv(loc(n), 1, GL_FALSE, m.data()); }
  void set(const char* n, const Eigen::Matrix3f& m) const { glUniformMatrix3fv(loc(n), 1, GL_FALSE, m.data()); }

 private:
  GLuint id_ = 0;
  mutable std::unordered_map<std::string, GLint> locs_;
};

}  // namespace apex
