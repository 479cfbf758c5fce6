#include "render/targets.h"

#include <string>
#include <utility>

namespace apex {
namespace {

GLuint make_tex(int w, int h, GLenum internal, GLenum format, GLenum type, GLenum filter) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

void check_complete(const char* what) {
  const GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (s != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError(std::string(what) + ": framebuffer incomplete (status 0x" + std::to_string(s) + ")");
}

}  // namespace

RenderTarget::RenderTarget(int w, int h, GLenum color_format, bool with_velocity, bool with_depth)
    : width(w), height(h) {
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  color = make_tex(w, h, color_format, GL_RGBA, GL_FLOAT, GL_LINEAR);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
  GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  if (with_velocity) {
    velocity = make_tex(w, h, GL_RG16F, GL_RG, GL_FLOAT, GL_NEAREST);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, velocity, 0);
  }
  glDrawBuffers(with_velocity ? 2 : 1, bufs);
  if (with_depth) {
    depth = make_tex(w, h, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, GL_NEAREST);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
  }
  check_complete("render target");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

RenderTarget& RenderTarget::operator=(RenderTarget&& o) noexcept {
  if (this != &o) {
    release();
    fbo = std::exchange(o.fbo, 0), color = std::exchange(o.color, 0), velocity = std::exchange(o.velocity, 0);
    depth = std::exchange(o.depth, 0), width = o.width, height = o.height;
  }
  return *this;
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, width, height);
}

void RenderTarget::release() {
  if (fbo) glDeleteFramebuffers(1, &fbo);
  for (GLuint* t : {&color, &velocity, &depth})
    if (*t) glDeleteTextures(1, t), *t = 0;
  fbo = 0;
}

ShadowMap::ShadowMap(int s) : size(s) {
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  depth = make_tex(s, s, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1, 1, 1, 1};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  check_complete("shadow map");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

ShadowMap& ShadowMap::operator=(ShadowMap&& o) noexcept {
  if (this != &o) {
    release();
    fbo = std::exchange(o.fbo, 0), depth = std::exchange(o.depth, 0), size = o.size;
  }
  return *this;
}

void ShadowMap::release() {
  if (fbo) glDeleteFramebuffers(1, &fbo);
  if (depth) glDeleteTextures(1, &depth);
  fbo = depth = 0;
}

EnvCube::EnvCube(int s) : size(s) {
  glGenTextures(1, &cube);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
  for (int f = 0; f < 6; ++f)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA16F, s, s, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, w, GL_CLAMP_TO_EDGE);
  glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, s, s);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X, cube, 0);
  check_complete("environment cube map");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

EnvCube& EnvCube::operator=(EnvCube&& o) noexcept {
  if (this != &o) {
    release();
    fbo = std::exchange(o.fbo, 0), cube = std::exchange(o.cube, 0), depth = std::exchange(o.depth, 0);
    size = o.size;
  }
  return *this;
}

void EnvCube::bind_face(int face) const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, cube, 0);
  glViewport(0, 0, size, size);
}

void EnvCube::release() {
  if (fbo) glDeleteFramebuffers(1, &fbo);
  if (cube) glDeleteTextures(1, &cube);
  if (depth) glDeleteRenderbuffers(1, &depth);
  fbo = cube = depth = 0;
}

}  // namespace apex
