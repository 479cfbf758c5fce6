// A 16-bit grey PNG writer (libpng): the height map.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace terraingen {

// `v`: width * height samples, row 0 first (the image's top row). Throws std::runtime_error on failure.
void write_png16(const std::string& path, int width, int height, const std::vector<std::uint16_t>& v);

}  // namespace terraingen
