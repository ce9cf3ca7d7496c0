#include "level_tool/gltf_export.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

// Debian's tinygltf is a shared library: no TINYGLTF_IMPLEMENTATION here.
#include <tiny_gltf.h>

#include "assets/gltf_asset.h"
#include "level/atomic_file.h"
#include "level/camera_path.h"
#include "level/level_io.h"
#include "level/terrain_grid.h"
#include "level/terrain_simplify.h"
#include "level/water_outline.h"

namespace tarn::level_tool {

namespace fs = std::filesystem;

namespace {

// JSON (nlohmann, which the project writes everything with) as a tinygltf extras value.
tinygltf::Value to_value(const nlohmann::json& j) {
  if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
  if (j.is_number_integer()) return tinygltf::Value(j.get<int>());
  if (j.is_number()) return tinygltf::Value(j.get<double>());
  if (j.is_string()) return tinygltf::Value(j.get<std::string>());
  if (j.is_array()) {
    tinygltf::Value::Array array;
    for (const auto& item : j)
      array.push_back(to_value(item));
    return tinygltf::Value(std::move(array));
  }
  tinygltf::Value::Object object;
  for (const auto& [key, item] : j.items())
    object[key] = to_value(item);
  return tinygltf::Value(std::move(object));
}

// The glTF model being built: one buffer, views and accessors appended as data comes.
class ModelBuilder {
 public:
  ModelBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "tarn-level export";
    model_.buffers.emplace_back();
  }
  tinygltf::Model& model() { return model_; }

  int vec3(const std::vector<glm::vec3>& values, bool bounds) {
    const int a = accessor(values.data(), values.size() * sizeof(glm::vec3), values.size(),
                           TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (bounds && !values.empty()) {
      glm::vec3 lo = values[0], hi = values[0];
      for (const glm::vec3& v : values) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
      }
      model_.accessors[static_cast<size_t>(a)].minValues = {lo.x, lo.y, lo.z};
      model_.accessors[static_cast<size_t>(a)].maxValues = {hi.x, hi.y, hi.z};
    }
    return a;
  }
  int vec2(const std::vector<glm::vec2>& values) {
    return accessor(values.data(), values.size() * sizeof(glm::vec2), values.size(),
                    TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);
  }
  int indices(const std::vector<uint32_t>& values) {
    const int a = accessor(values.data(), values.size() * sizeof(uint32_t), values.size(),
                           TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    model_.accessors[static_cast<size_t>(a)].componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    return a;
  }
  // Animation data: no buffer-view target. Times carry min and max, as the spec requires.
  int times(const std::vector<float>& values) {
    const int a = accessor(values.data(), values.size() * sizeof(float), values.size(),
                           TINYGLTF_TYPE_SCALAR, 0);
    model_.accessors[static_cast<size_t>(a)].minValues = {values.front()};
    model_.accessors[static_cast<size_t>(a)].maxValues = {values.back()};
    return a;
  }
  int samples3(const std::vector<glm::vec3>& values) {
    return accessor(values.data(), values.size() * sizeof(glm::vec3), values.size(),
                    TINYGLTF_TYPE_VEC3, 0);
  }
  int samples4(const std::vector<glm::vec4>& values) {
    return accessor(values.data(), values.size() * sizeof(glm::vec4), values.size(),
                    TINYGLTF_TYPE_VEC4, 0);
  }

  // A mesh of one primitive; returns the mesh's index.
  int mesh(const std::string& name, const std::vector<glm::vec3>& positions,
           const std::vector<glm::vec3>& normals, const std::vector<uint32_t>& triangle_indices,
           int material) {
    tinygltf::Mesh m;
    m.name = name;
    m.primitives.push_back(primitive(positions, normals, {}, triangle_indices, material));
    model_.meshes.push_back(std::move(m));
    return static_cast<int>(model_.meshes.size() - 1);
  }
  tinygltf::Primitive primitive(const std::vector<glm::vec3>& positions,
                                const std::vector<glm::vec3>& normals,
                                const std::vector<glm::vec2>& uv0,
                                const std::vector<uint32_t>& triangle_indices, int material) {
    tinygltf::Primitive p;
    p.attributes["POSITION"] = vec3(positions, true);
    p.attributes["NORMAL"] = vec3(normals, false);
    if (!uv0.empty()) p.attributes["TEXCOORD_0"] = vec2(uv0);
    p.indices = indices(triangle_indices);
    p.material = material;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    return p;
  }

  int material(const std::string& name, const glm::dvec4& color, double roughness, bool blend) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {color.r, color.g, color.b, color.a};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = roughness;
    if (blend) m.alphaMode = "BLEND";
    model_.materials.push_back(std::move(m));
    return static_cast<int>(model_.materials.size() - 1);
  }

