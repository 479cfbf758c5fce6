// Textures from image files (stb_image, flipped so v = 0 is the bottom row, as MeshData's UVs are) and solid
// 1x1 stand-ins. A missing or unreadable image is a warning and a stand-in, never a failure (render assets may
// fall back; ARCHITECTURE.md convention 5).
#pragma once
#include <map>
#include <string>

#include "render/gl.h"

namespace apex {

class TextureCache {
 public:
  /// `anisotropy` 1 = trilinear only (with a -0.5 LOD bias so grazing ground keeps some detail).
  explicit TextureCache(int anisotropy = 8) : anisotropy_(anisotropy) {}
  ~TextureCache();
  TextureCache(const TextureCache&) = delete;
  TextureCache& operator=(const TextureCache&) = delete;

  /// The texture for `path` (loaded once; mipmapped, anisotropic where supported); `srgb` for colour maps.
  /// If the file cannot be read, prints "path: reason" once and returns `fallback_rgba`'s solid texture.
  GLuint get(const std::string& path, bool srgb, unsigned fallback_rgba);
  /// A 1x1 texture of one colour (0xRRGGBBAA).
  GLuint solid(unsigned rgba);

 private:
  std::map<std::string, GLuint> files_;
  std::map<unsigned, GLuint> solids_;
  int anisotropy_ = 8;
};

}  // namespace apex
