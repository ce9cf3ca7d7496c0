// glTF loading: the real files in tests/data load with the triangle counts and bounds their
// own JSON declares (read here with nlohmann, independently of the loader), and malformed or
// truncated files are refused with a one-line error, never a crash.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "assets/gltf_asset.h"

namespace fs = std::filesystem;
using nlohmann::json;
using tarn::assets::Asset;
using tarn::assets::load_gltf_asset;
using tarn::assets::load_gltf_asset_from_memory;

namespace {

// Copies of ../shared/testdata (see tests/data/README.md): CI clones the repository alone.
const fs::path kData = fs::path(TARN_SOURCE_DIR) / "tests" / "data";

std::vector<uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

uint32_t u32_at(const std::vector<uint8_t>& b, size_t offset) {
  uint32_t x;
  std::memcpy(&x, b.data() + offset, 4);
  return x;
}

void set_u32(std::vector<uint8_t>& b, size_t offset, uint32_t x) {
  std::memcpy(b.data() + offset, &x, 4);
}

json json_of(const fs::path& path) {
  const std::vector<uint8_t> bytes = read_bytes(path);
  if (path.extension() == ".glb") {
    const uint32_t length = u32_at(bytes, 12);
    return json::parse(bytes.begin() + 20, bytes.begin() + 20 + length);
  }
  return json::parse(bytes.begin(), bytes.end());
}

// What the file's JSON says: triangles of every primitive reached from the default scene, and
// the union of its POSITION accessors' min/max (the test files' nodes are all identity).
struct Expected {
  size_t triangles = 0;
  float min[3] = {1e30f, 1e30f, 1e30f};
  float max[3] = {-1e30f, -1e30f, -1e30f};
};

Expected expected_from_json(const json& gltf) {
  Expected e;
  std::function<void(int)> visit = [&](int n) {
    const json& node = gltf["nodes"][n];
    if (node.contains("mesh")) {
      for (const json& prim : gltf["meshes"][node["mesh"].get<int>()]["primitives"]) {
        const json& pos = gltf["accessors"][prim["attributes"]["POSITION"].get<int>()];
        const size_t count =
            prim.contains("indices")
                ? gltf["accessors"][prim["indices"].get<int>()]["count"].get<size_t>()
                : pos["count"].get<size_t>();
        e.triangles += count / 3;
        for (int k = 0; k < 3; ++k) {
          e.min[k] = std::min(e.min[k], pos["min"][k].get<float>());
          e.max[k] = std::max(e.max[k], pos["max"][k].get<float>());
        }
      }
    }
    if (node.contains("children")) {
      for (const json& child : node["children"])
        visit(child.get<int>());
    }
  };
  const int scene = gltf.value("scene", 0);
  for (const json& root : gltf["scenes"][scene]["nodes"])
    visit(root.get<int>());
  return e;
}

void expect_matches_json(const fs::path& path) {
  SCOPED_TRACE(path.string());
  const auto asset = load_gltf_asset(path);
  ASSERT_TRUE(asset.ok()) << asset.error().message();
  const Expected e = expected_from_json(json_of(path));
  EXPECT_EQ(asset->triangle_count(), e.triangles);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(asset->bounds_min_m[k], e.min[k], 1e-6f) << "axis " << k;
    EXPECT_NEAR(asset->bounds_max_m[k], e.max[k], 1e-6f) << "axis " << k;
  }
  for (const auto& part : asset->parts) {
    EXPECT_EQ(part.normals.size(), part.positions_m.size());
    for (uint32_t i : part.indices)
      EXPECT_LT(i, part.positions_m.size());
  }
}

std::string refusal(const tarn::Result<Asset>& result) {
  return result.ok() ? std::string("(loaded)") : result.error().message();
}

}  // namespace

TEST(GltfAsset, CubeWithExternalBufferAndTexturesLoads) {
  const fs::path path = kData / "gltf" / "Cube" / "Cube.gltf";
  expect_matches_json(path);
  const auto asset = load_gltf_asset(path);
  ASSERT_TRUE(asset.ok());
  EXPECT_EQ(asset->triangle_count(), 12u);
  ASSERT_EQ(asset->materials.size(), 1u);
  EXPECT_EQ(asset->materials[0].name, "Cube");
  ASSERT_EQ(asset->materials[0].base_color_texture, 0);
  const auto& texture = asset->textures[0];
  EXPECT_GT(texture.width, 0);
  EXPECT_EQ(texture.rgba8.size(), static_cast<size_t>(texture.width) * texture.height * 4);
  EXPECT_EQ(asset->parts[0].uv0.size(), asset->parts[0].positions_m.size());
  EXPECT_FALSE(asset->parts[0].normals_generated);
}

