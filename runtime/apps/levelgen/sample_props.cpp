#include "apps/levelgen/sample_props.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>
#include <stdexcept>

// Debian's tinygltf is a shared library: no TINYGLTF_IMPLEMENTATION here.
#include <tiny_gltf.h>

#include "core/integer_hash.h"

namespace tarn::levelgen {

namespace {

constexpr double kPi = std::numbers::pi;

// Flat-shaded triangles of one material.
struct MeshPart {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<uint32_t> indices;
  int material = 0;

  // A planar polygon (convex, counter-clockwise seen from its front), fan-triangulated.
  void add_polygon(const std::vector<glm::vec3>& corners) {
    const glm::vec3 n =
        glm::normalize(glm::cross(corners[1] - corners[0], corners[2] - corners[0]));
    const auto base = static_cast<uint32_t>(positions.size());
    for (const glm::vec3& c : corners) {
      positions.push_back(c);
      normals.push_back(n);
    }
    for (uint32_t k = 1; k + 1 < corners.size(); ++k) {
      indices.insert(indices.end(), {base, base + k, base + k + 1});
    }
  }

  // A convex outline in x/z, either winding, extruded from y0 to y1; faces point outwards.
  void add_prism(std::vector<glm::vec2> outline, float y0, float y1) {
    // Wind the outline so that the top face, taken in its order, faces +Y.
    const glm::vec2 e1 = outline[1] - outline[0], e2 = outline[2] - outline[0];
    if (e1.y * e2.x - e1.x * e2.y < 0.0f) std::reverse(outline.begin(), outline.end());
    std::vector<glm::vec3> top, bottom;
    for (const glm::vec2& p : outline)
      top.push_back({p.x, y1, p.y});
    for (auto it = outline.rbegin(); it != outline.rend(); ++it)
      bottom.push_back({it->x, y0, it->y});
    add_polygon(top);
    add_polygon(bottom);
    for (size_t k = 0; k < outline.size(); ++k) {
      const glm::vec2 a = outline[k], b = outline[(k + 1) % outline.size()];
      add_polygon({{a.x, y0, a.y}, {b.x, y0, b.y}, {b.x, y1, b.y}, {a.x, y1, a.y}});
    }
  }

