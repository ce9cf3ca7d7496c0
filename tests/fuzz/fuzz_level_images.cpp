// libFuzzer harness: the image checks and decoding of heightmaps and masks (level_images.*).
// Each input is written as a file of every extension the level format accepts (heightmap:
// .png, .tif, .tiff, .exr; mask: .png) and read through read_heightmap and read_water_mask,
// so the extension-and-magic check, the header limits and OpenImageIO's decoders all see it.
// Beyond "no crash, no hang, no leak" it checks the contract: a refusal is one line naming the
// file, and an accepted image has the size it claims (every sample present, none NaN).

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <OpenImageIO/imageio.h>

#include "level/level_images.h"
#include "level/level_schema.h"

namespace {

namespace fs = std::filesystem;

const fs::path& folder() {
  static const fs::path made = [] {
    const fs::path root =
        fs::temp_directory_path() / ("tarn-fuzz-level-images-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    static fs::path removed_at_exit = root;
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(removed_at_exit, ignored);
    });
    return root;
  }();
  return made;
}

void write(const fs::path& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// A refusal: one line that names the file as shown.
void check_refusal(const tarn::Error& error, const std::string& shown) {
  const std::string message = error.message();
  if (message.find('\n') != std::string::npos) std::abort();
  if (message.find(shown) == std::string::npos) std::abort();
}

bool side_in_limits(int side) {
  return side >= tarn::schema::kMinImageSide && side <= tarn::schema::kMaxImageSide;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // One decoding thread: deterministic, and the harness's time is the decoder's.
  OIIO::attribute("threads", 1);
  OIIO::attribute("exr_threads", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  for (const char* name : {"terrain.png", "terrain.tif", "terrain.tiff", "terrain.exr"}) {
    const fs::path path = folder() / name;
    write(path, data, size);
    auto heightmap = tarn::read_heightmap(path, name);
    if (!heightmap) {
      check_refusal(heightmap.error(), name);
    } else {
      if (!side_in_limits(heightmap->width) || !side_in_limits(heightmap->height)) std::abort();
      if (heightmap->values.size() != size_t(heightmap->width) * size_t(heightmap->height))
        std::abort();
      for (const float h : heightmap->values)
        if (!std::isfinite(h)) std::abort();
    }
  }
  const fs::path mask_path = folder() / "water.png";
  write(mask_path, data, size);
  auto mask = tarn::read_water_mask(mask_path, "water.png");
  if (!mask) {
    check_refusal(mask.error(), "water.png");
  } else {
    if (!side_in_limits(mask->width) || !side_in_limits(mask->height)) std::abort();
    if (mask->ids.size() != size_t(mask->width) * size_t(mask->height)) std::abort();
  }
  return 0;
}
