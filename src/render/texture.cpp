#include "render/texture.h"

#include <cstdio>

#include "assets/image_file.h"
#include "core/error.h"

namespace apex {


TextureCache::~TextureCache() {
  for (auto& [k, f] : files_)
    if (f.id) glDeleteTextures(1, &f.id);
  for (auto& [k, t] : solids_) glDeleteTextures(1, &t);
}

GLuint TextureCache::solid(unsigned rgba) {
  if (auto it = solids_.find(rgba); it != solids_.end()) return it->second;
  const unsigned char px[4] = {static_cast<unsigned char>(rgba >> 24), static_cast<unsigned char>(rgba >> 16),
                               static_cast<unsigned char>(rgba >> 8), static_cast<unsigned char>(rgba)};
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  solids_[rgba] = t;
  return t;
}

GLuint TextureCache::get(const std::string& path, bool srgb, unsigned fallback_rgba, bool* cutout) {
  const std::string key = path + (srgb ? "#srgb" : "#linear");
  auto it = files_.find(key);
  if (it == files_.end()) {
    File f;
    try {
      const Image img = read_image(path);
      f.cutout = img.cutout;
      glGenTextures(1, &f.id);
      glBindTexture(GL_TEXTURE_2D, f.id);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, img.width, img.height, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, img.rgba.data());
      glGenerateMipmap(GL_TEXTURE_2D);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
      if (anisotropy_ > 1 && GLEW_EXT_texture_filter_anisotropic)
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, static_cast<float>(anisotropy_));
      else
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -0.5f);
    } catch (const InputError& e) {
      std::fprintf(stderr, "apex: warning: %s; using a solid colour\n", e.what());
    }
    it = files_.emplace(key, f).first;
  }
  if (cutout) *cutout = it->second.cutout;
  return it->second.id ? it->second.id : solid(fallback_rgba);
}

}  // namespace apex
