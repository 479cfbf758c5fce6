#include "assets/image_file.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <system_error>

#include "assets/image_oiio.h"
#include "assets/stb_decode.h"
#include "core/error.h"

namespace apex {
namespace {

// --- stb: PNG, JPEG, TGA, BMP, PSD, GIF, HDR, PIC, PNM, recognised by their content (not their extension) ---

const char* stb_format(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  unsigned char m[4] = {0, 0, 0, 0};
  const size_t n = f ? std::fread(m, 1, 4, f) : 0;
  if (f) std::fclose(f);
  if (n >= 4 && m[0] == 0x89 && m[1] == 'P' && m[2] == 'N' && m[3] == 'G') return "png";
  if (n >= 2 && m[0] == 0xFF && m[1] == 0xD8) return "jpeg";
  if (n >= 2 && m[0] == 'B' && m[1] == 'M') return "bmp";
  if (n >= 3 && m[0] == 'G' && m[1] == 'I' && m[2] == 'F') return "gif";
  return "stb";  // TGA has no magic number; PSD, HDR, PIC, PNM are rare for textures
}

// --- OpenImageIO, through its module (image_oiio.h), for everything else: SGI, TIFF, DDS, EXR, ... ---

struct OiioModule {
  ApexOiioRead read = nullptr;
  ApexOiioFree free = nullptr;
  std::string error;  ///< why it is not available
};

const OiioModule& oiio() {
  static OiioModule m;
  static std::once_flag once;
  std::call_once(once, [] {
    constexpr const char* kName = "libapex_image_oiio.so";
    // In the tree the binary belongs to: next to it, in the build tree's src/ beside its tests/ or bench/, or an
    // install's PREFIX/lib/apex beside PREFIX/bin. Then by name (LD_LIBRARY_PATH). Paths, not the run path: under
    // AddressSanitizer dlopen is called from its interceptor, whose library has no run path.
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
    void* h = nullptr;
    std::string tried;
    if (!ec)
      for (const std::filesystem::path& dir : {exe, exe.parent_path() / "src", exe.parent_path() / "lib" / "apex"}) {
        const std::filesystem::path p = dir / kName;
        if (!std::filesystem::exists(p, ec)) continue;
        h = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (h) break;
        const char* e = dlerror();
        tried += std::string(tried.empty() ? "" : "; ") + p.string() + ": " + (e ? e : "does not load");
      }
    if (!h) h = dlopen(kName, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      m.error = std::string("the OpenImageIO reader ") + kName + " does not load (" +
                (tried.empty() ? std::string(e ? e : "not found") + "; looked next to " + exe.string() : tried) + ")";
      return;
    }
    m.read = reinterpret_cast<ApexOiioRead>(dlsym(h, "apex_oiio_read"));
    m.free = reinterpret_cast<ApexOiioFree>(dlsym(h, "apex_oiio_free"));
    if (!m.read || !m.free) m.error = std::string(kName) + " lacks apex_oiio_read";
  });
  return m;
}

std::string too_large(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h) + " texels, more than the " + std::to_string(kMaxImageSide) +
         " a side apex accepts";
}

/// Rows top to bottom, `nc` channels -> RGBA bottom to top.
Image to_rgba(const unsigned char* px, int width, int height, int nc, const std::string& format) {
  Image out;
  out.width = width;
  out.height = height;
  out.format = format;
  // Grey (1), grey + alpha (2), RGB (3), RGBA (4).
  out.has_alpha = nc == 2 || nc == 4;
  const size_t w = static_cast<size_t>(width), h = static_cast<size_t>(height);
  out.rgba.resize(w * h * 4);
  for (size_t row = 0; row < h; ++row) {
    const unsigned char* src = px + (h - 1 - row) * w * nc;
    uint8_t* dst = out.rgba.data() + row * w * 4;
    for (size_t x = 0; x < w; ++x, src += nc, dst += 4) {
      dst[0] = src[0];
      dst[1] = nc >= 3 ? src[1] : src[0];
      dst[2] = nc >= 3 ? src[2] : src[0];
      dst[3] = nc == 4 ? src[3] : nc == 2 ? src[1] : 255;
      if (dst[3] < 128) out.cutout = true;
    }
  }
  return out;
}

}  // namespace

bool image_readable(const std::string& path, std::string* why) {
  std::string w;
  stb::Header head;
  bool ok = false;
  if (stb::read_header(path, head)) {
    ok = head.width > 0 && head.height > 0 && head.width <= kMaxImageSide && head.height <= kMaxImageSide;
    if (!ok) w = too_large(head.width, head.height);
  } else if (const OiioModule& m = oiio(); m.read) {
    ApexOiioImage img;
    ok = m.read(path.c_str(), 1, kMaxImageSide, &img) == 1;
    if (!ok) w = img.error;
  } else {
    w = std::string("not a format stb reads, and ") + m.error;
  }
  if (why) *why = w;
  return ok;
}

std::string png_chunk_lengths_error(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), 8);
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() != 8 || !std::equal(sig, sig + 8, png)) return "";
  in.seekg(0, std::ios::end);
  const unsigned long long size = static_cast<unsigned long long>(in.tellg());
  unsigned long long at = 8;
  while (at + 12 <= size) {  // length (4, big-endian), type (4), data, CRC (4)
    unsigned char head[8] = {};
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(head), 8);
    if (in.gcount() != 8) break;
    const unsigned long long length = (static_cast<unsigned long long>(head[0]) << 24) |
                                      (static_cast<unsigned long long>(head[1]) << 16) |
                                      (static_cast<unsigned long long>(head[2]) << 8) | head[3];
    if (length > size - at - 12)
      return "its chunk at byte " + std::to_string(at) + " claims " + std::to_string(length) + " bytes, the file has " +
             std::to_string(size - at - 12) + " after it";
    if (std::equal(head + 4, head + 8, "IEND")) break;
    at += 12 + length;
  }
  return "";
}

Image read_image(const std::string& path) {
  const auto fail = [&](const std::string& why) { return InputError(Error{path, 0, "", "cannot read image: " + why}); };
  if (const std::string lie = png_chunk_lengths_error(path); !lie.empty()) throw fail("corrupt: " + lie);
  if (stb::Header head; stb::read_header(path, head)) {
    if (head.width <= 0 || head.height <= 0) throw fail("the image has no pixels");
    if (head.width > kMaxImageSide || head.height > kMaxImageSide) throw fail(too_large(head.width, head.height));
    stb::Pixels px;
    std::string why;
    if (!stb::decode(path, std::clamp(head.channels, 1, 4), false, px, why)) throw fail(why);
    return to_rgba(px.u8(), px.width, px.height, px.channels, stb_format(path));
  }
  const OiioModule& m = oiio();
  if (!m.read) throw fail(std::string("not a format stb reads, and ") + m.error);
  ApexOiioImage img;
  if (m.read(path.c_str(), 0, kMaxImageSide, &img) != 1) throw fail(img.error);
  Image out = to_rgba(img.pixels, img.width, img.height, img.channels, img.format);
  m.free(&img);
  return out;
}

}  // namespace apex