  void add_box(glm::vec3 lo, glm::vec3 hi) {
    add_prism({{lo.x, lo.z}, {lo.x, hi.z}, {hi.x, hi.z}, {hi.x, lo.z}}, lo.y, hi.y);
  }
};

uint32_t hash(uint32_t x) {
  return mix_bits(x);
}

// A lumpy, flattened sphere: latitude/longitude vertices pushed in and out by a hash.
MeshPart make_rock_part(uint32_t seed) {
  constexpr int kRings = 6, kSegments = 9;
  std::vector<glm::vec3> grid;
  for (int r = 0; r <= kRings; ++r) {
    const double theta = kPi * r / kRings;
    for (int s = 0; s < kSegments; ++s) {
      const double phi = 2.0 * kPi * s / kSegments;
      const bool pole = r == 0 || r == kRings;
      const double bump =
          pole ? 1.0 : 0.8 + 0.4 * (hash(seed + static_cast<uint32_t>(r * 31 + s)) % 1000) / 1000.0;
      const double radius = 1.9 * bump;
      grid.push_back(glm::vec3(static_cast<float>(radius * std::sin(theta) * std::cos(phi)),
                               static_cast<float>(1.6 * bump * std::cos(theta) - 0.4),
                               static_cast<float>(radius * std::sin(theta) * std::sin(phi))));
    }
  }
  MeshPart part;
  auto at = [&](int r, int s) {
    return grid[static_cast<size_t>(r * kSegments + (s % kSegments))];
  };
  for (int r = 0; r < kRings; ++r) {
    for (int s = 0; s < kSegments; ++s) {
      // Outward-facing, counter-clockwise seen from outside.
      const glm::vec3 a = at(r, s), b = at(r, s + 1), c = at(r + 1, s + 1), d = at(r + 1, s);
      if (r > 0) part.add_polygon({a, b, c});
      if (r + 1 < kRings) part.add_polygon({a, c, d});
    }
  }
  return part;
}

struct MaterialRecipe {
  std::string name;
  glm::vec3 colour;  // linear base colour
};

// One GLB holding `parts` under a single node.
std::string write_glb(const std::vector<MeshPart>& parts,
                      const std::vector<MaterialRecipe>& materials) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "tarn-levelgen";
  tinygltf::Buffer buffer;
  tinygltf::Mesh mesh;
  auto append = [&](const void* data, size_t bytes) {
    const size_t offset = buffer.data.size();
    buffer.data.resize(offset + bytes);
    std::memcpy(buffer.data.data() + offset, data, bytes);
    while (buffer.data.size() % 4 != 0)
      buffer.data.push_back(0);
    return offset;
  };
  auto add_view = [&](size_t offset, size_t bytes, int target) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = bytes;
    view.target = target;
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
  };
  auto add_accessor = [&](int view, int component, size_t count, int type) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = component;
    a.count = count;
    a.type = type;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  };
  for (const MeshPart& part : parts) {
    const size_t vertex_bytes = part.positions.size() * sizeof(glm::vec3);
    const int positions =
        add_accessor(add_view(append(part.positions.data(), vertex_bytes), vertex_bytes,
                              TINYGLTF_TARGET_ARRAY_BUFFER),
                     TINYGLTF_COMPONENT_TYPE_FLOAT, part.positions.size(), TINYGLTF_TYPE_VEC3);
    glm::vec3 lo = part.positions[0], hi = part.positions[0];
    for (const glm::vec3& p : part.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    model.accessors[static_cast<size_t>(positions)].minValues = {lo.x, lo.y, lo.z};
    model.accessors[static_cast<size_t>(positions)].maxValues = {hi.x, hi.y, hi.z};
    const int normals =
        add_accessor(add_view(append(part.normals.data(), vertex_bytes), vertex_bytes,
                              TINYGLTF_TARGET_ARRAY_BUFFER),
                     TINYGLTF_COMPONENT_TYPE_FLOAT, part.normals.size(), TINYGLTF_TYPE_VEC3);
    const size_t index_bytes = part.indices.size() * sizeof(uint32_t);
    const int indices = add_accessor(add_view(append(part.indices.data(), index_bytes), index_bytes,
                                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, part.indices.size(),
                                     TINYGLTF_TYPE_SCALAR);
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = positions;
    primitive.attributes["NORMAL"] = normals;
    primitive.indices = indices;
    primitive.material = part.material;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(primitive);
  }
  model.buffers.push_back(buffer);
  model.meshes.push_back(mesh);
  for (const MaterialRecipe& recipe : materials) {
    tinygltf::Material m;
    m.name = recipe.name;
    m.pbrMetallicRoughness.baseColorFactor = {recipe.colour.r, recipe.colour.g, recipe.colour.b,
                                              1.0};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 0.8;
    model.materials.push_back(m);
  }
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true)) {
    throw std::logic_error("tinygltf could not write a GLB");
  }
  return out.str();
}

MeshPart coloured(MeshPart part, int material) {
  part.material = material;
  return part;
}

// Asset frames have the waterline at y = 0 for the props that stand in or float on water.
std::string make_jetty() {
  MeshPart deck, posts;
  deck.add_box({-7.0f, 0.55f, -1.25f}, {7.0f, 0.8f, 1.25f});
  for (int k = 0; k < 5; ++k) {
    const float x = -6.0f + 3.0f * static_cast<float>(k);
    for (float z : {-1.05f, 1.05f})
      posts.add_box({x - 0.15f, -3.0f, z - 0.15f}, {x + 0.15f, 0.55f, z + 0.15f});
  }
  return write_glb({coloured(deck, 0), coloured(posts, 1)},
                   {{"planks", {0.36f, 0.24f, 0.14f}}, {"posts", {0.16f, 0.12f, 0.09f}}});
}

std::string make_rock() {
  return write_glb({make_rock_part(9001U)}, {{"granite", {0.34f, 0.33f, 0.31f}}});
}

std::string make_crate() {
  MeshPart box;
  box.add_box(glm::vec3(-0.5f), glm::vec3(0.5f));
  return write_glb({box}, {{"crate wood", {0.55f, 0.38f, 0.18f}}});
}

std::string make_boat() {
  MeshPart hull, deck, cabin;
  // Pointed bow along +X; the hull's bottom 0.35 m under the waterline.
  const std::vector<glm::vec2> outline = {
      {-2.0f, -0.8f}, {1.2f, -0.8f}, {2.2f, 0.0f}, {1.2f, 0.8f}, {-2.0f, 0.8f}};
  hull.add_prism(outline, -0.35f, 0.35f);
  std::vector<glm::vec2> inner;
  for (const glm::vec2& p : outline)
    inner.push_back(p * 0.98f);
  deck.add_prism(inner, 0.35f, 0.42f);
  cabin.add_box({-1.3f, 0.42f, -0.55f}, {0.1f, 1.1f, 0.55f});
  return write_glb({coloured(hull, 0), coloured(deck, 1), coloured(cabin, 2)},
                   {{"hull paint", {0.55f, 0.07f, 0.05f}},
                    {"deck", {0.45f, 0.36f, 0.25f}},
                    {"cabin", {0.80f, 0.80f, 0.76f}}});
}

