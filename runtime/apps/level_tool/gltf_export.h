#pragma once
// A level as one glTF 2.0 file for game engines and DCC tools (docs/gltf-export.md): the terrain
// as a mesh simplified to an error bound in metres, each water surface as a node at its level
// over exactly its mask cells with its settings in `extras`, the props as nodes over their meshes
// (re-embedded from their own glTF assets), and each camera path as a glTF camera on a node
// driven by an animation. Built with tinygltf and written atomically (FileTransaction, as level
// saves are). GL-free: tarn-level and the editor's File > Export both call it.

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "level/level.h"

namespace tarn::level_tool {

// How a .gltf carries its binary data; a .glb always holds it in its binary chunk.
enum class GltfBuffers {
  kEmbedded,  // base64 data: URIs inside the .gltf
  kSeparate,  // a <stem>.bin beside the .gltf
};

// The default --terrain-error: a tenth of a metre, below what a player sees of ground at the
// distances a level is viewed from, and for the sample levels a tenth of the full mesh.
inline constexpr double kDefaultTerrainErrorM = 0.1;
// Vertical error bound of the simplified terrain, metres.
inline constexpr double kMinTerrainErrorM = 0.0;
inline constexpr double kMaxTerrainErrorM = 1000.0;
// Camera paths are Catmull-Rom splines; glTF animations interpolate linearly between samples,
// so each path is sampled at this rate (and at its last key).
inline constexpr double kCameraSamplesPerS = 10.0;

struct GltfExportOptions {
  double terrain_error_m = kDefaultTerrainErrorM;
  GltfBuffers buffers = GltfBuffers::kEmbedded;
};

// What an export wrote; the triangle counts are per node instance, as a loader that flattens
// the scene (tarn-viewer --check-asset) counts them.
struct GltfExportSummary {
  size_t terrain_triangles = 0;
  size_t water_triangles = 0;
  size_t prop_triangles = 0;
  size_t surfaces = 0;  // water nodes (surfaces with at least one painted cell)
  size_t props = 0;     // prop nodes
  size_t cameras = 0;
  std::vector<std::filesystem::path> files;  // written, the commit point (the .gltf/.glb) last
  std::vector<std::string> warnings;         // props left out (their asset missing or broken)
  size_t triangles() const { return terrain_triangles + water_triangles + prop_triangles; }
};

// Exports `level` (loaded from `level_folder`, where its prop assets are) to `out`, a .glb or
// .gltf path whose folder exists. A failure leaves no file behind and any old `out` as it was.
Result<GltfExportSummary> export_level_gltf(const Level& level,
                                            const std::filesystem::path& level_folder,
                                            const std::filesystem::path& out,
                                            const GltfExportOptions& options);

// One line: "OUT: triangles N (terrain N, water N, props N), surfaces N, props N, cameras N".
std::string describe(const GltfExportSummary& summary, const std::filesystem::path& out);

}  // namespace tarn::level_tool
