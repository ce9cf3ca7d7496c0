// The pieces of the glTF export (docs/gltf-export.md): the simplified terrain keeps every sample
// within its error bound and has no cracks; a water surface's triangles cover exactly its mask
// cells; surface settings are set by their level.json names; an export loads back through the
// project's glTF loader with the triangles it reported.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "assets/gltf_asset.h"
#include "level/level_schema.h"
#include "level/surface_settings.h"
#include "level/terrain_simplify.h"
#include "level/water_outline.h"
#include "level_tool/gltf_export.h"
#include "level_fixture.h"
#include "terrain_fixture.h"

namespace tarn {
namespace {

namespace fs = std::filesystem;

// A rectangular terrain that is not 2^k + 1 samples on either side, so the simplification's
// padding and clipping are both exercised: the LOD test's landscape over `w` x `h` samples.
Terrain rectangular_landscape(int w, int h) {
  Terrain terrain = testing::lod_landscape(std::max(w, h));
  Terrain cut = terrain;
  cut.size_m = {terrain.size_m.x * (w - 1) / (std::max(w, h) - 1),
                terrain.size_m.y * (h - 1) / (std::max(w, h) - 1)};
  cut.heightmap.width = w;
  cut.heightmap.height = h;
  cut.heightmap.values.clear();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      cut.heightmap.values.push_back(terrain.heightmap.at(i, j));
  return cut;
}

struct MeshCheck {
  double worst_error_m = 0.0;
  glm::ivec2 worst_sample{-1};
  size_t uncovered_samples = 0;
  size_t open_inner_edges = 0;  // edges used by one triangle that are not on the terrain's border
  size_t overused_edges = 0;    // edges used by more than two triangles
  size_t downward_triangles = 0;
  double area = 0.0;  // in grid units
};

// Checks a simplified terrain against every sample of the heightmap.
MeshCheck check_mesh(const Terrain& terrain, const SimplifiedTerrain& mesh) {
  const int w = terrain.heightmap.width, h = terrain.heightmap.height;
  MeshCheck check;
  std::vector<uint8_t> covered(static_cast<size_t>(w) * h, 0);
  std::map<std::pair<uint32_t, uint32_t>, int> edge_uses;
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::dvec3 a = mesh.grid_points[mesh.indices[t]],
                     b = mesh.grid_points[mesh.indices[t + 1]],
                     c = mesh.grid_points[mesh.indices[t + 2]];
    // Counter-clockwise seen from +Y, with x = i and z = j: a negative cross product in (i, j).
    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (cross >= 0.0) ++check.downward_triangles;
    check.area += std::abs(cross) / 2.0;
    for (int e = 0; e < 3; ++e) {
      uint32_t p = mesh.indices[t + e], q = mesh.indices[t + (e + 1) % 3];
      edge_uses[{std::min(p, q), std::max(p, q)}] += 1;
    }
    const int min_i = static_cast<int>(std::floor(std::min({a.x, b.x, c.x})));
    const int max_i = static_cast<int>(std::ceil(std::max({a.x, b.x, c.x})));
    const int min_j = static_cast<int>(std::floor(std::min({a.y, b.y, c.y})));
    const int max_j = static_cast<int>(std::ceil(std::max({a.y, b.y, c.y})));
    for (int j = std::max(min_j, 0); j <= std::min(max_j, h - 1); ++j) {
      for (int i = std::max(min_i, 0); i <= std::min(max_i, w - 1); ++i) {
        const double wa = ((b.x - i) * (c.y - j) - (b.y - j) * (c.x - i)) / cross;
        const double wb = ((c.x - i) * (a.y - j) - (c.y - j) * (a.x - i)) / cross;
        const double wc = 1.0 - wa - wb;
        constexpr double kOn = -1e-9;
        if (wa < kOn || wb < kOn || wc < kOn) continue;
        covered[static_cast<size_t>(j) * w + i] = 1;
        const double plane = wa * a.z + wb * b.z + wc * c.z;
        if (std::abs(plane - terrain.sample_height_m(i, j)) > check.worst_error_m) {
          check.worst_error_m = std::abs(plane - terrain.sample_height_m(i, j));
          check.worst_sample = {i, j};
        }
      }
    }
  }
  for (uint8_t c : covered)
    check.uncovered_samples += c ? 0 : 1;
  for (const auto& [edge, uses] : edge_uses) {
    const glm::dvec3 p = mesh.grid_points[edge.first], q = mesh.grid_points[edge.second];
    const bool border = (p.x == 0 && q.x == 0) || (p.y == 0 && q.y == 0) ||
                        (p.x == w - 1 && q.x == w - 1) || (p.y == h - 1 && q.y == h - 1);
    if (uses == 1 && !border) ++check.open_inner_edges;
    if (uses > 2) ++check.overused_edges;
  }
  return check;
}

TEST(TerrainSimplify, EverySampleWithinTheBoundAndNoCracks) {
  // 97 x 61: neither side 2^k + 1, so the grid is padded to 129 and clipped back.
  const Terrain terrain = rectangular_landscape(97, 61);
  for (const double bound_m : {0.05, 0.5, 2.0}) {
    SCOPED_TRACE("bound " + std::to_string(bound_m) + " m");
    const SimplifiedTerrain mesh = simplify_terrain(terrain, bound_m);
    const MeshCheck check = check_mesh(terrain, mesh);
    EXPECT_LE(check.worst_error_m, bound_m + 1e-9)
        << "at sample " << check.worst_sample.x << ", " << check.worst_sample.y;
    EXPECT_EQ(check.uncovered_samples, 0u);
    EXPECT_EQ(check.open_inner_edges, 0u) << "a crack or T-junction";
    EXPECT_EQ(check.overused_edges, 0u);
    EXPECT_EQ(check.downward_triangles, 0u);
    EXPECT_NEAR(check.area, 96.0 * 60.0, 1e-6) << "the mesh covers the terrain once";
  }
}

TEST(TerrainSimplify, FewerTrianglesForALargerBound) {
  const Terrain terrain = testing::lod_landscape(129);
  const size_t full = 2u * 128u * 128u;
  const size_t fine = simplify_terrain(terrain, 0.05).triangle_count();
  const size_t coarse = simplify_terrain(terrain, 8.0).triangle_count();
  EXPECT_LT(fine, full);
  EXPECT_LT(coarse, fine / 4);
  // A plane needs two triangles, whatever its size.
  Terrain flat = terrain;
  for (size_t k = 0; k < flat.heightmap.values.size(); ++k)
    flat.heightmap.values[k] = static_cast<float>(static_cast<double>(k % 129) / 128.0);
  EXPECT_EQ(simplify_terrain(flat, 0.0).triangle_count(), 2u);
}

TEST(WaterOutline, TrianglesCoverExactlyTheWetCells) {
  // Blobs of three surfaces and noise, on a grid whose cells at the border are cut in half.
  Terrain terrain;
  terrain.size_m = {90.0, 60.0};
  terrain.heightmap.width = 91;
  terrain.heightmap.height = 41;
  terrain.heightmap.values.assign(91 * 41, 0.0f);
  WaterMask mask{91, 41, std::vector<uint16_t>(91 * 41, 0)};
  std::mt19937 random(7);
  for (int j = 0; j < mask.height; ++j) {
    for (int i = 0; i < mask.width; ++i) {
      const double lake = std::hypot(i - 30.0, j - 20.0), pond = std::hypot(i - 75.0, j - 8.0);
      uint16_t id = lake < 15.0 ? 1 : pond < 9.0 ? 2 : 0;
      if (random() % 50 == 0) id = 3;
      mask.ids[static_cast<size_t>(j) * mask.width + i] = id;
    }
  }
  const glm::dvec2 spacing(1.0, 1.5);
  for (int id = 1; id <= 3; ++id) {
    SCOPED_TRACE("surface " + std::to_string(id));
    const WaterOutlineMesh mesh = water_outline_mesh(terrain, mask, id);
    // Which cell a point in metres lies in (cells are centred on samples).
    auto cell_of = [&](glm::dvec2 p) {
      return glm::ivec2(static_cast<int>(std::floor(p.x / spacing.x + 0.5)),
                        static_cast<int>(std::floor(p.y / spacing.y + 0.5)));
    };
    std::vector<int> covered(mask.ids.size(), 0);
    double area = 0.0;
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
      const glm::dvec2 a = mesh.corners_m[mesh.indices[t]], b = mesh.corners_m[mesh.indices[t + 1]],
                       c = mesh.corners_m[mesh.indices[t + 2]];
      const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      EXPECT_LT(cross, 0.0) << "faces up";
      area += std::abs(cross) / 2.0;
      // Every cell centre inside the triangle (or on it) must be wet: no triangle outside the mask.
      const glm::ivec2 lo = cell_of(glm::min(glm::min(a, b), c)),
                       hi = cell_of(glm::max(glm::max(a, b), c));
      for (int j = lo.y; j <= hi.y; ++j) {
        for (int i = lo.x; i <= hi.x; ++i) {
          const glm::dvec2 centre(i * spacing.x, j * spacing.y);
          auto side = [&](glm::dvec2 p, glm::dvec2 q) {
            return ((q.x - p.x) * (centre.y - p.y) - (q.y - p.y) * (centre.x - p.x)) / cross;
          };
          if (side(a, b) < 0 || side(b, c) < 0 || side(c, a) < 0) continue;
          ASSERT_TRUE(i >= 0 && j >= 0 && i < mask.width && j < mask.height);
          EXPECT_EQ(mask.at(i, j), id) << "triangle over cell " << i << ", " << j;
          covered[static_cast<size_t>(j) * mask.width + i] = 1;
        }
      }
    }
    double wet_area = 0.0;
    for (int j = 0; j < mask.height; ++j) {
      for (int i = 0; i < mask.width; ++i) {
        if (mask.at(i, j) != id) continue;
        EXPECT_TRUE(covered[static_cast<size_t>(j) * mask.width + i])
            << "wet cell " << i << ", " << j;
        const auto [lo, hi] = sample_cell_m(terrain, i, j);
        wet_area += (hi.x - lo.x) * (hi.y - lo.y);
      }
    }
    // Exactly the wet cells' area: no overlap and nothing outside.
    EXPECT_NEAR(area, wet_area, 1e-6);
    EXPECT_EQ(mesh.cells, static_cast<size_t>(std::count(mask.ids.begin(), mask.ids.end(), id)));
    if (id == 1) {
      EXPECT_LT(mesh.triangle_count(), mesh.cells / 4) << "rectangles merged";
    }
  }
}