TEST(GltfAsset, GlbWithEmbeddedBufferLoads) {
  const fs::path path = kData / "gltf" / "box01.glb";
  expect_matches_json(path);
  const auto asset = load_gltf_asset(path);
  ASSERT_TRUE(asset.ok());
  EXPECT_EQ(asset->triangle_count(), 12u);
  ASSERT_EQ(asset->materials.size(), 1u);
  EXPECT_FLOAT_EQ(asset->materials[0].base_color_factor.r, 0.5f);
  EXPECT_EQ(asset->materials[0].base_color_texture, -1);
}

TEST(GltfAsset, ImageUriWithSpacesLoads) {
  const fs::path path = kData / "gltf-extra" / "CubeImageUriSpaces.gltf";
  expect_matches_json(path);
  const auto asset = load_gltf_asset(path);
  ASSERT_TRUE(asset.ok());
  ASSERT_EQ(asset->textures.size(), 1u);
  EXPECT_EQ(asset->textures[0].width, 2);
  EXPECT_EQ(asset->textures[0].height, 2);
}

TEST(GltfAsset, NodeHierarchyAndSparseMorphTargetLoad) {
  // The sparse accessor is a morph target, which a prop does not use.
  expect_matches_json(kData / "gltf-extra" / "singleBlendshapeCube_sparse.glb");
}

TEST(GltfAsset, GlbFromIssue440LoadsItsOneTriangle) {
  // Despite its name this copy has a full 44-byte BIN chunk, so it is valid: one triangle.
  const fs::path path = kData / "gltf-extra" / "zero-sized-bin-chunk-issue-440.glb";
  expect_matches_json(path);
  const auto asset = load_gltf_asset(path);
  ASSERT_TRUE(asset.ok());
  EXPECT_EQ(asset->triangle_count(), 1u);
  EXPECT_TRUE(asset->parts[0].normals_generated);
  EXPECT_NEAR(asset->parts[0].normals[0].z, 1.0f, 1e-6f);
}

TEST(GltfAsset, ZeroSizedBinChunkIsRefused) {
  std::vector<uint8_t> bytes =
      read_bytes(kData / "gltf-extra" / "zero-sized-bin-chunk-issue-440.glb");
  const size_t bin_header = 20 + u32_at(bytes, 12);
  ASSERT_EQ(u32_at(bytes, bin_header + 4), 0x004E4942u);
  set_u32(bytes, bin_header, 0);
  bytes.resize(bin_header + 8);
  set_u32(bytes, 8, static_cast<uint32_t>(bytes.size()));
  const auto result = load_gltf_asset_from_memory(bytes, kData, "zero.glb");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().message(), "zero.glb: GLB: zero-sized BIN chunk");
}

TEST(GltfAsset, ZeroSizedJsonChunkIsRefused) {
  std::vector<uint8_t> bytes = read_bytes(kData / "gltf" / "box01.glb");
  set_u32(bytes, 12, 0);
  const auto result = load_gltf_asset_from_memory(bytes, kData, "zero.glb");
  EXPECT_NE(refusal(result).find("zero-sized JSON chunk"), std::string::npos) << refusal(result);
}

TEST(GltfAsset, BinChunkShorterThanItsBufferIsRefused) {
  // Header and chunk lengths consistent, but the BIN chunk holds fewer bytes than the
  // buffer views need.
  std::vector<uint8_t> bytes =
      read_bytes(kData / "gltf-extra" / "zero-sized-bin-chunk-issue-440.glb");
  const size_t bin_header = 20 + u32_at(bytes, 12);
  set_u32(bytes, bin_header, 8);
  bytes.resize(bin_header + 16);
  set_u32(bytes, 8, static_cast<uint32_t>(bytes.size()));
  EXPECT_FALSE(load_gltf_asset_from_memory(bytes, kData, "short.glb").ok());
}