  int node(tinygltf::Node n) {
    model_.nodes.push_back(std::move(n));
    return static_cast<int>(model_.nodes.size() - 1);
  }

 private:
  int accessor(const void* data, size_t bytes, size_t count, int type, int target) {
    std::vector<unsigned char>& buffer = model_.buffers[0].data;
    const size_t offset = buffer.size();
    buffer.resize(offset + bytes);
    std::memcpy(buffer.data() + offset, data, bytes);
    while (buffer.size() % 4 != 0)
      buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = bytes;
    view.target = target;
    model_.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model_.bufferViews.size() - 1);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = count;
    a.type = type;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  tinygltf::Model model_;
};

// The terrain's normal at grid point (i, j) (fractional for a clipped corner: the nearest
// sample's), from central differences of the heightmap.
glm::vec3 terrain_normal(const Terrain& terrain, const glm::dvec3& grid_point) {
  const int w = terrain.heightmap.width, h = terrain.heightmap.height;
  const int i = std::clamp(static_cast<int>(std::lround(grid_point.x)), 0, w - 1);
  const int j = std::clamp(static_cast<int>(std::lround(grid_point.y)), 0, h - 1);
  const glm::dvec2 spacing = sample_spacing_m(terrain);
  const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, w - 1);
  const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, h - 1);
  const double dx =
      (terrain.sample_height_m(i1, j) - terrain.sample_height_m(i0, j)) / ((i1 - i0) * spacing.x);
  const double dz =
      (terrain.sample_height_m(i, j1) - terrain.sample_height_m(i, j0)) / ((j1 - j0) * spacing.y);
  return glm::vec3(glm::normalize(glm::dvec3(-dx, 1.0, -dz)));
}

size_t add_terrain(ModelBuilder& b, const Level& level, double error_m) {
  const SimplifiedTerrain simplified = simplify_terrain(level.terrain, error_m);
  std::vector<glm::vec3> positions, normals;
  positions.reserve(simplified.grid_points.size());
  normals.reserve(simplified.grid_points.size());
  for (const glm::dvec3& g : simplified.grid_points) {
    positions.push_back(glm::vec3(grid_point_position_m(level.terrain, g)));
    normals.push_back(terrain_normal(level.terrain, g));
  }
  const int material = b.material("terrain", {0.32, 0.36, 0.24, 1.0}, 0.9, false);
  tinygltf::Node node;
  node.name = "terrain";
  node.mesh = b.mesh("terrain", positions, normals, simplified.indices, material);
  const Heightmap& map = level.terrain.heightmap;
  node.extras = to_value({{"tarn_terrain",
                           {{"size_m", {level.terrain.size_m.x, level.terrain.size_m.y}},
                            {"height_m", {level.terrain.height_m.x, level.terrain.height_m.y}},
                            {"samples", {map.width, map.height}},
                            {"error_m", error_m}}}});
  b.model().scenes[0].nodes.push_back(b.node(std::move(node)));
  return simplified.triangle_count();
}

// A surface's settings as level.json writes them (level_io is their one writer, so the names and
// the fields are the format's), with its cell count and size.
nlohmann::json surface_extras(const nlohmann::json& written, const WaterOutlineMesh& outline,
                              const Terrain& terrain) {
  const glm::dvec2 spacing = sample_spacing_m(terrain);
  nlohmann::json extras = written;
  extras["cells"] = outline.cells;
  extras["cell_size_m"] = {spacing.x, spacing.y};
  // Level format 1 has no flow maps; when it gains them (issue 15), a surface that has one
  // gets it here as an image, and nothing for those that have none.
  return {{"tarn_water", extras}};
}

