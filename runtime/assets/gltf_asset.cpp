#include "assets/gltf_asset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

// Debian's tinygltf is a shared library: the implementation lives in libtinygltf.so, so
// TINYGLTF_IMPLEMENTATION must not be defined here.
#include <tiny_gltf.h>

namespace tarn::assets {

namespace {

// Thrown inside the loader and turned into an Error at its edge: validation is deep and
// the checks read better as statements than as a Result threaded through every helper.
struct LoadFailure {
  std::string reason;
};

[[noreturn]] void fail(std::string reason) {
  throw LoadFailure{std::move(reason)};
}

std::string at(const char* array, size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

// tinygltf's messages may span several lines; an Error is one line.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    text.pop_back();
  std::string out;
  for (char c : text) {
    if (c == '\n') {
      out += "; ";
    } else if (c != '\r') {
      out += c;
    }
  }
  return out;
}

uint32_t read_u32_le(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr size_t kGlbHeaderBytes = 12;
constexpr size_t kChunkHeaderBytes = 8;

bool is_glb(std::span<const uint8_t> bytes) {
  return bytes.size() >= 4 && read_u32_le(bytes.data()) == kGlbMagic;
}

// The GLB container, checked before tinygltf sees it: tinygltf trusts chunk lengths that
// run past the end, and accepts a zero-sized BIN chunk whose accessors point into nothing.
void check_glb_container(std::span<const uint8_t> bytes) {
  const size_t size = bytes.size();
  if (size < kGlbHeaderBytes) {
    fail("truncated GLB: " + std::to_string(size) + " bytes, the header alone is 12");
  }
  const uint32_t version = read_u32_le(bytes.data() + 4);
  if (version != 2) fail("GLB version " + std::to_string(version) + ", only 2 is supported");
  const uint32_t length = read_u32_le(bytes.data() + 8);
  if (length > size) {
    fail("truncated GLB: header says " + std::to_string(length) + " bytes, file has " +
         std::to_string(size));
  }
  if (length < size) {
    fail("GLB header says " + std::to_string(length) + " bytes, file has " + std::to_string(size));
  }
  size_t offset = kGlbHeaderBytes;
  bool first = true;
  while (offset < length) {
    if (length - offset < kChunkHeaderBytes) {
      fail("truncated GLB: chunk header at byte " + std::to_string(offset) + " is cut off");
    }
    const uint32_t chunk_length = read_u32_le(bytes.data() + offset);
    const uint32_t chunk_type = read_u32_le(bytes.data() + offset + 4);
    const std::string name = first                     ? "JSON chunk"
                             : chunk_type == kChunkBin ? "BIN chunk"
                                                       : "chunk at byte " + std::to_string(offset);
    if (first && chunk_type != kChunkJson) fail("GLB: the first chunk is not JSON");
    if (chunk_length == 0) fail("GLB: zero-sized " + name);
    if (chunk_length > length - offset - kChunkHeaderBytes) {
      fail("truncated GLB: " + name + " of " + std::to_string(chunk_length) +
           " bytes runs past the end of the file");
    }
    offset += kChunkHeaderBytes + chunk_length;
    first = false;
  }
  if (first) fail("truncated GLB: no JSON chunk");
}

// ---------------------------------------------------------------------------------------
// Accessors

// A validated accessor: every element lies inside its buffer.
struct AccessorView {
  const uint8_t* base = nullptr;  // null: no buffer view, all elements are zero (spec)
  size_t stride_bytes = 0;
  size_t count = 0;
  int component_type = 0;
  int components = 0;
  bool normalized = false;
};

AccessorView view_accessor(const tinygltf::Model& model, int index, const std::string& where) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    fail(where + ": accessor " + std::to_string(index) + " does not exist (the file has " +
         std::to_string(model.accessors.size()) + ")");
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  const std::string name = at("accessors", static_cast<size_t>(index));
  const int component_bytes =
      tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (component_bytes <= 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE) {
    fail(name + ": unknown componentType " + std::to_string(a.componentType));
  }
  if (components <= 0) fail(name + ": unknown type " + std::to_string(a.type));
  if (a.sparse.isSparse) fail(name + ": sparse accessors are not supported for mesh data");
  constexpr size_t kMaxElements = size_t{1} << 28;  // far beyond any prop, far below overflow
  if (a.count > kMaxElements) fail(name + ": count " + std::to_string(a.count) + " is too large");

  AccessorView view;
  view.count = a.count;
  view.component_type = a.componentType;
  view.components = components;
  view.normalized = a.normalized;
  const size_t element_bytes = static_cast<size_t>(component_bytes) * components;
  if (a.bufferView < 0) {
    view.stride_bytes = element_bytes;
    return view;
  }
  if (static_cast<size_t>(a.bufferView) >= model.bufferViews.size()) {
    fail(name + ": bufferView " + std::to_string(a.bufferView) + " does not exist (the file has " +
         std::to_string(model.bufferViews.size()) + ")");
  }
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<size_t>(a.bufferView)];
  const std::string bv_name = at("bufferViews", static_cast<size_t>(a.bufferView));
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size()) {
    fail(bv_name + ": buffer " + std::to_string(bv.buffer) + " does not exist (the file has " +
         std::to_string(model.buffers.size()) + ")");
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<size_t>(bv.buffer)].data;
  if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset) {
    fail(bv_name + ": bytes " + std::to_string(bv.byteOffset) + "+" +
         std::to_string(bv.byteLength) + " lie outside buffer " + std::to_string(bv.buffer) +
         " of " + std::to_string(data.size()) + " bytes");
  }
  const size_t stride = bv.byteStride == 0 ? element_bytes : bv.byteStride;
  if (stride < element_bytes || stride > 252) {
    fail(bv_name + ": byteStride " + std::to_string(bv.byteStride) + " does not fit " +
         std::to_string(element_bytes) + "-byte elements");
  }
  if (a.count > 0) {
    // Overflow-free: count <= 2^28 and stride <= 252.
    const size_t needed = a.byteOffset > bv.byteLength
                              ? std::numeric_limits<size_t>::max()
                              : a.byteOffset + stride * (a.count - 1) + element_bytes;
    if (a.byteOffset > bv.byteLength || needed > bv.byteLength) {
      fail(name + ": " + std::to_string(a.count) + " elements from byte " +
           std::to_string(a.byteOffset) + " run past " + bv_name + " (" +
           std::to_string(bv.byteLength) + " bytes)");
    }
  }
  view.base = data.data() + bv.byteOffset + a.byteOffset;
  view.stride_bytes = stride;
  return view;
}

