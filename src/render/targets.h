// Off-screen render targets: colour textures (HDR float or 8-bit) with optional depth texture and velocity
// attachment, the sun's shadow map and the environment cube map.
#pragma once
#include "render/gl.h"

namespace apex {

struct RenderTarget {
  GLuint fbo = 0, color = 0, velocity = 0, depth = 0;
  int width = 0, height = 0;

  RenderTarget() = default;
  /// `color_format` e.g. GL_RGBA16F; `with_velocity` adds an RG16F attachment 1; `with_depth` a depth texture.
  RenderTarget(int w, int h, GLenum color_format, bool with_velocity, bool with_depth);
  ~RenderTarget() { release(); }
  RenderTarget(RenderTarget&& o) noexcept { *this = static_cast<RenderTarget&&>(o); }
  RenderTarget& operator=(RenderTarget&& o) noexcept;
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;
  void bind() const;
  void release();
};

struct ShadowMap {
  GLuint fbo = 0, depth = 0;
  int size = 0;
  ShadowMap() = default;
  explicit ShadowMap(int size);
  ~ShadowMap() { release(); }
  ShadowMap(ShadowMap&& o) noexcept { *this = static_cast<ShadowMap&&>(o); }
  ShadowMap& operator=(ShadowMap&& o) noexcept;
  void release();
};

/// RGBA16F cube map with mipmaps (rough reflections and sky ambient read the small levels) and a shared depth
/// renderbuffer; face f is drawn after bind_face(f).
struct EnvCube {
  GLuint fbo = 0, cube = 0, depth = 0;
  int size = 0;
  EnvCube() = default;
  explicit EnvCube(int size);
  ~EnvCube() { release(); }
  EnvCube(EnvCube&& o) noexcept { *this = static_cast<EnvCube&&>(o); }
  EnvCube& operator=(EnvCube&& o) noexcept;
  void bind_face(int face) const;
  void release();
};

}  // namespace apex
