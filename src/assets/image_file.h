// Image files as 8-bit RGBA, for textures: what stb reads (PNG, JPEG, TGA, BMP, ...; by content, whatever the
// extension), and every other format OpenImageIO reads (SGI .rgb/.rgba/.bw of TORCS and Speed Dreams tracks, TIFF,
// DDS, EXR, ...) through its module, loaded on first use (image_oiio.h). No GL here: the renderer uploads what this
// returns.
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
  std::string format;         ///< the format: "png", "jpeg", "bmp", "gif", "stb" (TGA and the rest stb reads), or
                              ///< OpenImageIO's name ("sgi", "tiff", "dds", ...)
};

/// Largest side [texels] accepted; larger images are an error, not an allocation the file chooses.
constexpr int kMaxImageSide = 16384;

/// For a PNG, every chunk's declared length against the bytes the file has: "" when they fit (or the file is no
/// PNG), else which chunk claims how much. stb reserves what the IDAT chunks claim before it reads them (a 419-byte
/// file claiming 1.6 GB had it ask for 2 GiB), so read_image and the terrain loader check this first.
std::string png_chunk_lengths_error(const std::string& path);

/// Reads and converts to RGBA (grey to grey-grey-grey, no alpha to opaque). Throws InputError naming the file and
/// the reader's reason: missing, unreadable, not an image, larger than kMaxImageSide.
Image read_image(const std::string& path);

/// Whether the file opens as an image (its header only: cheap). `why` gets the reason when not.
bool image_readable(const std::string& path, std::string* why = nullptr);

}  // namespace apex
