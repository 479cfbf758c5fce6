// The OpenImageIO reader module (image_oiio.h): built as libapex_image_oiio.so and loaded on demand.
#include "assets/image_oiio.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

void set_error(ApexOiioImage* out, const std::string& why) {
  std::snprintf(out->error, sizeof out->error, "%s", why.c_str());
}

}  // namespace

extern "C" int apex_oiio_read(const char* path, int header_only, int max_side, ApexOiioImage* out) {
  std::memset(out, 0, sizeof *out);
  try {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
      const std::string e = OIIO::geterror();
      set_error(out, e.empty() ? "not an image any reader recognises" : e);
      return 0;
    }
    const OIIO::ImageSpec& s = in->spec();
    if (s.width <= 0 || s.height <= 0 || s.nchannels <= 0) {
      set_error(out, "the image has no pixels");
      return 0;
    }
    if (s.width > max_side || s.height > max_side) {
      set_error(out, std::to_string(s.width) + "x" + std::to_string(s.height) + " texels, more than the " +
                         std::to_string(max_side) + " a side apex accepts");
      return 0;
    }
    out->width = s.width;
    out->height = s.height;
    out->channels = std::min(s.nchannels, 4);
    std::snprintf(out->format, sizeof out->format, "%s", in->format_name());
    if (header_only) return 1;
    const size_t bytes = static_cast<size_t>(s.width) * static_cast<size_t>(s.height) * out->channels;
    out->pixels = static_cast<unsigned char*>(std::malloc(bytes));
    if (!out->pixels) {
      set_error(out, "out of memory for " + std::to_string(bytes) + " bytes");
      return 0;
    }
    if (!in->read_image(0, 0, 0, out->channels, OIIO::TypeDesc::UINT8, out->pixels)) {
      const std::string e = in->geterror();
      apex_oiio_free(out);
      set_error(out, e.empty() ? "read failed" : e);
      return 0;
    }
    return 1;
  } catch (const std::exception& e) {  // nothing C++ crosses the C interface
    apex_oiio_free(out);
    set_error(out, e.what());
    return 0;
  }
}

extern "C" void apex_oiio_free(ApexOiioImage* image) {
  std::free(image->pixels);
  image->pixels = nullptr;
}
