#include "assets/image_file.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "core/error.h"

namespace apex {
namespace {

std::unique_ptr<OIIO::ImageInput> open(const std::string& path, std::string& why) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    why = OIIO::geterror();
    if (why.empty()) why = "not an image any reader recognises";
    return nullptr;
  }
  const OIIO::ImageSpec& s = in->spec();
  if (s.width <= 0 || s.height <= 0 || s.nchannels <= 0) {
    why = "the image has no pixels";
    return nullptr;
  }
  if (s.width > kMaxImageSide || s.height > kMaxImageSide) {
    why = std::to_string(s.width) + "x" + std::to_string(s.height) + " texels, more than the " +
          std::to_string(kMaxImageSide) + " a side apex accepts";
    return nullptr;
  }
  return in;
}

}  // namespace

bool image_readable(const std::string& path, std::string* why) {
  std::string w;
  const bool ok = open(path, w) != nullptr;
  if (why) *why = w;
  return ok;
}

Image read_image(const std::string& path) {
  std::string why;
  auto in = open(path, why);
  if (!in) throw InputError(Error{path, 0, "", "cannot read image: " + why});
  const OIIO::ImageSpec& s = in->spec();
  const int nc = std::min(s.nchannels, 4);
  const size_t w = static_cast<size_t>(s.width), h = static_cast<size_t>(s.height);
  std::vector<uint8_t> px(w * h * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, px.data())) {
    const std::string e = in->geterror();
    throw InputError(Error{path, 0, "", "cannot read image: " + (e.empty() ? std::string("read failed") : e)});
  }
  Image out;
  out.width = s.width;
  out.height = s.height;
  out.format = in->format_name();
  // Grey (1), grey + alpha (2), RGB (3), RGBA (4); alpha is the spec's alpha channel or the fourth.
  out.has_alpha = nc == 2 || nc == 4;
  out.rgba.resize(w * h * 4);
  for (size_t row = 0; row < h; ++row) {
    const uint8_t* src = px.data() + (h - 1 - row) * w * nc;  // the file's rows run top to bottom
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

}  // namespace apex