// Component c of element i as a float, normalised integers mapped to [0, 1] or [-1, 1].
float component_float(const AccessorView& v, size_t i, int c) {
  if (v.base == nullptr) return 0.0f;
  const uint8_t* p = v.base + i * v.stride_bytes;
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p + 4 * c, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const float x = p[c];
      return v.normalized ? x / 255.0f : x;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t x;
      std::memcpy(&x, p + c, 1);
      return v.normalized ? std::max(static_cast<float>(x) / 127.0f, -1.0f) : x;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t x;
      std::memcpy(&x, p + 2 * c, 2);
      return v.normalized ? static_cast<float>(x) / 65535.0f : x;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t x;
      std::memcpy(&x, p + 2 * c, 2);
      return v.normalized ? std::max(static_cast<float>(x) / 32767.0f, -1.0f) : x;
    }
    default:
      fail("accessor component type " + std::to_string(v.component_type) + " cannot be read");
  }
}

uint32_t index_value(const AccessorView& v, size_t i) {
  if (v.base == nullptr) return 0;
  const uint8_t* p = v.base + i * v.stride_bytes;
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    default: {
      uint32_t x;
      std::memcpy(&x, p, 4);
      return x;
    }
  }
}

std::vector<glm::vec3> read_vec3(const tinygltf::Model& model, int index, const std::string& where,
                                 bool floats_only) {
  const AccessorView v = view_accessor(model, index, where);
  if (v.components != 3) fail(where + ": accessor " + std::to_string(index) + " is not VEC3");
  if (floats_only && v.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT) {
    fail(where + ": accessor " + std::to_string(index) + " is not FLOAT");
  }
  std::vector<glm::vec3> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    out[i] = {component_float(v, i, 0), component_float(v, i, 1), component_float(v, i, 2)};
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z)) {
      fail(where + ": accessor " + std::to_string(index) + " element " + std::to_string(i) +
           " is not finite");
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Meshes

std::vector<uint32_t> triangle_indices(const tinygltf::Model& model,
                                       const tinygltf::Primitive& prim, size_t vertex_count,
                                       const std::string& where) {
  std::vector<uint32_t> list;
  if (prim.indices >= 0 || prim.indices < -1) {
    const AccessorView v = view_accessor(model, prim.indices, where + ".indices");
    if (v.components != 1 || (v.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                              v.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                              v.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
      fail(where + ".indices: accessor " + std::to_string(prim.indices) +
           " is not an unsigned integer SCALAR");
    }
    list.resize(v.count);
    for (size_t i = 0; i < v.count; ++i) {
      list[i] = index_value(v, i);
      if (list[i] >= vertex_count) {
        fail(where + ".indices: index " + std::to_string(list[i]) + " at " + std::to_string(i) +
             " is out of range (" + std::to_string(vertex_count) + " vertices)");
      }
    }
  } else {
    list.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i)
      list[i] = static_cast<uint32_t>(i);
  }

  std::vector<uint32_t> triangles;
  switch (prim.mode) {
    case -1:  // tinygltf's "not given"; the spec default is TRIANGLES
    case TINYGLTF_MODE_TRIANGLES:
      if (list.size() % 3 != 0) {
        fail(where + ": " + std::to_string(list.size()) +
             " triangle indices is not a multiple of 3");
      }
      triangles = std::move(list);
      break;
    case TINYGLTF_MODE_TRIANGLE_STRIP:
      for (size_t i = 2; i < list.size(); ++i) {
        // Every other triangle of a strip is wound the other way round.
        if (i % 2 == 0) {
          triangles.insert(triangles.end(), {list[i - 2], list[i - 1], list[i]});
        } else {
          triangles.insert(triangles.end(), {list[i - 1], list[i - 2], list[i]});
        }
      }
      break;
    case TINYGLTF_MODE_TRIANGLE_FAN:
      for (size_t i = 2; i < list.size(); ++i) {
        triangles.insert(triangles.end(), {list[0], list[i - 1], list[i]});
      }
      break;
    case TINYGLTF_MODE_POINTS:
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
      break;  // no surface: a prop draws triangles only
    default:
      fail(where + ": unknown mode " + std::to_string(prim.mode));
  }
  return triangles;
}

// Area-weighted face normals summed at each vertex.
std::vector<glm::vec3> generate_normals(const std::vector<glm::vec3>& positions,
                                        const std::vector<uint32_t>& indices) {
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::vec3& a = positions[indices[t]];
    const glm::vec3& b = positions[indices[t + 1]];
    const glm::vec3& c = positions[indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);  // length = twice the area
    for (size_t k = 0; k < 3; ++k)
      normals[indices[t + k]] += n;
  }
  for (glm::vec3& n : normals) {
    const float length = glm::length(n);
    n = length > 1e-20f ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return normals;
}

MeshPart load_primitive(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                        const std::string& where) {
  MeshPart part;
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) fail(where + ": no POSITION attribute");
  part.positions_m = read_vec3(model, position->second, where + ".POSITION", true);
  const size_t vertex_count = part.positions_m.size();

  const auto normal = prim.attributes.find("NORMAL");
  if (normal != prim.attributes.end()) {
    part.normals = read_vec3(model, normal->second, where + ".NORMAL", true);
    if (part.normals.size() != vertex_count) {
      fail(where + ".NORMAL: " + std::to_string(part.normals.size()) + " normals for " +
           std::to_string(vertex_count) + " positions");
    }
  }
  const auto uv = prim.attributes.find("TEXCOORD_0");
  if (uv != prim.attributes.end()) {
    const AccessorView v = view_accessor(model, uv->second, where + ".TEXCOORD_0");
    const bool readable =
        v.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        (v.normalized && (v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                          v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
    if (v.components != 2 || !readable) {
      fail(where + ".TEXCOORD_0: accessor " + std::to_string(uv->second) +
           " is not a float or normalised VEC2");
    }
    if (v.count != vertex_count) {
      fail(where + ".TEXCOORD_0: " + std::to_string(v.count) + " coordinates for " +
           std::to_string(vertex_count) + " positions");
    }
    part.uv0.resize(v.count);
    for (size_t i = 0; i < v.count; ++i) {
      part.uv0[i] = {component_float(v, i, 0), component_float(v, i, 1)};
      if (!std::isfinite(part.uv0[i].x) || !std::isfinite(part.uv0[i].y)) {
        fail(where + ".TEXCOORD_0: element " + std::to_string(i) + " is not finite");
      }
    }
  }
  if (prim.material < -1 || prim.material >= static_cast<int>(model.materials.size())) {
    fail(where + ": material " + std::to_string(prim.material) + " does not exist (the file has " +
         std::to_string(model.materials.size()) + ")");
  }
  part.material = prim.material;
  part.indices = triangle_indices(model, prim, vertex_count, where);
  if (part.normals.empty()) {
    part.normals = generate_normals(part.positions_m, part.indices);
    part.normals_generated = true;
  }
  return part;
}

// ---------------------------------------------------------------------------------------
// Nodes

bool all_finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

glm::mat4 local_transform(const tinygltf::Node& node, const std::string& where) {
  if (!all_finite(node.matrix) || !all_finite(node.translation) || !all_finite(node.rotation) ||
      !all_finite(node.scale)) {
    fail(where + ": transform is not finite");
  }
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) fail(where + ": matrix needs 16 numbers");
    glm::mat4 m(1.0f);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r)
        m[c][r] = static_cast<float>(node.matrix[c * 4 + r]);
    }
    return m;
  }
  glm::mat4 m(1.0f);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) fail(where + ": translation needs 3 numbers");
    m = glm::translate(m, glm::vec3(static_cast<float>(node.translation[0]),
                                    static_cast<float>(node.translation[1]),
                                    static_cast<float>(node.translation[2])));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) fail(where + ": rotation needs 4 numbers");
    // glTF stores quaternions as (x, y, z, w); glm's constructor takes w first.
    glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
    const float length = glm::length(q);
    if (length < 1e-6f) fail(where + ": rotation is a zero quaternion");
    m = m * glm::mat4_cast(q / length);
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) fail(where + ": scale needs 3 numbers");
    m = glm::scale(m,
                   glm::vec3(static_cast<float>(node.scale[0]), static_cast<float>(node.scale[1]),
                             static_cast<float>(node.scale[2])));
  }
  return m;
}