TEST(SurfaceSettings, SetByTheirLevelJsonNames) {
  WaterSurface surface;
  ASSERT_TRUE(schema::set_surface_setting(surface, "fog.density", "0.3", "s", "f"));
  ASSERT_TRUE(schema::set_surface_setting(surface, "fog.color", "0.1,0.2,0.3", "s", "f"));
  ASSERT_TRUE(schema::set_surface_setting(surface, "sim.model", "columns", "s", "f"));
  ASSERT_TRUE(schema::set_surface_setting(surface, "level_m", "-4.5", "s", "f"));
  EXPECT_EQ(surface.fog.density, 0.3);
  EXPECT_EQ(surface.fog.color, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(surface.sim.model, SimModel::kColumns);
  EXPECT_EQ(surface.level_m, -4.5);
  const WaterSurface before = surface;
  EXPECT_EQ(schema::set_surface_setting(surface, "fog.densty", "1", "s", "f").error().message(),
            "f: s.fog.densty: is not a surface setting (see --help)");
  EXPECT_FALSE(schema::set_surface_setting(surface, "fog.color", "0.1,0.2", "s", "f"));
  EXPECT_FALSE(schema::set_surface_setting(surface, "sim.damping", "nan", "s", "f"));
  EXPECT_FALSE(schema::set_surface_setting(surface, "sim.model", "waves", "s", "f"));
  EXPECT_EQ(surface, before) << "a refused value changes nothing";
  // Ranges are the schema's: set, then refused by the validator every tool uses.
  ASSERT_TRUE(schema::set_surface_setting(surface, "sim.damping", "1.5", "s", "f"));
  EXPECT_EQ(schema::validate_surface(surface, "s", "f").error().message(),
            "f: s.sim.damping: must be in (0, 1], is 1.5");
  // Every key the table lists can be set.
  for (const schema::SurfaceSetting& setting : schema::surface_settings()) {
    WaterSurface s;
    const std::string value = setting.value == schema::SettingValue::kColor   ? "0.5,0.5,0.5"
                              : setting.value == schema::SettingValue::kModel ? "columns"
                              : setting.value == schema::SettingValue::kText  ? "x"
                                                                              : "0.25";
    EXPECT_TRUE(schema::set_surface_setting(s, setting.key, value, "s", "f")) << setting.key;
    EXPECT_FALSE(s == WaterSurface{}) << setting.key << " changed nothing";
  }
}

}  // namespace
}  // namespace tarn

