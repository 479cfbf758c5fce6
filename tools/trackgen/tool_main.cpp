#include "tool_main.h"

#include <cstdio>
#include <cstring>
#include <exception>

namespace trackgen {

int tool_main(int argc, char** argv, const char* program, int (*run)(const std::string& out)) {
  std::string out;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out = argv[++i];
    } else if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("usage: %s --out DIR   (DIR's last component names the files: DIR/NAME.toml ...)\n", program);
      return 0;
    } else {
      std::fprintf(stderr, "%s: unknown argument '%s' (try --help)\n", program, argv[i]);
      return 2;
    }
  }
  if (out.empty()) {
    std::fprintf(stderr, "%s: --out DIR is required\n", program);
    return 2;
  }
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  try {
    return run(out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace trackgen