struct Flattener {
  const tinygltf::Model& model;
  const std::vector<std::vector<MeshPart>>& mesh_parts;  // per mesh, in the mesh's frame
  Asset& asset;
  std::vector<uint8_t> on_path;  // per node: on the current root-to-node path (cycle check)
  size_t instances = 0;

  void visit(int node_index, const glm::mat4& parent, const std::string& referrer) {
    if (node_index < 0 || static_cast<size_t>(node_index) >= model.nodes.size()) {
      fail(referrer + ": node " + std::to_string(node_index) + " does not exist (the file has " +
           std::to_string(model.nodes.size()) + ")");
    }
    const size_t n = static_cast<size_t>(node_index);
    const std::string where = at("nodes", n);
    if (on_path[n]) fail(where + ": the node hierarchy has a cycle through this node");
    // Sharing nodes is not allowed in glTF, but a file could try it to blow up the work.
    if (++instances > 100000) fail("more than 100000 node instances");
    on_path[n] = 1;
    const tinygltf::Node& node = model.nodes[n];
    const glm::mat4 world = parent * local_transform(node, where);
    if (node.mesh >= 0 || node.mesh < -1) {
      if (node.mesh >= static_cast<int>(model.meshes.size()) || node.mesh < 0) {
        fail(where + ": mesh " + std::to_string(node.mesh) + " does not exist (the file has " +
             std::to_string(model.meshes.size()) + ")");
      }
      for (const MeshPart& local : mesh_parts[static_cast<size_t>(node.mesh)]) {
        asset.parts.push_back(transformed(local, world));
      }
    }
    for (int child : node.children)
      visit(child, world, where + ".children");
    on_path[n] = 0;
  }

