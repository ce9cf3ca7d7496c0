// libFuzzer harness: glTF 2.0 and GLB loading (gltf_asset.*). Each input goes through
// load_gltf_asset_from_memory (a GLB is told apart by its magic, anything else is .gltf text)
// with a base folder holding the small external buffers and images of tests/data, so inputs
// that reference them by uri reach the accessor, index and texture code. Beyond "no crash, no
// hang, no leak" it checks the contract: a refusal is one line naming the file, and an accepted
// asset is consistent (indices in range, one normal per position, finite bounds containing
// every position, material and texture references valid).

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <span>
#include <string>

#include "assets/gltf_asset.h"

namespace {

namespace fs = std::filesystem;

// The external files the seed .gltf inputs name, copied once into the harness's own folder.
const fs::path& base_folder() {
  static const fs::path made = [] {
    const fs::path root =
        fs::temp_directory_path() / ("tarn-fuzz-gltf-asset-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    static fs::path removed_at_exit = root;
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(removed_at_exit, ignored);
    });
    const fs::path data = fs::path(TARN_SOURCE_DIR) / "tests" / "data";
    for (const fs::path& file : {data / "gltf" / "Cube" / "Cube.bin",
                                 data / "gltf" / "Cube" / "Cube_MetallicRoughness.png",
                                 data / "gltf-extra" / "CubeImageUriSpaces.bin",
                                 data / "gltf-extra" / "2x2 image has spaces.png",
                                 data / "gltf-malformed" / "simpleTriangle.bin"}) {
      fs::copy_file(file, root / file.filename());
    }
    return root;
  }();
  return made;
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void check_accepted(const tarn::assets::Asset& asset) {
  if (!finite(asset.bounds_min_m) || !finite(asset.bounds_max_m)) std::abort();
  for (const tarn::assets::MeshPart& part : asset.parts) {
    if (part.normals.size() != part.positions_m.size()) std::abort();
    if (!part.uv0.empty() && part.uv0.size() != part.positions_m.size()) std::abort();
    if (part.indices.size() % 3 != 0) std::abort();
    for (const uint32_t index : part.indices)
      if (index >= part.positions_m.size()) std::abort();
    for (const glm::vec3& p : part.positions_m) {
      if (!finite(p)) std::abort();
      if (glm::any(glm::lessThan(p, asset.bounds_min_m)) ||
          glm::any(glm::greaterThan(p, asset.bounds_max_m))) {
        std::abort();
      }
    }
    if (part.material < -1 || part.material >= static_cast<int>(asset.materials.size()))
      std::abort();
  }
  for (const tarn::assets::Material& material : asset.materials) {
    if (material.base_color_texture < -1 ||
        material.base_color_texture >= static_cast<int>(asset.textures.size())) {
      std::abort();
    }
  }
  for (const tarn::assets::TextureImage& texture : asset.textures) {
    if (texture.rgba8.size() != size_t(texture.width) * size_t(texture.height) * 4) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto loaded = tarn::assets::load_gltf_asset_from_memory(std::span<const uint8_t>(data, size),
                                                          base_folder(), "prop.gltf");
  if (!loaded) {
    const std::string message = loaded.error().message();
    if (message.find('\n') != std::string::npos) std::abort();  // one line
    if (message.find("prop.gltf") == std::string::npos) std::abort();
    return 0;
  }
  check_accepted(*loaded);
  return 0;
}
