#include "render/texture.h"

#include <stb_image.h>

#include <cstdio>

namespace apex {


TextureCache::~TextureCache() {
  for (auto& [k, t] : files_)
    if (t) glDeleteTextures(1, &t);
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

GLuint TextureCache::get(const std::string& path, bool srgb, unsigned fallback_rgba) {
  const std::string key = path + (srgb ? "#srgb" : "#linear");
  if (auto it = files_.find(key); it != files_.end()) return it->second ? it->second : solid(fallback_rgba);
  stbi_set_flip_vertically_on_load(1);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) {
    std::fprintf(stderr, "apex: %s: cannot load texture (%s); using a solid colour\n", path.c_str(),
                 stbi_failure_reason() ? stbi_failure_reason() : "unknown reason");
    files_[key] = 0;
    return solid(fallback_rgba);
  }
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
  stbi_image_free(data);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  if (anisotropy_ > 1 && GLEW_EXT_texture_filter_anisotropic)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, static_cast<float>(anisotropy_));
  else
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -0.5f);
  files_[key] = t;
  return t;
}

}  // namespace apex