  static MeshPart transformed(const MeshPart& local, const glm::mat4& world) {
    MeshPart part = local;
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
    for (glm::vec3& p : part.positions_m)
      p = glm::vec3(world * glm::vec4(p, 1.0f));
    for (glm::vec3& nrm : part.normals) {
      const glm::vec3 t = normal_matrix * nrm;
      const float length = glm::length(t);
      nrm = length > 1e-20f && std::isfinite(length) ? t / length : glm::vec3(0.0f, 1.0f, 0.0f);
    }
    // A mirroring transform turns the faces inside out; swap the winding back.
    if (glm::determinant(glm::mat3(world)) < 0.0f) {
      for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
        std::swap(part.indices[t + 1], part.indices[t + 2]);
      }
    }
    return part;
  }
};

// ---------------------------------------------------------------------------------------
// Materials and textures

TextureImage decode_texture(const tinygltf::Image& image, const std::string& where) {
  if (image.width <= 0 || image.height <= 0 || image.component < 1 || image.component > 4 ||
      (image.bits != 8 && image.bits != 16)) {
    fail(where + ": could not be decoded");
  }
  const size_t bytes_per_channel = static_cast<size_t>(image.bits) / 8;
  const size_t pixels = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
  const size_t channels = static_cast<size_t>(image.component);
  if (image.image.size() != pixels * channels * bytes_per_channel) {
    fail(where + ": decoded size does not match " + std::to_string(image.width) + "x" +
         std::to_string(image.height));
  }
  TextureImage out;
  out.width = image.width;
  out.height = image.height;
  out.rgba8.resize(pixels * 4);
  for (size_t p = 0; p < pixels; ++p) {
    uint8_t c[4] = {0, 0, 0, 255};
    for (size_t k = 0; k < channels; ++k) {
      // 16-bit channels keep their high byte (little-endian storage).
      c[k] = image.image[(p * channels + k) * bytes_per_channel + (bytes_per_channel - 1)];
    }
    if (channels <= 2) {  // grey (+ alpha)
      c[3] = channels == 2 ? c[1] : uint8_t{255};
      c[1] = c[2] = c[0];
    }
    std::memcpy(&out.rgba8[p * 4], c, 4);
  }
  return out;
}

