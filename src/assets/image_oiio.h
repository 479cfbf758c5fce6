// The C interface of the OpenImageIO reader module (libapex_image_oiio.so, image_oiio.cpp). OpenImageIO brings
// some 260 shared libraries that take ~0.4 s to load, so apex does not link it: image_file.cpp loads this module
// the first time a texture is in a format stb does not read (SGI .rgb of TORCS tracks, TIFF, DDS, EXR, ...).
#pragma once

extern "C" {

struct ApexOiioImage {
  int width, height, channels;  ///< channels 1..4 as stored (grey, grey + alpha, RGB, RGBA)
  unsigned char* pixels;        ///< width * height * channels bytes, rows top to bottom; free with apex_oiio_free
  char format[32];              ///< the reader's format name ("sgi", "tiff", ...)
  char error[512];              ///< why not, when the call returns 0
};

/// Opens `path`; with header_only, fills width/height/channels/format and reads no pixels. Refuses images with a
/// side over max_side. Returns 1 on success, 0 with `error` set.
typedef int (*ApexOiioRead)(const char* path, int header_only, int max_side, ApexOiioImage* out);
typedef void (*ApexOiioFree)(ApexOiioImage* image);

int apex_oiio_read(const char* path, int header_only, int max_side, ApexOiioImage* out);
void apex_oiio_free(ApexOiioImage* image);
}
