// tarn-test-levels OUT_DIR: writes the shader tests' level OUT_DIR/pool (see pool_level.h).
// tests/golden/levels/pool is its output; a test checks that it still is.
#include <cstdio>

#include "level/level_io.h"
#include "pool_level.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: tarn-test-levels OUT_DIR\n");
    return 1;
  }
  const std::filesystem::path folder = std::filesystem::path(argv[1]) / "pool";
  if (tarn::Status saved = tarn::save_level(tarn::testing::make_pool_level(), folder); !saved) {
    std::fprintf(stderr, "error: %s\n", saved.error().message().c_str());
    return 1;
  }
  std::printf("wrote %s\n", folder.string().c_str());
  return 0;
}