namespace tarn {
namespace {

// The export of a small level loads back through the project's glTF loader (as tarn-viewer
// --check-asset does) with the triangles the export reported, and writes nothing else.
TEST(GltfExport, LoadsBackWithTheReportedTriangles) {
  const Level level = testing::make_small_level();
  testing::ScratchDir scratch;
  for (const std::string name : {"small.glb", "small.gltf"}) {
    SCOPED_TRACE(name);
    auto summary = level_tool::export_level_gltf(level, scratch.path(), scratch / name, {});
    ASSERT_TRUE(summary) << summary.error().message();
    EXPECT_GT(summary->water_triangles, 0u);
    EXPECT_EQ(summary->cameras, level.cameras.size());
    auto asset = assets::load_gltf_asset(scratch / name);
    ASSERT_TRUE(asset) << asset.error().message();
    EXPECT_EQ(asset->triangle_count(), summary->triangles());
  }
  level_tool::GltfExportOptions separate;
  separate.buffers = level_tool::GltfBuffers::kSeparate;
  auto summary =
      level_tool::export_level_gltf(level, scratch.path(), scratch / "apart.gltf", separate);
  ASSERT_TRUE(summary) << summary.error().message();
  EXPECT_TRUE(fs::is_regular_file(scratch / "apart.bin"));
  auto asset = assets::load_gltf_asset(scratch / "apart.gltf");
  ASSERT_TRUE(asset) << asset.error().message();
  EXPECT_EQ(asset->triangle_count(), summary->triangles());
  size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(scratch.path()))
    ++files;
  EXPECT_EQ(files, 4u) << "no temporary file left";
}

TEST(GltfExport, RefusesWhatItCannotWrite) {
  const Level level = testing::make_small_level();
  testing::ScratchDir scratch;
  EXPECT_EQ(
      level_tool::export_level_gltf(level, scratch.path(), scratch / "x.obj", {}).error().reason,
      "must end in .glb or .gltf");
  EXPECT_FALSE(level_tool::export_level_gltf(level, scratch.path(), scratch / "no" / "x.glb", {}));
  fs::create_directory(scratch / "taken.glb");
  EXPECT_FALSE(level_tool::export_level_gltf(level, scratch.path(), scratch / "taken.glb", {}));
  EXPECT_TRUE(fs::is_directory(scratch / "taken.glb"));
}

}  // namespace
}  // namespace tarn