TEST(GltfAsset, MalformedFilesAreRefused) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"integer-out-of-bounds.gltf", ""},
      {"invalid-buffer-index.gltf", ""},
      {"invalid-buffer-view-index.gltf", "bufferView"},
      {"invalid-primitive-indices.gltf", "indices"},
  };
  for (const auto& [name, reason] : cases) {
    const fs::path path = kData / "gltf-malformed" / name;
    const auto result = load_gltf_asset(path);
    ASSERT_FALSE(result.ok()) << name;
    const std::string message = result.error().message();
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << message;
  }
}

TEST(GltfAsset, MissingFileIsRefused) {
  const auto result = load_gltf_asset(kData / "nope.glb");
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message().find("no such file"), std::string::npos);
}

TEST(GltfAsset, EveryTruncationOfAGlbIsRefused) {
  const std::vector<uint8_t> bytes = read_bytes(kData / "gltf" / "box01.glb");
  ASSERT_GT(bytes.size(), 1000u);
  for (size_t length = 0; length < bytes.size(); ++length) {
    const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + length);
    const auto result = load_gltf_asset_from_memory(cut, kData, "cut.glb");
    ASSERT_FALSE(result.ok()) << "length " << length;
    ASSERT_EQ(result.error().message().find('\n'), std::string::npos);
  }
}

TEST(GltfAsset, TruncatedGlbWithConsistentHeadersIsRefused) {
  // The lengths in the header and chunk are rewritten to match the cut, so only the
  // accessor checks stand between the loader and a read past the buffer. (box01.glb keeps
  // its buffer in a data URI; this file's buffer is the BIN chunk.)
  const std::vector<uint8_t> bytes =
      read_bytes(kData / "gltf-extra" / "singleBlendshapeCube_sparse.glb");
  const size_t bin_data = 20 + u32_at(bytes, 12) + 8;
  for (size_t length = bin_data + 1; length < bytes.size(); length += 7) {
    std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + length);
    set_u32(cut, 8, static_cast<uint32_t>(length));
    set_u32(cut, bin_data - 8, static_cast<uint32_t>(length - bin_data));
    EXPECT_FALSE(load_gltf_asset_from_memory(cut, kData, "cut.glb").ok()) << "length " << length;
  }
}

TEST(GltfAsset, CorruptedBytesNeverCrash) {
  // Flip bytes all over the file; each result may load or be refused, but must not crash
  // (the sanitizer build checks no read goes out of bounds).
  const std::vector<uint8_t> bytes = read_bytes(kData / "gltf" / "box01.glb");
  int refused = 0;
  for (size_t at = 0; at < bytes.size(); at += 3) {
    std::vector<uint8_t> bad = bytes;
    bad[at] = static_cast<uint8_t>(bad[at] ^ 0x5A);
    const auto result = load_gltf_asset_from_memory(bad, kData, "bad.glb");
    if (!result.ok()) ++refused;
  }
  EXPECT_GT(refused, 0);
}

TEST(GltfAsset, JsonTruncationsAreRefused) {
  const std::vector<uint8_t> bytes = read_bytes(kData / "gltf-extra" / "CubeImageUriSpaces.gltf");
  for (size_t length = 0; length + 1 < bytes.size(); length += 5) {
    const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + length);
    EXPECT_FALSE(load_gltf_asset_from_memory(cut, kData / "gltf-extra", "cut.gltf").ok())
        << "length " << length;
  }
}

namespace {

std::string base64(const std::vector<uint8_t>& data) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < data.size(); i += 3) {
    uint32_t n = static_cast<uint32_t>(data[i]) << 16;
    if (i + 1 < data.size()) n |= static_cast<uint32_t>(data[i + 1]) << 8;
    if (i + 2 < data.size()) n |= data[i + 2];
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < data.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < data.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

// One non-indexed triangle without normals, in a child node under a translated, scaled root.
std::string transformed_triangle_gltf(const std::string& extra_node_fields) {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 0, -1};  // counter-clockwise seen from +Y
  std::vector<uint8_t> bytes(sizeof positions);
  std::memcpy(bytes.data(), positions, sizeof positions);
  json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes",
       {{{"translation", {10, 2, 0}}, {"scale", {2, 2, 2}}, {"children", {1}}},
        json::parse("{\"mesh\": 0" + extra_node_fields + "}")}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", 3},
         {"type", "VEC3"},
         {"min", {0, 0, -1}},
         {"max", {1, 0, 0}}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}}},
      {"buffers",
       {{{"byteLength", 36}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}},
  };
  return gltf.dump();
}

