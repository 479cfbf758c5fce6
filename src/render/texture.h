// Textures from image files (assets/image_file: every format OpenImageIO reads, SGI .rgb included; rows bottom
// first, as MeshData's UVs expect) and solid 1x1 stand-ins. A missing or unreadable image is a warning and a
// stand-in, never a failure (render assets may fall back; ARCHITECTURE.md convention 5). Track textures were
// checked at import (assets/texture_lookup), so a failure here is a file that changed since or a car texture.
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
  /// `cutout` (if given) is set when some texels have alpha below one half: draw it alpha-tested.
  /// If the file cannot be read, prints "path: reason" once and returns `fallback_rgba`'s solid texture.
  GLuint get(const std::string& path, bool srgb, unsigned fallback_rgba, bool* cutout = nullptr);
  /// A 1x1 texture of one colour (0xRRGGBBAA).
  GLuint solid(unsigned rgba);

 private:
  struct File {
    GLuint id = 0;  ///< 0: could not be read
    bool cutout = false;
  };
  std::map<std::string, File> files_;
  std::map<unsigned, GLuint> solids_;
  int anisotropy_ = 8;
};

}  // namespace apex