size_t add_water(ModelBuilder& b, const Level& level, size_t& surfaces) {
  size_t triangles = 0;
  const nlohmann::json written = nlohmann::json::parse(level_to_json_text(level));
  for (size_t k = 0; k < level.water.surfaces.size(); ++k) {
    const WaterSurface& s = level.water.surfaces[k];
    const WaterOutlineMesh outline = water_outline_mesh(level.terrain, level.water.mask, s.id);
    if (outline.indices.empty()) continue;
    std::vector<glm::vec3> positions;
    positions.reserve(outline.corners_m.size());
    for (const glm::dvec2& c : outline.corners_m)
      positions.push_back(glm::vec3(static_cast<float>(c.x), 0.0f, static_cast<float>(c.y)));
    const std::vector<glm::vec3> normals(positions.size(), glm::vec3(0, 1, 0));
    const int material = b.material("water: " + s.name, glm::dvec4(s.fog.color, 0.6), 0.05, true);
    tinygltf::Node node;
    node.name = "water: " + s.name;
    node.mesh = b.mesh(node.name, positions, normals, outline.indices, material);
    node.translation = {0.0, s.level_m, 0.0};
    node.extras = to_value(surface_extras(written["water"]["surfaces"][k], outline, level.terrain));
    b.model().scenes[0].nodes.push_back(b.node(std::move(node)));
    triangles += outline.triangle_count();
    ++surfaces;
  }
  return triangles;
}

// One glTF mesh per asset (its parts as primitives, its materials and textures), in the
// asset's own frame, as the loader flattened it.
int add_asset_mesh(ModelBuilder& b, const assets::Asset& asset, const std::string& name) {
  tinygltf::Model& model = b.model();
  const int first_material = static_cast<int>(model.materials.size());
  const int first_texture = static_cast<int>(model.textures.size());
  for (size_t t = 0; t < asset.textures.size(); ++t) {
    const assets::TextureImage& image = asset.textures[t];
    tinygltf::Image gltf_image;
    gltf_image.name = name + " texture " + std::to_string(t);
    gltf_image.width = image.width;
    gltf_image.height = image.height;
    gltf_image.component = 4;
    gltf_image.bits = 8;
    gltf_image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    gltf_image.mimeType = "image/png";
    gltf_image.image = image.rgba8;
    model.images.push_back(std::move(gltf_image));
    tinygltf::Texture texture;
    texture.source = static_cast<int>(model.images.size() - 1);
    model.textures.push_back(texture);
  }
  for (const assets::Material& m : asset.materials) {
    const glm::dvec4 color(m.base_color_factor);
    const int index = b.material(m.name, color, 0.8, color.a < 1.0);
    tinygltf::Material& material = model.materials[static_cast<size_t>(index)];
    material.doubleSided = m.double_sided;
    if (m.base_color_texture >= 0)
      material.pbrMetallicRoughness.baseColorTexture.index = first_texture + m.base_color_texture;
  }
  tinygltf::Mesh mesh;
  mesh.name = name;
  for (const assets::MeshPart& part : asset.parts) {
    if (part.indices.empty()) continue;
    // A texture is sampled only where the part has coordinates for it.
    int material = part.material >= 0 ? first_material + part.material : -1;
    if (material >= 0 && part.uv0.empty() &&
        model.materials[static_cast<size_t>(material)]
                .pbrMetallicRoughness.baseColorTexture.index >= 0) {
      material = b.material(
          asset.materials[static_cast<size_t>(part.material)].name + " (untextured)",
          glm::dvec4(asset.materials[static_cast<size_t>(part.material)].base_color_factor), 0.8,
          false);
    }
    mesh.primitives.push_back(
        b.primitive(part.positions_m, part.normals, part.uv0, part.indices, material));
  }
  if (mesh.primitives.empty()) return -1;
  model.meshes.push_back(std::move(mesh));
  return static_cast<int>(model.meshes.size() - 1);
}

