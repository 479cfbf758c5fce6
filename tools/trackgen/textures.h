// Procedural, tileable 256 x 256 textures (fixed-seed integer hash noise, so the PNGs are byte-identical on
// every run), written with stb_image_write.
#pragma once

#include <string>
#include <vector>

namespace trackgen {

// Writes every texture into dir (which must exist); returns the file names written.
std::vector<std::string> write_textures(const std::string& dir);

}  // namespace trackgen
