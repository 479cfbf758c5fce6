// Image files of every format OpenImageIO reads (PNG, JPEG, TGA, BMP, TIFF, DDS, SGI .rgb/.rgba/.bw of TORCS and
// Speed Dreams tracks, ...) as 8-bit RGBA, for textures. No GL here: the renderer uploads what this returns.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace apex {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  ///< width * height * 4 bytes, rows bottom to top (OpenGL's v = 0 first)
  bool has_alpha = false;     ///< the file has an alpha channel
  bool cutout = false;        ///< some texels have alpha below one half: drawn alpha-tested (trees, fences)
  std::string format;         ///< the reader's name for the format: "sgi", "png", "jpeg", ...
};

/// Largest side [texels] accepted; larger images are an error, not an allocation the file chooses.
constexpr int kMaxImageSide = 16384;

/// Reads and converts to RGBA (grey to grey-grey-grey, no alpha to opaque). Throws InputError naming the file and
/// the reader's reason: missing, unreadable, not an image, larger than kMaxImageSide.
Image read_image(const std::string& path);

/// Whether the file opens as an image (its header only: cheap). `why` gets the reason when not.
bool image_readable(const std::string& path, std::string* why = nullptr);

}  // namespace apex
