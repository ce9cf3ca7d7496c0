#pragma once
// The glTF/GLB assets a level's props stand for, each loaded once (tarn_assets) and shared:
// the world takes their bounds for the props' motion, the renderer uploads their meshes. A
// missing or malformed asset is not an error: props that use it are left out, with one
// warning on stderr. No GL.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assets/gltf_asset.h"
#include "level/level.h"
#include "sim/prop_motion.h"

namespace tarn::world {

class PropAssets {
 public:
  // Loads the asset of every prop of `level` not loaded yet; asset paths are relative to
  // `level_folder`.
  void load_for(const Level& level, const std::filesystem::path& level_folder);
  // The loaded asset at level_folder / asset, or null where it is missing, broken or was
  // never asked for.
  const assets::Asset* find(const std::filesystem::path& level_folder,
                            const std::string& asset) const;
  // Per prop of `level`, its asset's bounds, or nullopt where it is left out.
  std::vector<std::optional<sim::PropShape>> shapes(
      const Level& level, const std::filesystem::path& level_folder) const;

 private:
  // Full path -> asset; null: missing or broken (warned about once).
  std::map<std::filesystem::path, std::shared_ptr<const assets::Asset>> loaded_;
};

}  // namespace tarn::world
