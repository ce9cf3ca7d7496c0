#pragma once
// A glTF 2.0 asset (.gltf with external or embedded buffers, or .glb) flattened into plain
// triangle lists in the asset's own frame: the default scene's node hierarchy is walked and
// every node's world transform baked into its meshes' positions and normals. Pure data, no
// GL; the prop renderer uploads it, the prop simulation takes its bounds.
//
// Loading validates everything it reads (GLB chunks, buffer and buffer-view ranges, accessor
// strides and counts, index ranges, node references and cycles, material and texture
// references) so a malformed file gives an Error naming the file and the reason, never a
// crash or a read out of bounds. Values outside the glTF 2.0 spec's ranges in the fields the
// loader uses are refused, not reinterpreted, with the error naming the field. Files are read
// only from inside the asset's folder, only when they are regular files, never through a
// symbolic link, and within the limits below.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"

namespace tarn::assets {

// What one asset may take, checked before anything is allocated for it; together they bound
// the loader's peak memory (docs/level-format.md, "Prop assets: limits", has the numbers).
// The JSON text: a .gltf file, or a GLB's JSON chunk (its data: URIs included).
inline constexpr size_t kMaxAssetJsonBytes = size_t{64} << 20;
// Every file read for one asset together: the .gltf/.glb and its external buffers and images.
inline constexpr size_t kMaxAssetReadBytes = size_t{256} << 20;
// Arrays and objects nested in the JSON text (tinygltf's parse recurses per level).
inline constexpr int kMaxJsonDepth = 64;
// A texture's width and height (as for level images), and all of an asset's textures' pixels.
inline constexpr int kMaxTextureSide = 8192;
inline constexpr size_t kMaxTexturePixels = size_t{64} << 20;  // one 8192 x 8192 texture
// Vertices and triangle-list indices over every mesh read and every node instance of a mesh.
inline constexpr size_t kMaxGeometryVertices = size_t{8} << 20;
inline constexpr size_t kMaxGeometryIndices = size_t{24} << 20;

// The limits one load applies; the defaults are the constants above (tests lower them).
struct AssetLimits {
  size_t json_bytes = kMaxAssetJsonBytes;
  size_t read_bytes = kMaxAssetReadBytes;
  int json_depth = kMaxJsonDepth;
  int texture_side = kMaxTextureSide;
  size_t texture_pixels = kMaxTexturePixels;
  size_t geometry_vertices = kMaxGeometryVertices;
  size_t geometry_indices = kMaxGeometryIndices;
};

// A decoded texture: 8-bit RGBA, row 0 first as stored in the image file (glTF's UV (0, 0)
// is the image's top-left corner).
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba8;  // width * height * 4 bytes
};

struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};  // linear RGBA, multiplies the texture
  int base_color_texture = -1;        // index into Asset::textures, -1 = none
  bool double_sided = false;
};

// One glTF primitive, as indexed triangles in the asset frame (counter-clockwise front faces).
struct MeshPart {
  std::vector<glm::vec3> positions_m;
  std::vector<glm::vec3> normals;  // unit length; generated from the faces when the file has none
  std::vector<glm::vec2> uv0;      // empty when the primitive has no TEXCOORD_0
  std::vector<uint32_t> indices;   // 3 per triangle
  int material = -1;               // index into Asset::materials, -1 = the default material
  bool normals_generated = false;
};

struct Asset {
  std::vector<MeshPart> parts;
  std::vector<Material> materials;
  std::vector<TextureImage> textures;
  glm::vec3 bounds_min_m{0.0f};  // over every part's positions; both 0 for an empty asset
  glm::vec3 bounds_max_m{0.0f};

  size_t triangle_count() const;
  size_t vertex_count() const;
};

// Loads a .gltf or .glb (told apart by content: a GLB starts with the magic "glTF").
// Errors carry `path` as given, as the file, and one line of reason.
// `root` is the folder nothing may be read outside of (a level folder): `path` must lie in it
// and no folder between them may be a symbolic link. Empty: the asset's own folder. Buffers
// and images are always read from the asset's folder or below it.
Result<Asset> load_gltf_asset(const std::filesystem::path& path,
                              const std::filesystem::path& root = {},
                              const AssetLimits& limits = {});

// The same from bytes already in memory; `base_dir` resolves a .gltf's external files (and is
// the folder they must lie in) and `shown_name` is the file named in errors.
Result<Asset> load_gltf_asset_from_memory(std::span<const uint8_t> bytes,
                                          const std::filesystem::path& base_dir,
                                          const std::string& shown_name,
                                          const AssetLimits& limits = {});

// One line for `tarn-viewer --check-asset`: triangles, vertices, parts, bounds, materials.
std::string summarize_asset(const Asset& asset);

}  // namespace tarn::assets