size_t add_props(ModelBuilder& b, const Level& level, const fs::path& folder, size_t& props,
                 std::vector<std::string>& warnings) {
  struct Loaded {
    int mesh = -1;
    size_t triangles = 0;
  };
  std::map<std::string, Loaded> meshes;  // by asset path, each loaded and embedded once
  size_t triangles = 0;
  for (size_t k = 0; k < level.props.size(); ++k) {
    const Prop& prop = level.props[k];
    auto found = meshes.find(prop.asset);
    if (found == meshes.end()) {
      Loaded loaded;
      auto asset = assets::load_gltf_asset(folder / prop.asset, folder);
      if (!asset) {
        warnings.push_back("props[" + std::to_string(k) + "] left out: " + asset.error().message());
      } else {
        loaded.mesh = add_asset_mesh(b, *asset, prop.asset);
        loaded.triangles = asset->triangle_count();
      }
      found = meshes.emplace(prop.asset, loaded).first;
    }
    if (found->second.mesh < 0) continue;
    tinygltf::Node node;
    node.name = "prop " + std::to_string(k) + ": " + prop.asset;
    node.mesh = found->second.mesh;
    node.translation = {prop.position_m.x, prop.position_m.y, prop.position_m.z};
    // The world places props as translate * rotate(yaw about +Y) * scale (world::prop_placement).
    const glm::dquat yaw = glm::angleAxis(glm::radians(prop.yaw_deg), glm::dvec3(0, 1, 0));
    node.rotation = {yaw.x, yaw.y, yaw.z, yaw.w};
    node.scale = {prop.scale, prop.scale, prop.scale};
    node.extras = to_value({{"tarn_prop",
                             {{"asset", prop.asset},
                              {"yaw_deg", prop.yaw_deg},
                              {"scale", prop.scale},
                              {"floating", prop.floating},
                              {"obstacle", prop.obstacle},
                              {"density_kg_m3", prop.density_kg_m3},
                              {"path_keys", prop.path.keys.size()}}}});
    b.model().scenes[0].nodes.push_back(b.node(std::move(node)));
    triangles += found->second.triangles;
    ++props;
  }
  return triangles;
}

// The rotation that turns a glTF camera (looking down -Z, +Y up) to look from `pose`'s
// position at its look-at point.
glm::quat camera_rotation(const CameraPose& pose) {
  const glm::dvec3 direction = glm::normalize(pose.look_at_m - pose.position_m);
  const glm::dvec3 up = std::abs(direction.y) > 0.999 ? glm::dvec3(0, 0, -1) : glm::dvec3(0, 1, 0);
  return glm::quat(glm::quatLookAtRH(direction, up));
}

void add_cameras(ModelBuilder& b, const Level& level, size_t& cameras) {
  tinygltf::Model& model = b.model();
  for (const auto& [name, path] : level.cameras) {
    tinygltf::Camera camera;
    camera.name = name;
    camera.type = "perspective";
    camera.perspective.yfov = glm::radians(path.fov_deg);
    camera.perspective.znear = 0.1;
    // tinygltf always writes zfar, and glTF needs it above znear: twice the terrain's diagonal
    // sees the whole level from anywhere over it.
    camera.perspective.zfar = std::max(1000.0, 2.0 * glm::length(level.terrain.size_m));
    model.cameras.push_back(camera);

    const double t0 = path.keys.front().t_s;
    const double duration = camera_path_duration_s(path);
    const int steps = std::max(1, static_cast<int>(std::ceil(duration * kCameraSamplesPerS)));
    std::vector<float> times;
    std::vector<glm::vec3> translations;
    std::vector<glm::vec4> rotations;
    for (int s = 0; s <= (path.keys.size() > 1 ? steps : 0); ++s) {
      const double t = std::min(s / kCameraSamplesPerS, duration);
      const CameraPose pose = sample_camera_path(path, t0 + t);
      glm::quat q = camera_rotation(pose);
      // Linear interpolation of quaternions takes the short way only between neighbours on
      // the same side.
      if (!rotations.empty() && glm::dot(glm::vec4(q.x, q.y, q.z, q.w), rotations.back()) < 0.0f)
        q = -q;
      times.push_back(static_cast<float>(t));
      translations.push_back(glm::vec3(pose.position_m));
      rotations.push_back({q.x, q.y, q.z, q.w});
    }
    tinygltf::Node node;
    node.name = "camera: " + name;
    node.camera = static_cast<int>(model.cameras.size() - 1);
    node.translation = {translations[0].x, translations[0].y, translations[0].z};
    node.rotation = {rotations[0].x, rotations[0].y, rotations[0].z, rotations[0].w};
    node.extras = to_value({{"tarn_camera",
                             {{"name", name},
                              {"fov_deg", path.fov_deg},
                              {"loop", path.loop},
                              {"start_s", t0},
                              {"keys", path.keys.size()}}}});
    const int node_index = b.node(std::move(node));
    model.scenes[0].nodes.push_back(node_index);
    ++cameras;
    if (times.size() < 2) continue;  // one key: a camera that stands still

    tinygltf::Animation animation;
    animation.name = "camera: " + name;
    const int input = b.times(times);
    const int translation_output = b.samples3(translations);
    const int rotation_output = b.samples4(rotations);
    for (const auto& [output, target] :
         {std::pair{translation_output, "translation"}, std::pair{rotation_output, "rotation"}}) {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = output;
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(animation.samplers.size() - 1);
      channel.target_node = node_index;
      channel.target_path = target;
      animation.channels.push_back(channel);
    }
    model.animations.push_back(std::move(animation));
  }
}

