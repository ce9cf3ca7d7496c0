// glTF loading: the real files in tests/data load with the triangle counts and bounds their
// own JSON declares (read here with nlohmann, independently of the loader), and malformed or
// truncated files are refused with a one-line error, never a crash.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "assets/gltf_asset.h"
#include "level_fixture.h"

namespace fs = std::filesystem;
using nlohmann::json;
using tarn::assets::Asset;
using tarn::assets::load_gltf_asset;
using tarn::assets::load_gltf_asset_from_memory;

namespace {

// Real files nobody here wrote, kept in the repository (see tests/data/README.md).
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

// Replaces the triangle's buffer with its 36 bytes of positions followed by `extra`.
void set_buffer_after_positions(json& gltf, const std::vector<uint8_t>& extra) {
  std::vector<uint8_t> bytes(36 + extra.size());
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 0, -1};
  std::memcpy(bytes.data(), positions, sizeof positions);
  std::memcpy(bytes.data() + 36, extra.data(), extra.size());
  gltf["buffers"][0] = {{"byteLength", bytes.size()},
                        {"uri", "data:application/octet-stream;base64," + base64(bytes)}};
}

// Gives the triangle indices: `data` as 3 SCALARs of `component_type` after the positions.
void add_indices(json& gltf, int component_type, const std::vector<uint8_t>& data) {
  set_buffer_after_positions(gltf, data);
  gltf["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", data.size()}});
  gltf["accessors"].push_back(
      {{"bufferView", 1}, {"componentType", component_type}, {"count", 3}, {"type", "SCALAR"}});
  gltf["meshes"][0]["primitives"][0]["indices"] = 1;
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
  EXPECT_NE(refusal(result).find("nodes[1].mesh: meshes[7] does not exist"), std::string::npos)
      << refusal(result);
}

TEST(GltfAsset, AccessorPastItsBufferViewIsRefused) {
  json gltf = json::parse(transformed_triangle_gltf(""));
  gltf["accessors"][0]["count"] = 4;
  const auto result = load_text(gltf.dump());
  EXPECT_NE(refusal(result).find("run past"), std::string::npos) << refusal(result);
}

TEST(GltfAsset, OutOfRangeIndexIsRefused) {
  json gltf = json::parse(transformed_triangle_gltf(""));
  add_indices(gltf, 5121, {0, 1, 5});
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

// ---------------------------------------------------------------------------------------
// Hostile input (issue 14): each case once crashed, hung, took gigabytes, read outside the
// asset's folder or accepted a value outside the glTF 2.0 spec.

namespace {

using tarn::assets::kMaxAssetReadBytes;
using tarn::assets::kMaxGeometryVertices;
using tarn::assets::kMaxJsonDepth;
using tarn::assets::kMaxTextureSide;
using tarn::testing::ScratchDir;
using tarn::testing::write_text;

// The triangle of transformed_triangle_gltf with its 36 bytes in an external file `uri`.
json external_buffer_gltf(const std::string& uri) {
  json gltf = json::parse(transformed_triangle_gltf(""));
  gltf["buffers"][0]["uri"] = uri;
  return gltf;
}

void write_triangle_bin(const fs::path& path) {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 0, -1};
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(positions), sizeof positions);
}

// A GLB holding `json_text` as its JSON chunk and no BIN chunk.
std::vector<uint8_t> glb_of(std::string json_text) {
  while (json_text.size() % 4 != 0)
    json_text += ' ';
  std::vector<uint8_t> bytes(20 + json_text.size());
  set_u32(bytes, 0, 0x46546C67);
  set_u32(bytes, 4, 2);
  set_u32(bytes, 8, static_cast<uint32_t>(bytes.size()));
  set_u32(bytes, 12, static_cast<uint32_t>(json_text.size()));
  set_u32(bytes, 16, 0x4E4F534A);
  std::memcpy(bytes.data() + 20, json_text.data(), json_text.size());
  return bytes;
}

// Loads `path` on another thread and gives up after `seconds`: a loader that blocks on a
// FIFO fails the test instead of hanging it. `unblock` then releases the stuck thread.
std::string refusal_within(const fs::path& path, int seconds,
                           const std::function<void()>& unblock) {
  auto future = std::async(std::launch::async, [path] { return refusal(load_gltf_asset(path)); });
  if (future.wait_for(std::chrono::seconds(seconds)) != std::future_status::ready) {
    unblock();
    future.wait();
    return "(hung)";
  }
  return future.get();
}