void load_materials(const tinygltf::Model& model, Asset& asset) {
  std::map<int, int> texture_of_image;
  for (size_t m = 0; m < model.materials.size(); ++m) {
    const tinygltf::Material& src = model.materials[m];
    const std::string where = at("materials", m);
    Material mat;
    mat.name = src.name;
    mat.double_sided = src.doubleSided;
    const std::vector<double>& f = src.pbrMetallicRoughness.baseColorFactor;
    if (f.size() != 4 || !all_finite(f)) fail(where + ": baseColorFactor needs 4 finite numbers");
    mat.base_color_factor = glm::vec4(static_cast<float>(f[0]), static_cast<float>(f[1]),
                                      static_cast<float>(f[2]), static_cast<float>(f[3]));
    const int texture = src.pbrMetallicRoughness.baseColorTexture.index;
    if (texture >= 0 || texture < -1) {
      if (texture < 0 || static_cast<size_t>(texture) >= model.textures.size()) {
        fail(where + ": baseColorTexture " + std::to_string(texture) +
             " does not exist (the file has " + std::to_string(model.textures.size()) + ")");
      }
      const int source = model.textures[static_cast<size_t>(texture)].source;
      if (source < 0 || static_cast<size_t>(source) >= model.images.size()) {
        fail(at("textures", static_cast<size_t>(texture)) + ": image " + std::to_string(source) +
             " does not exist (the file has " + std::to_string(model.images.size()) + ")");
      }
      auto [it, inserted] =
          texture_of_image.try_emplace(source, static_cast<int>(asset.textures.size()));
      if (inserted) {
        asset.textures.push_back(decode_texture(model.images[static_cast<size_t>(source)],
                                                at("images", static_cast<size_t>(source))));
      }
      mat.base_color_texture = it->second;
    }
    asset.materials.push_back(std::move(mat));
  }
}