// The bytes tinygltf writes for `model`: for a .gltf with a separate buffer, tinygltf writes
// both files itself, so it writes them into a private temporary folder first.
Result<std::vector<std::pair<std::string, std::string>>> serialize(tinygltf::Model& model,
                                                                   const fs::path& out, bool binary,
                                                                   GltfBuffers buffers) {
  tinygltf::TinyGLTF writer;
  const std::string name = out.filename().string();
  if (binary || buffers == GltfBuffers::kEmbedded) {
    std::ostringstream stream;
    if (!writer.WriteGltfSceneToStream(&model, stream, !binary, binary))
      return Error{out.string(), "write", "tinygltf could not write the model"};
    return std::vector<std::pair<std::string, std::string>>{{name, stream.str()}};
  }
  const std::string bin_name = out.stem().string() + ".bin";
  model.buffers[0].uri = bin_name;
  std::string scratch_template = (fs::temp_directory_path() / "tarn-export-XXXXXX").string();
  if (!mkdtemp(scratch_template.data()))
    return Error{scratch_template, "make temporary folder", std::strerror(errno)};
  const fs::path scratch(scratch_template);
  const bool written = writer.WriteGltfSceneToFile(&model, (scratch / name).string(),
                                                   /*embedImages=*/true, /*embedBuffers=*/false,
                                                   /*prettyPrint=*/true, /*writeBinary=*/false);
  auto bin = read_file(scratch / bin_name);
  auto json = read_file(scratch / name);
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  if (!written) return Error{out.string(), "write", "tinygltf could not write the model"};
  if (!bin) return bin.error();
  if (!json) return json.error();
  return std::vector<std::pair<std::string, std::string>>{{bin_name, *bin}, {name, *json}};
}

}  // namespace

Result<GltfExportSummary> export_level_gltf(const Level& level, const fs::path& level_folder,
                                            const fs::path& out, const GltfExportOptions& options) {
  std::string extension = out.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".glb" && extension != ".gltf")
    return Error{out.string(), "file name", "must end in .glb or .gltf"};
  const bool binary = extension == ".glb";
  const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return Error{out.string(), "folder", "does not exist or is not a folder"};

  GltfExportSummary summary;
  ModelBuilder builder;
  tinygltf::Model& model = builder.model();
  tinygltf::Scene scene;
  scene.name = level.name;
  scene.extras = to_value({{"tarn_level", {{"name", level.name}, {"format_version", 1}}}});
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  summary.terrain_triangles = add_terrain(builder, level, options.terrain_error_m);
  summary.water_triangles = add_water(builder, level, summary.surfaces);
  summary.prop_triangles = add_props(builder, level, level_folder, summary.props, summary.warnings);
  add_cameras(builder, level, summary.cameras);

  auto files = serialize(model, out, binary, options.buffers);
  if (!files) return files.error();
  FileTransaction transaction(folder, FileTransaction::Backups::kNone);
  for (const auto& [name, bytes] : *files) {
    if (Status staged = transaction.stage_bytes(name, bytes); !staged) return staged.error();
    summary.files.push_back(folder / name);
  }
  if (Status committed = transaction.commit(); !committed) return committed.error();
  return summary;
}

std::string describe(const GltfExportSummary& s, const fs::path& out) {
  return out.string() + ": triangles " + std::to_string(s.triangles()) + " (terrain " +
         std::to_string(s.terrain_triangles) + ", water " + std::to_string(s.water_triangles) +
         ", props " + std::to_string(s.prop_triangles) + "), surfaces " +
         std::to_string(s.surfaces) + ", props " + std::to_string(s.props) + ", cameras " +
         std::to_string(s.cameras);
}

}  // namespace tarn::level_tool