// Opening the write end of a FIFO and closing it gives a blocked reader end-of-file.
void release_fifo_reader(const fs::path& fifo) {
  for (int tries = 0; tries < 100; ++tries) {
    const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) {
      ::close(fd);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// A PNG signature and IHDR chunk for a `width` x `height` RGB image with no pixel data: its
// header is all the loader may look at before it decides the size is too large.
std::vector<uint8_t> png_header_only(uint32_t width, uint32_t height) {
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n',
                              0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  for (uint32_t v : {width, height}) {
    for (int shift = 24; shift >= 0; shift -= 8)
      png.push_back(static_cast<uint8_t>(v >> shift));
  }
  png.insert(png.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, no filter, no interlace
  png.insert(png.end(), {0, 0, 0, 0});     // CRC (not checked by decoders' headers)
  png.insert(png.end(), {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82});
  return png;
}

// The triangle with a material whose base colour texture is `image` (an image object).
json textured_triangle_gltf(const json& image) {
  json gltf = json::parse(transformed_triangle_gltf(""));
  gltf["images"] = {image};
  gltf["textures"] = {{{"source", 0}}};
  gltf["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  gltf["meshes"][0]["primitives"][0]["material"] = 0;
  return gltf;
}

std::string data_uri(const std::string& mime, const std::vector<uint8_t>& bytes) {
  return "data:" + mime + ";base64," + base64(bytes);
}

}  // namespace

TEST(GltfAssetHostile, NodeChainOf100000NodesLoadsWithoutRecursion) {
  // Each node the only child of the one before, the last holding the mesh: a recursive walk
  // overflowed the stack.
  json gltf = json::parse(transformed_triangle_gltf(""));
  constexpr int kNodes = 100000;
  json nodes = json::array();
  for (int n = 0; n < kNodes; ++n) {
    json node = n + 1 < kNodes ? json{{"children", {n + 1}}} : json{{"mesh", 0}};
    nodes.push_back(std::move(node));
  }
  gltf["nodes"] = std::move(nodes);
  const auto asset = load_text(gltf.dump());
  ASSERT_TRUE(asset.ok()) << asset.error().message();
  EXPECT_EQ(asset->triangle_count(), 1u);
}

TEST(GltfAssetHostile, NodeWithTwoParentsIsRefused) {
  // The spec's node hierarchy is a set of disjoint trees; a shared child would be drawn twice
  // (and a file could multiply its meshes that way).
  json gltf = json::parse(transformed_triangle_gltf(""));
  gltf["nodes"].push_back({{"children", {1}}});
  gltf["scenes"][0]["nodes"] = {0, 2};
  const std::string message = refusal(load_text(gltf.dump()));
  EXPECT_NE(message.find("nodes[1]: is a child of both nodes[0] and nodes[2]"), std::string::npos)
      << message;
}

TEST(GltfAssetHostile, ExtrasNested20000DeepAreRefusedBeforeParsing) {
  json gltf = json::parse(transformed_triangle_gltf(""));
  gltf["extras"] = "DEEP";
  std::string text = gltf.dump();
  const std::string deep = std::string(20000, '[') + std::string(20000, ']');
  text.replace(text.find("\"DEEP\""), 6, deep);
  const std::string message = refusal(load_text(text));
  EXPECT_NE(message.find("nests deeper than " + std::to_string(kMaxJsonDepth)), std::string::npos)
      << message;
  // The same in a GLB's JSON chunk.
  const std::vector<uint8_t> glb = glb_of(text);
  const std::string glb_message = refusal(load_gltf_asset_from_memory(glb, kData, "deep.glb"));
  EXPECT_NE(glb_message.find("nests deeper than"), std::string::npos) << glb_message;
  // Nesting within the limit is fine.
  gltf["extras"] =
      json::parse(std::string(kMaxJsonDepth - 2, '[') + std::string(kMaxJsonDepth - 2, ']'));
  EXPECT_TRUE(load_text(gltf.dump()).ok()) << refusal(load_text(gltf.dump()));
}

TEST(GltfAssetHostile, FifoAsBufferOrImageOrAssetIsRefusedWithoutBlocking) {
  ScratchDir dir;
  const fs::path fifo = dir / "pipe.bin";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  write_text(dir / "buffer.gltf", external_buffer_gltf("pipe.bin").dump());
  std::string message = refusal_within(dir / "buffer.gltf", 10, [&] { release_fifo_reader(fifo); });
  EXPECT_NE(message.find("buffers[0].uri \"pipe.bin\": is a FIFO"), std::string::npos) << message;

  write_text(dir / "image.gltf", textured_triangle_gltf({{"uri", "pipe.bin"}}).dump());
  message = refusal_within(dir / "image.gltf", 10, [&] { release_fifo_reader(fifo); });
  EXPECT_NE(message.find("images[0].uri \"pipe.bin\": is a FIFO"), std::string::npos) << message;

  const fs::path fifo_asset = dir / "pipe.glb";
  ASSERT_EQ(::mkfifo(fifo_asset.c_str(), 0600), 0);
  message = refusal_within(fifo_asset, 10, [&] { release_fifo_reader(fifo_asset); });
  EXPECT_EQ(message, fifo_asset.string() + ": is a FIFO (named pipe), not a file");
}

TEST(GltfAssetHostile, FolderAsBufferOrAssetSaysItIsAFolder) {
  ScratchDir dir;
  fs::create_directory(dir / "sub.bin");
  write_text(dir / "a.gltf", external_buffer_gltf("sub.bin").dump());
  const std::string message = refusal(load_gltf_asset(dir / "a.gltf"));
  EXPECT_NE(message.find("buffers[0].uri \"sub.bin\": is a folder, not a file"), std::string::npos)
      << message;
  EXPECT_EQ(refusal(load_gltf_asset(dir / "sub.bin")),
            (dir / "sub.bin").string() + ": is a folder, not a file");
}

TEST(GltfAssetHostile, UrisLeadingOutsideTheAssetFolderAreRefused) {
  // Every one of these names a real file (outside.bin beside the asset's folder, or an
  // absolute path to it), so only the containment rule stops the read.
  ScratchDir dir;
  fs::create_directories(dir / "level" / "props" / "sub");
  write_triangle_bin(dir / "outside.bin");
  write_triangle_bin(dir / "level" / "props" / "inside.bin");
  const fs::path asset = dir / "level" / "props" / "a.gltf";
  const std::string dotdot = "contains \"..\", which leads outside the asset's folder";
  const std::vector<std::pair<std::string, std::string>> uris = {
      {"../../outside.bin", dotdot},
      {"%2e%2e/%2E%2E/outside.bin", dotdot},
      {"..%2F..%2Foutside.bin", dotdot},
      {"sub/../../../outside.bin", dotdot},
      {(dir / "outside.bin").string(), "is an absolute path"},
      {"%2F" + (dir / "outside.bin").string().substr(1), "is an absolute path"},
      {"file://" + (dir / "outside.bin").string(), "has a URI scheme"},
  };
  for (const auto& [uri, reason] : uris) {
    write_text(asset, external_buffer_gltf(uri).dump());
    const std::string message = refusal(load_gltf_asset(asset));
    EXPECT_NE(message.find("buffers[0].uri \"" + uri + "\": " + reason), std::string::npos)
        << uri << ": " << message;
    // From memory with no folder given, the current directory is the asset's folder.
    const std::string text = external_buffer_gltf(uri).dump();
    const std::vector<uint8_t> bytes(text.begin(), text.end());
    EXPECT_NE(refusal(load_gltf_asset_from_memory(bytes, "", "memory.gltf")).find(reason),
              std::string::npos)
        << uri;
  }
  write_text(asset, textured_triangle_gltf({{"uri", "../../outside.png"}}).dump());
  EXPECT_NE(refusal(load_gltf_asset(asset)).find("images[0].uri"), std::string::npos);
  // A plain relative path inside the folder still loads.
  write_text(asset, external_buffer_gltf("inside.bin").dump());
  EXPECT_TRUE(load_gltf_asset(asset).ok()) << refusal(load_gltf_asset(asset));
  write_text(asset, external_buffer_gltf("sub/./../inside.bin").dump());
  EXPECT_NE(refusal(load_gltf_asset(asset)).find("\"..\""), std::string::npos);
}

TEST(GltfAssetHostile, UriTextIsEscapedInTheError) {
  // A newline or an ANSI escape from the file must neither split the error line nor reach
  // the terminal raw.
  ScratchDir dir;
  write_text(dir / "a.gltf", external_buffer_gltf("../a\nb\x1b[31m.bin").dump());
  const std::string message = refusal(load_gltf_asset(dir / "a.gltf"));
  EXPECT_NE(message.find("buffers[0].uri \"../a\\x0Ab\\x1B[31m.bin\": contains"), std::string::npos)
      << message;
  EXPECT_EQ(message.find_first_of("\n\x1b"), std::string::npos);
  // tinygltf's own messages echo a data: URI whole; they are cut short.
  json gltf = json::parse(transformed_triangle_gltf(""));
  gltf["buffers"][0]["uri"] = "data:application/octet-stream;base64," + std::string(5000, '*');
  const std::string cut = refusal(load_text(gltf.dump()));
  EXPECT_LT(cut.size(), 400u) << cut;
}

TEST(GltfAssetHostile, SymbolicLinksAreNotFollowed) {
  ScratchDir dir;
  fs::create_directories(dir / "level" / "props");
  fs::create_directories(dir / "elsewhere");
  write_triangle_bin(dir / "elsewhere" / "t.bin");
  const fs::path props = dir / "level" / "props";
  // A buffer that is a link, and one in a linked sub-folder.
  fs::create_symlink(dir / "elsewhere" / "t.bin", props / "link.bin");
  fs::create_directory_symlink(dir / "elsewhere", props / "linked");
  write_text(props / "a.gltf", external_buffer_gltf("link.bin").dump());
  std::string message = refusal(load_gltf_asset(props / "a.gltf"));
  EXPECT_NE(message.find("buffers[0].uri \"link.bin\": is a symbolic link"), std::string::npos)
      << message;
  write_text(props / "b.gltf", external_buffer_gltf("linked/t.bin").dump());
  message = refusal(load_gltf_asset(props / "b.gltf"));
  EXPECT_NE(message.find("\"linked\" is a symbolic link"), std::string::npos) << message;
  // The asset file itself as a link.
  fs::copy_file(kData / "gltf" / "box01.glb", dir / "elsewhere" / "box.glb");
  fs::create_symlink(dir / "elsewhere" / "box.glb", props / "box.glb");
  EXPECT_EQ(refusal(load_gltf_asset(props / "box.glb")),
            (props / "box.glb").string() + ": is a symbolic link (not followed)");
  // With the level folder as the root, an asset under a linked sub-folder is refused too.
  fs::create_directory_symlink(dir / "elsewhere", dir / "level" / "more");
  message = refusal(load_gltf_asset(dir / "level" / "more" / "box.glb", dir / "level"));
  EXPECT_NE(message.find("\"more\" is a symbolic link"), std::string::npos) << message;
  EXPECT_FALSE(load_gltf_asset(props / "box.glb", dir / "level").ok());
  fs::copy_file(kData / "gltf" / "box01.glb", props / "real.glb");
  EXPECT_TRUE(load_gltf_asset(props / "real.glb", dir / "level").ok());
  message = refusal(load_gltf_asset(dir / "elsewhere" / "box.glb", dir / "level"));
  EXPECT_NE(message.find("outside"), std::string::npos) << message;
}

TEST(GltfAssetHostile, AccessorWithoutBufferViewCannotAllocateGigabytes) {
  // No bufferView means zeros (spec); 99,999,999 of them took 5.6 GB.
  json gltf = json::parse(transformed_triangle_gltf(""));
  gltf["accessors"][0].erase("bufferView");
  gltf["accessors"][0]["count"] = 99999999;
  std::string message = refusal(load_text(gltf.dump()));
  EXPECT_NE(message.find("accessors[0]"), std::string::npos) << message;
  EXPECT_NE(message.find(std::to_string(kMaxGeometryVertices) + " vertices"), std::string::npos)
      << message;
  // Just past the budget is refused as well (the old cap, 2^28 elements, let this through).
  gltf["accessors"][0]["count"] = kMaxGeometryVertices + 3;
  message = refusal(load_text(gltf.dump()));
  EXPECT_NE(message.find(std::to_string(kMaxGeometryVertices) + " vertices"), std::string::npos)
      << message;
}

TEST(GltfAssetHostile, MeshPlacedByManyNodesCountsAgainstTheBudget) {
  // The 3-vertex triangle read once and placed by 8 nodes, under a budget of 10 vertices:
  // the second node's copy (3 + 3 + 3 = 9) fits, the third's does not.
  json gltf = json::parse(transformed_triangle_gltf(""));
  json nodes = json::array();
  json roots = json::array();
  for (int n = 0; n < 8; ++n) {
    nodes.push_back({{"mesh", 0}});
    roots.push_back(n);
  }
  gltf["nodes"] = nodes;
  gltf["scenes"][0]["nodes"] = roots;
  const std::string text = gltf.dump();
  const std::vector<uint8_t> bytes(text.begin(), text.end());
  tarn::assets::AssetLimits limits;
  limits.geometry_vertices = 10;
  const std::string message =
      refusal(load_gltf_asset_from_memory(bytes, kData, "memory.gltf", limits));
  EXPECT_NE(message.find("nodes[2]: placing meshes[0]: 3 vertices would take the asset past its "
                         "limit of 10 vertices"),
            std::string::npos)
      << message;
  limits.geometry_vertices = 3 + 8 * 3;
  EXPECT_TRUE(load_gltf_asset_from_memory(bytes, kData, "memory.gltf", limits).ok());
}

TEST(GltfAssetHostile, OversizedTexturesAreRefusedFromTheirHeader) {
  // The PNGs hold a header and no pixels: the size is refused before any decoding starts.
  const auto refused_with = [](const std::vector<uint8_t>& png) {
    return refusal(load_text(textured_triangle_gltf({{"uri", data_uri("image/png", png)}}).dump()));
  };
  std::string message = refused_with(png_header_only(16000, 16000));
  EXPECT_NE(message.find("images[0]: 16000x16000 pixels, more than " +
                         std::to_string(kMaxTextureSide) + " per side"),
            std::string::npos)
      << message;
  message = refused_with(png_header_only(kMaxTextureSide + 1, 4));
  EXPECT_NE(message.find("per side"), std::string::npos) << message;
  // Two real 2x2 images under a budget of 6 pixels: the first fits, the second does not.
  const std::vector<uint8_t> png = read_bytes(kData / "gltf-extra" / "2x2 image has spaces.png");
  json gltf = textured_triangle_gltf({{"uri", data_uri("image/png", png)}});
  gltf["images"].push_back({{"uri", data_uri("image/png", png)}});
  const std::string text = gltf.dump();
  const std::vector<uint8_t> bytes(text.begin(), text.end());
  tarn::assets::AssetLimits limits;
  limits.texture_pixels = 6;
  message = refusal(load_gltf_asset_from_memory(bytes, kData, "memory.gltf", limits));
  EXPECT_NE(message.find("images[1]: 2x2 pixels would take the asset's textures past 6 pixels"),
            std::string::npos)
      << message;
  limits.texture_pixels = 8;
  EXPECT_TRUE(load_gltf_asset_from_memory(bytes, kData, "memory.gltf", limits).ok());
  limits.texture_side = 1;
  message = refusal(load_gltf_asset_from_memory(bytes, kData, "memory.gltf", limits));
  EXPECT_NE(message.find("images[0]: 2x2 pixels, more than 1 per side"), std::string::npos)
      << message;
}

TEST(GltfAssetHostile, FilesPastTheSizeLimitsAreRefusedBeforeReading) {
  // Sparse files: their size is all the loader may look at; nothing needs writing. A .gltf's
  // data: URIs live in its text, so one holding a 400 MB data: URI is refused by its size.
  ScratchDir dir;
  const fs::path big = dir / "big.gltf";
  { std::ofstream(big).put(' '); }
  fs::resize_file(big, 400'000'000);
  std::string message = refusal(load_gltf_asset(big));
  EXPECT_EQ(message, big.string() + ": is larger than the " +
                         std::to_string(kMaxAssetReadBytes >> 20) + " MiB an asset may read");
  // An external buffer past what is left of the budget.
  write_text(dir / "a.gltf", external_buffer_gltf("huge.bin").dump());
  { std::ofstream(dir / "huge.bin").put(' '); }
  fs::resize_file(dir / "huge.bin", kMaxAssetReadBytes);
  message = refusal(load_gltf_asset(dir / "a.gltf"));
  EXPECT_NE(message.find("buffers[0].uri \"huge.bin\": would take the asset past the 256 MiB"),
            std::string::npos)
      << message;
  // JSON text past its own limit (lowered here), in a .gltf and in a GLB's JSON chunk.
  tarn::assets::AssetLimits limits;
  limits.json_bytes = 100;
  const std::string text = transformed_triangle_gltf("");
  const std::vector<uint8_t> bytes(text.begin(), text.end());
  const std::string expected = "its JSON is larger than the 100 bytes a glTF's JSON may be";
  EXPECT_NE(refusal(load_gltf_asset_from_memory(bytes, kData, "a.gltf", limits)).find(expected),
            std::string::npos);
  EXPECT_NE(
      refusal(load_gltf_asset_from_memory(glb_of(text), kData, "a.glb", limits)).find(expected),
      std::string::npos);
  limits.json_bytes = text.size() + 3;  // the GLB pads its chunk to 4 bytes
  EXPECT_TRUE(load_gltf_asset_from_memory(bytes, kData, "a.gltf", limits).ok());
  EXPECT_TRUE(load_gltf_asset_from_memory(glb_of(text), kData, "a.glb", limits).ok());
}

// Strict glTF: each value outside the spec's range is refused, naming its field.
struct SpecCase {
  std::string name;
  std::function<void(json&)> edit;
  std::string expected;  // in the message
};

TEST(GltfAssetStrict, OutOfSpecValuesAreRefusedNamingTheField) {
  // A sparse accessor (3 substitutions) over the positions, its indices as unsigned bytes.
  const auto with_sparse = [](json& g, std::vector<uint8_t> indices, int component_type) {
    // 4 bytes of indices (3 used), then 3 new positions.
    std::vector<uint8_t> extra(4 + 36, 0);
    std::memcpy(extra.data(), indices.data(), std::min<size_t>(indices.size(), 4));
    set_buffer_after_positions(g, extra);
    g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 4}});
    g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 40}, {"byteLength", 36}});
    g["accessors"].push_back({{"componentType", 5126},
                              {"count", 3},
                              {"type", "VEC3"},
                              {"sparse",
                               {{"count", 3},
                                {"indices", {{"bufferView", 1}, {"componentType", component_type}}},
                                {"values", {{"bufferView", 2}}}}}});
  };
  const std::vector<SpecCase> cases = {
      {"byteStride -12", [](json& g) { g["bufferViews"][0]["byteStride"] = -12; },
       "bufferViews[0].byteStride: -12 is outside 4..252"},
      {"byteStride 2", [](json& g) { g["bufferViews"][0]["byteStride"] = 2; },
       "bufferViews[0].byteStride: 2 is outside 4..252"},
      {"byteStride 14", [](json& g) { g["bufferViews"][0]["byteStride"] = 14; },
       "bufferViews[0].byteStride: 14 is not a multiple of 4"},
      {"byteStride 256", [](json& g) { g["bufferViews"][0]["byteStride"] = 256; },
       "bufferViews[0].byteStride: 256 is outside 4..252"},
      {"byteStride 12.5", [](json& g) { g["bufferViews"][0]["byteStride"] = 12.5; },
       "bufferViews[0].byteStride: must be an integer"},
      {"bufferView byteOffset -4", [](json& g) { g["bufferViews"][0]["byteOffset"] = -4; },
       "bufferViews[0].byteOffset: -4 is below 0"},
      {"bufferView byteLength 0", [](json& g) { g["bufferViews"][0]["byteLength"] = 0; },
       "bufferViews[0].byteLength: 0 is below 1"},
      {"buffer byteLength 0", [](json& g) { g["buffers"][0]["byteLength"] = 0; },
       "buffers[0].byteLength: 0 is below 1"},
      {"componentType INT", [](json& g) { g["accessors"][0]["componentType"] = 5124; },
       "accessors[0].componentType: 5124 is not a glTF 2.0 component type"},
      {"componentType DOUBLE", [](json& g) { g["accessors"][0]["componentType"] = 5130; },
       "accessors[0].componentType: 5130 is not a glTF 2.0 component type"},
      {"componentType 5127", [](json& g) { g["accessors"][0]["componentType"] = 5127; },
       "accessors[0].componentType: 5127"},
      {"POSITION as bytes", [](json& g) { g["accessors"][0]["componentType"] = 5121; },
       "meshes[0].primitives[0].attributes.POSITION: accessors[0] is UNSIGNED_BYTE VEC3, "
       "POSITION must be FLOAT VEC3"},
      {"POSITION as VEC4",
       [](json& g) {
         g["accessors"][0]["type"] = "VEC4";
         g["accessors"][0]["min"] = {0, 0, -1, 0};
         g["accessors"][0]["max"] = {1, 0, 0, 0};
         g["accessors"][0]["count"] = 2;
       },
       "POSITION must be FLOAT VEC3"},
      {"accessor type VEC5", [](json& g) { g["accessors"][0]["type"] = "VEC5"; },
       "accessors[0].type: \"VEC5\" is not a glTF 2.0 accessor type"},
      {"count 0", [](json& g) { g["accessors"][0]["count"] = 0; },
       "accessors[0].count: 0 is below 1"},
      {"count -3", [](json& g) { g["accessors"][0]["count"] = -3; },
       "accessors[0].count: -3 is below 1"},
      {"accessor byteOffset misaligned",
       [](json& g) {
         g["accessors"][0]["byteOffset"] = 2;
         g["bufferViews"][0]["byteLength"] = 36;
       },
       "accessors[0].byteOffset: 2 is not a multiple of the component size (4 bytes)"},
      {"bufferView offset misaligned for the accessor",
       [](json& g) {
         g["buffers"][0]["byteLength"] = 36;
         g["bufferViews"][0]["byteOffset"] = 2;
         g["bufferViews"][0]["byteLength"] = 34;
       },
       "accessors[0]: starts at byte 2 of its buffer, not a multiple of the component size"},
      {"byteOffset without bufferView",
       [](json& g) {
         g["accessors"][0].erase("bufferView");
         g["accessors"][0]["byteOffset"] = 4;
       },
       "accessors[0].byteOffset: must not be given without a bufferView"},
      {"normalized float", [](json& g) { g["accessors"][0]["normalized"] = true; },
       "accessors[0].normalized: a FLOAT accessor cannot be normalized"},
      {"POSITION without min/max",
       [](json& g) {
         g["accessors"][0].erase("min");
         g["accessors"][0].erase("max");
       },
       "accessors[0]: a POSITION accessor needs min and max"},
      {"min of 2 numbers",
       [](json& g) {
         g["accessors"][0]["min"] = {0, 0};
       },
       "accessors[0].min: needs 3 numbers (VEC3)"},
      {"positions outside max",
       [](json& g) {
         g["accessors"][0]["max"] = {0.5, 0, 0};
       },
       "POSITION: element 1 (1, 0, 0) lies outside accessors[0].min/max"},
      {"indices as FLOAT", [&](json& g) { add_indices(g, 5126, std::vector<uint8_t>(12, 0)); },
       "meshes[0].primitives[0].indices: accessors[1] is FLOAT SCALAR, indices must be "
       "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT SCALAR"},
      {"indices as SHORT", [&](json& g) { add_indices(g, 5122, std::vector<uint8_t>(6, 0)); },
       "indices must be UNSIGNED_BYTE"},
      {"index 255 (primitive restart)",
       [&](json& g) {
         add_indices(g, 5121, {0, 1, 255});
       },
       "index 255 at 2 is the primitive restart value"},
      {"mode 7", [](json& g) { g["meshes"][0]["primitives"][0]["mode"] = 7; },
       "meshes[0].primitives[0].mode: 7 is outside 0..6"},
      {"no primitives", [](json& g) { g["meshes"][0]["primitives"] = json::array(); },
       "meshes[0].primitives: needs at least one primitive"},
      {"sparse indices not increasing",
       [&](json& g) {
         with_sparse(g, {0, 2, 1, 0}, 5121);
       },
       "accessors[1].sparse.indices: index 1 at 2 is not above the one before it (2)"},
      {"sparse index out of range",
       [&](json& g) {
         with_sparse(g, {0, 1, 3, 0}, 5121);
       },
       "accessors[1].sparse.indices: index 3 at 2 is not below the accessor's count (3)"},
      {"sparse indices as FLOAT",
       [&](json& g) {
         with_sparse(g, {0, 1, 2, 0}, 5126);
       },
       "accessors[1].sparse.indices.componentType: 5126 is not UNSIGNED_BYTE, UNSIGNED_SHORT or "
       "UNSIGNED_INT"},
      {"sparse count past the accessor's",
       [&](json& g) {
         with_sparse(g, {0, 1, 2, 0}, 5121);
         g["accessors"][1]["sparse"]["count"] = 4;
       },
       "accessors[1].sparse.count: 4 is more than the accessor's count (3)"},
      {"texture.source out of range",
       [](json& g) {
         g["images"] = {{{"uri", "data:image/png;base64,AAAA"}}};
         g["textures"] = {{{"source", 3}}};
       },
       "textures[0].source: images[3] does not exist (the file has 1)"},
      {"image bufferView without mimeType",
       [](json& g) {
         g["images"] = {{{"bufferView", 0}}};
       },
       "images[0].mimeType: needed with a bufferView"},
      {"image mimeType gif",
       [](json& g) {
         g["images"] = {{{"bufferView", 0}, {"mimeType", "image/gif"}}};
       },
       "images[0].mimeType: \"image/gif\" is neither image/png nor image/jpeg"},
      {"image with uri and bufferView",
       [](json& g) {
         g["images"] = {{{"bufferView", 0}, {"mimeType", "image/png"}, {"uri", "a.png"}}};
       },
       "images[0]: needs exactly one of uri and bufferView"},
      {"image bufferView past its buffer",
       [](json& g) {
         g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 30}, {"byteLength", 60}});
         g["images"] = {{{"bufferView", 1}, {"mimeType", "image/png"}}};
       },
       "bufferViews[1]: bytes 30+60 lie outside buffers[0] (36 bytes)"},
      {"baseColorFactor above 1",
       [](json& g) {
         g["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 2, 1, 1}}}}}};
       },
       "materials[0].pbrMetallicRoughness.baseColorFactor: 2 is outside 0..1"},
      {"rotation outside -1..1",
       [](json& g) {
         g["nodes"][1]["rotation"] = {0, 0, 0, 2};
       },
       "nodes[1].rotation: 2 is outside -1..1"},
      {"matrix and TRS",
       [](json& g) { g["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; },
       "nodes[0]: has both matrix and translation/rotation/scale"},
      {"child listed twice",
       [](json& g) {
         g["nodes"][0]["children"] = {1, 1};
       },
       "nodes[0].children: nodes[1] is listed twice"},
      {"scene root listed twice",
       [](json& g) {
         g["scenes"][0]["nodes"] = {0, 0};
       },
       "scenes[0].nodes: nodes[0] is listed twice"},
      {"scene root with a parent",
       [](json& g) {
         g["scenes"][0]["nodes"] = {0, 1};
       },
       "scenes[0].nodes: nodes[1] is a child of nodes[0], not a root"},
      {"scene index", [](json& g) { g["scene"] = 4; },
       "scene: scenes[4] does not exist (the file has 1)"},
  };
  for (const SpecCase& c : cases) {
    json gltf = json::parse(transformed_triangle_gltf(""));
    c.edit(gltf);
    const std::string message = refusal(load_text(gltf.dump()));
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << c.name << "\n  expected: " << c.expected << "\n  got:      " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << c.name;
  }
}

TEST(GltfAssetStrict, InSpecValuesStillLoad) {
  const std::vector<std::pair<std::string, std::function<void(json&)>>> cases = {
      {"byteStride 12", [](json& g) { g["bufferViews"][0]["byteStride"] = 12; }},
      {"explicit scene 0 and mode 4",
       [](json& g) {
         g["scene"] = 0;
         g["meshes"][0]["primitives"][0]["mode"] = 4;
       }},
      {"a unit rotation",
       [](json& g) {
         g["nodes"][1]["rotation"] = {0, 0.7071068, 0, 0.7071068};
       }},
  };
  for (const auto& [name, edit] : cases) {
    json gltf = json::parse(transformed_triangle_gltf(""));
    edit(gltf);
    EXPECT_TRUE(load_text(gltf.dump()).ok()) << name << ": " << refusal(load_text(gltf.dump()));
  }
}
