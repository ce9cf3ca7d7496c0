#pragma once
// The sample levels' prop assets, built from boxes, prisms and a lumpy sphere and written
// as GLB with tinygltf's writer. Same recipe, same bytes: the committed .glb files are
// reproducible output like the levels' images.

#include <string>
#include <vector>

#include "level/level.h"

namespace tarn::levelgen {

struct GeneratedAsset {
  std::string path;   // relative to the level folder, e.g. "props/boat.glb"
  std::string bytes;  // the GLB file
};

// A jetty (deck on posts), a rock, a crate and a small motor boat. Each asset's frame: +Y up,
// the boat's bow along +X, the waterline where the level puts y = position.y (see
// add_twin_lakes_props).
std::vector<GeneratedAsset> make_sample_prop_assets();

// Places the props in Twin Lakes' lower lake: a jetty from the south shore, rocks (obstacles)
// off the east shore, a floating crate and a boat on a looping path; adds the "harbour"
// camera that looks across them. Needs the level's terrain and water mask.
void add_twin_lakes_props(Level& level);

}  // namespace tarn::levelgen
