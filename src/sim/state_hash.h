// FNV-1a over the exact bytes of doubles: two runs hash equal only if they are bit-identical.
#pragma once
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace apex {

class StateHasher {
 public:
  void add(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    add_word(bits);
  }
  void add_word(uint64_t bits) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (bits >> (8 * i)) & 0xffu;
      h_ *= 1099511628211ull;
    }
  }
  void add(const std::vector<double>& v) { for (double x : v) add(x); }
  template <size_t N>
  void add(const std::array<double, N>& v) { for (double x : v) add(x); }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 1469598103934665603ull;
};

}  // namespace apex