tarn::Result<Asset> load_text(const std::string& text) {
  const std::vector<uint8_t> bytes(text.begin(), text.end());
  return load_gltf_asset_from_memory(bytes, kData, "memory.gltf");
}

}  // namespace

TEST(GltfAsset, NodeTransformsAreBakedAndNormalsGenerated) {
  const auto asset = load_text(transformed_triangle_gltf(""));
  ASSERT_TRUE(asset.ok()) << asset.error().message();
  ASSERT_EQ(asset->parts.size(), 1u);
  const auto& part = asset->parts[0];
  EXPECT_EQ(asset->triangle_count(), 1u);
  EXPECT_EQ(part.indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(part.positions_m[1], glm::vec3(12, 2, 0));
  EXPECT_EQ(asset->bounds_min_m, glm::vec3(10, 2, -2));
  EXPECT_EQ(asset->bounds_max_m, glm::vec3(12, 2, 0));
  EXPECT_TRUE(part.normals_generated);
  EXPECT_NEAR(part.normals[0].y, 1.0f, 1e-6f);
  EXPECT_TRUE(part.uv0.empty());
}

TEST(GltfAsset, MirroringNodeKeepsFacesOutward) {
  const auto asset = load_text(transformed_triangle_gltf(R"(, "scale": [1, -1, 1])"));
  ASSERT_TRUE(asset.ok()) << asset.error().message();
  const auto& part = asset->parts[0];
  // Mirrored in y, the triangle faces down: winding swapped, normal -Y.
  EXPECT_EQ(part.indices, (std::vector<uint32_t>{0, 2, 1}));
  EXPECT_NEAR(part.normals[0].y, -1.0f, 1e-6f);
}

TEST(GltfAsset, NodeCycleIsRefused) {
  std::string text = transformed_triangle_gltf(R"(, "children": [0])");
  const auto result = load_text(text);
  EXPECT_NE(refusal(result).find("cycle"), std::string::npos) << refusal(result);
}

TEST(GltfAsset, BadNodeMeshReferenceIsRefused) {
  json gltf = json::parse(transformed_triangle_gltf(""));
  gltf["nodes"][1]["mesh"] = 7;
  const auto result = load_text(gltf.dump());
  EXPECT_NE(refusal(result).find("mesh 7 does not exist"), std::string::npos) << refusal(result);
}

TEST(GltfAsset, AccessorPastItsBufferViewIsRefused) {
  json gltf = json::parse(transformed_triangle_gltf(""));
  gltf["accessors"][0]["count"] = 4;
  const auto result = load_text(gltf.dump());
  EXPECT_NE(refusal(result).find("run past"), std::string::npos) << refusal(result);
}

TEST(GltfAsset, OutOfRangeIndexIsRefused) {
  json gltf = json::parse(transformed_triangle_gltf(""));
  // Indices 0, 1, 5 as unsigned bytes, appended after the positions.
  std::vector<uint8_t> bytes(40, 0);
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 0, -1};
  std::memcpy(bytes.data(), positions, sizeof positions);
  bytes[36] = 0;
  bytes[37] = 1;
  bytes[38] = 5;
  gltf["buffers"][0] = {{"byteLength", 40},
                        {"uri", "data:application/octet-stream;base64," + base64(bytes)}};
  gltf["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 3}});
  gltf["accessors"].push_back(
      {{"bufferView", 1}, {"componentType", 5121}, {"count", 3}, {"type", "SCALAR"}});
  gltf["meshes"][0]["primitives"][0]["indices"] = 1;
  const auto result = load_text(gltf.dump());
  EXPECT_NE(refusal(result).find("index 5 at 2 is out of range"), std::string::npos)
      << refusal(result);
}

TEST(GltfAsset, SummaryNamesTrianglesBoundsAndMaterials) {
  const auto asset = load_gltf_asset(kData / "gltf" / "box01.glb");
  ASSERT_TRUE(asset.ok());
  EXPECT_EQ(tarn::assets::summarize_asset(*asset),
            "triangles 12, vertices 32, parts 1, bounds (-0.5, -0.5, -0.5) .. (0.5, 0.5, 0.5) m, "
            "materials 1: #0 base colour (0.5, 0.5, 0.5, 1)");
}