double round_to_tenth(double x) {
  return std::round(x * 10.0) / 10.0;
}

// Distance from `centre` along `direction` to the first sample not painted `surface_id`.
double shore_distance_m(const Level& level, glm::dvec2 centre, glm::dvec2 direction,
                        int surface_id) {
  const WaterMask& mask = level.water.mask;
  const glm::dvec2 sample_m = level.terrain.size_m / glm::dvec2(mask.width - 1, mask.height - 1);
  for (double d = 0.0; d < 200.0; d += 0.5) {
    const glm::dvec2 p = (centre + d * direction) / sample_m;
    const int i = static_cast<int>(std::lround(p.x)), j = static_cast<int>(std::lround(p.y));
    if (i < 0 || j < 0 || i >= mask.width || j >= mask.height || mask.at(i, j) != surface_id) {
      return d;
    }
  }
  throw std::logic_error("no shore within 200 m of the lake centre");
}

Prop prop_at(const std::string& asset, glm::dvec3 position, double yaw_deg, double scale = 1.0) {
  Prop p;
  p.asset = asset;
  p.position_m = {round_to_tenth(position.x), round_to_tenth(position.y),
                  round_to_tenth(position.z)};
  p.yaw_deg = yaw_deg;
  p.scale = scale;
  return p;
}

}  // namespace

std::vector<GeneratedAsset> make_sample_prop_assets() {
  return {{"props/boat.glb", make_boat()},
          {"props/crate.glb", make_crate()},
          {"props/jetty.glb", make_jetty()},
          {"props/rock.glb", make_rock()}};
}

void add_twin_lakes_props(Level& level) {
  constexpr int kLowerLake = 2;
  const WaterSurface* lake = level.water.find(kLowerLake);
  if (lake == nullptr) throw std::logic_error("Twin Lakes has no lower lake");
  const double y = lake->level_m;
  const glm::dvec2 centre(390.0, 400.0);

  // The jetty reaches 11 m into the lake from the south shore (+z), 3 m of it over land.
  const double south_m = shore_distance_m(level, centre, {0.0, 1.0}, kLowerLake);
  Prop jetty = prop_at("props/jetty.glb", {centre.x - 6.0, y, centre.y + south_m - 4.0}, 90.0);
  jetty.obstacle = true;
  level.props.push_back(jetty);

  // Rocks in the east of the lake, 6-12 m outside the boat's loop: its bow waves reflect off
  // them (x, z from the centre, yaw, scale).
  const double east_m = shore_distance_m(level, centre, {1.0, 0.0}, kLowerLake);
  if (east_m < 42.0) throw std::logic_error("the lower lake is too narrow for the rocks");
  const std::array<glm::dvec4, 3> rocks = {glm::dvec4(35.0, -6.0, 20.0, 1.0),
                                           glm::dvec4(38.0, 4.0, 140.0, 0.8),
                                           glm::dvec4(33.0, 11.0, 250.0, 1.3)};
  for (const glm::dvec4& r : rocks) {
    Prop rock = prop_at("props/rock.glb", {centre.x + r.x, y, centre.y + r.y}, r.z, r.w);
    rock.obstacle = true;
    level.props.push_back(rock);
  }

  // A crate dropped just above the water inside the boat's loop: it splashes, then bobs in
  // the boat's wake.
  Prop crate = prop_at("props/crate.glb", {centre.x - 10.0, y + 0.6, centre.y + 12.0}, 25.0);
  crate.floating = true;
  crate.density_kg_m3 = 450.0;
  level.props.push_back(crate);

  // The boat circles the middle of the lake once a minute (about 3 m/s).
  Prop boat = prop_at("props/boat.glb", {centre.x + 26.0, y, centre.y}, 0.0);
  boat.floating = true;
  boat.density_kg_m3 = 240.0;
  boat.path.loop = true;
  constexpr int kKeys = 8;
  constexpr double kRadiusM = 26.0, kPeriodS = 56.0;
  for (int k = 0; k <= kKeys; ++k) {
    const double angle = 2.0 * kPi * (k % kKeys) / kKeys;
    boat.path.keys.push_back({kPeriodS * k / kKeys,
                              {round_to_tenth(centre.x + kRadiusM * std::cos(angle)), y,
                               round_to_tenth(centre.y + kRadiusM * std::sin(angle))}});
  }
  level.props.push_back(boat);
}

}  // namespace tarn::levelgen