Asset convert(const tinygltf::Model& model) {
  Asset asset;
  load_materials(model, asset);

  // Every mesh is read (and so validated) whether or not a node uses it.
  std::vector<std::vector<MeshPart>> mesh_parts(model.meshes.size());
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      mesh_parts[m].push_back(load_primitive(model, model.meshes[m].primitives[p],
                                             at("meshes", m) + "." + at("primitives", p)));
    }
  }

  Flattener flattener{model, mesh_parts, asset, std::vector<uint8_t>(model.nodes.size(), 0), 0};
  if (!model.scenes.empty()) {
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (static_cast<size_t>(scene) >= model.scenes.size()) {
      fail("scene " + std::to_string(scene) + " does not exist (the file has " +
           std::to_string(model.scenes.size()) + ")");
    }
    for (int root : model.scenes[static_cast<size_t>(scene)].nodes) {
      flattener.visit(root, glm::mat4(1.0f), at("scenes", static_cast<size_t>(scene)));
    }
  } else {
    // No scene: the file is a library of meshes; show the root nodes (no node's child).
    std::vector<uint8_t> is_child(model.nodes.size(), 0);
    for (const tinygltf::Node& node : model.nodes) {
      for (int child : node.children) {
        if (child >= 0 && static_cast<size_t>(child) < is_child.size()) is_child[child] = 1;
      }
    }
    for (size_t n = 0; n < model.nodes.size(); ++n) {
      if (!is_child[n]) flattener.visit(static_cast<int>(n), glm::mat4(1.0f), "nodes");
    }
  }

  bool first = true;
  for (const MeshPart& part : asset.parts) {
    for (const glm::vec3& p : part.positions_m) {
      asset.bounds_min_m = first ? p : glm::min(asset.bounds_min_m, p);
      asset.bounds_max_m = first ? p : glm::max(asset.bounds_max_m, p);
      first = false;
    }
  }
  return asset;
}

Result<Asset> load(std::span<const uint8_t> bytes, const std::filesystem::path& base_dir,
                   const std::string& shown_name) {
  try {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    bool ok = false;
    const std::string base = base_dir.string();
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) fail("file is too large");
    const auto size = static_cast<unsigned int>(bytes.size());
    if (is_glb(bytes)) {
      check_glb_container(bytes);
      ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, base);
    } else {
      if (bytes.empty()) fail("empty file");
      const std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      ok = loader.LoadASCIIFromString(&model, &err, &warn, text.c_str(), size, base);
    }
    if (!ok) fail(one_line(err.empty() ? "tinygltf could not parse it" : err));
    return convert(model);
  } catch (const LoadFailure& failure) {
    return Error{shown_name, "", failure.reason};
  } catch (const std::exception& e) {
    // tinygltf's JSON parser or an allocation for an absurd declared size.
    return Error{shown_name, "", std::string("could not parse: ") + e.what()};
  }
}

std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

std::string format_vec(const float* v, int n) {
  std::string out = "(";
  for (int k = 0; k < n; ++k) {
    if (k > 0) out += ", ";
    out += format_number(v[k]);
  }
  return out + ")";
}

}  // namespace

size_t Asset::triangle_count() const {
  size_t n = 0;
  for (const MeshPart& part : parts)
    n += part.indices.size() / 3;
  return n;
}

size_t Asset::vertex_count() const {
  size_t n = 0;
  for (const MeshPart& part : parts)
    n += part.positions_m.size();
  return n;
}

Result<Asset> load_gltf_asset(const std::filesystem::path& path) {
  const std::string shown = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Error{shown, "", "no such file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{shown, "", "cannot be opened"};
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (in.bad()) return Error{shown, "", "read failed"};
  return load(bytes, path.parent_path(), shown);
}

Result<Asset> load_gltf_asset_from_memory(std::span<const uint8_t> bytes,
                                          const std::filesystem::path& base_dir,
                                          const std::string& shown_name) {
  return load(bytes, base_dir, shown_name);
}

std::string summarize_asset(const Asset& asset) {
  std::string out = "triangles " + std::to_string(asset.triangle_count()) + ", vertices " +
                    std::to_string(asset.vertex_count()) + ", parts " +
                    std::to_string(asset.parts.size()) + ", bounds " +
                    format_vec(&asset.bounds_min_m.x, 3) + " .. " +
                    format_vec(&asset.bounds_max_m.x, 3) + " m, materials " +
                    std::to_string(asset.materials.size());
  for (size_t m = 0; m < asset.materials.size(); ++m) {
    const Material& mat = asset.materials[m];
    out += m == 0 ? ": " : "; ";
    out += mat.name.empty() ? "#" + std::to_string(m) : "\"" + mat.name + "\"";
    out += " base colour " + format_vec(&mat.base_color_factor.x, 4);
    if (mat.base_color_texture >= 0) {
      const TextureImage& t = asset.textures[static_cast<size_t>(mat.base_color_texture)];
      out += " texture " + std::to_string(t.width) + "x" + std::to_string(t.height);
    }
  }
  return out;
}

}  // namespace tarn::assets
