#include "world/prop_assets.h"

#include <cstdio>

namespace tarn::world {

void PropAssets::load_for(const Level& level, const std::filesystem::path& level_folder) {
  for (size_t i = 0; i < level.props.size(); ++i) {
    const std::filesystem::path path = level_folder / level.props[i].asset;
    auto [it, first] = loaded_.try_emplace(path);
    if (!first) continue;
    std::error_code ec;
    // A missing file was reported by the level loader already.
    if (!std::filesystem::is_regular_file(path, ec)) continue;
    // Nothing it reads may lie outside the level folder or be reached through a link.
    auto asset = assets::load_gltf_asset(path, level_folder);
    if (!asset) {
      std::fprintf(stderr, "warning: %s; props[%zu] is left out\n", asset.error().message().c_str(),
                   i);
      continue;
    }
    it->second = std::make_shared<const assets::Asset>(std::move(*asset));
  }
}

const assets::Asset* PropAssets::find(const std::filesystem::path& level_folder,
                                      const std::string& asset) const {
  const auto it = loaded_.find(level_folder / asset);
  return it == loaded_.end() ? nullptr : it->second.get();
}

std::vector<std::optional<sim::PropShape>> PropAssets::shapes(
    const Level& level, const std::filesystem::path& level_folder) const {
  std::vector<std::optional<sim::PropShape>> shapes;
  for (const Prop& prop : level.props) {
    const assets::Asset* asset = find(level_folder, prop.asset);
    if (asset) {
      shapes.push_back(sim::PropShape{asset->bounds_min_m, asset->bounds_max_m});
    } else {
      shapes.push_back(std::nullopt);
    }
  }
  return shapes;
}

}  // namespace tarn::world
