#pragma once
// Terrain level of detail, decided without a GPU: a chunked quadtree over the heightmap's
// samples with continuous morphing between levels (after Strugar's CDLOD, 2009). Every patch
// the renderer draws is one shared grid of kTerrainLodPatchQuads² quads, stretched to 2^level
// samples per quad; its heights come from the full-resolution height texture. A view selects
// patches by distance rings derived from a screen-space error bound in pixels, and near the
// outer edge of its ring a patch's odd vertices slide onto their even neighbours, so that at
// the ring's edge it is exactly the next coarser level: no cracks where levels meet and no
// popping when a patch changes level.

#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "level/level.h"

namespace tarn {

// Quads along each side of the shared patch grid. A quadtree node is 2 × 2 patches; a node
// that is partly refined draws only its unrefined quadrants.
inline constexpr int kTerrainLodPatchQuads = 16;
// A level's height error is the distance from the full-resolution samples that this fraction
// of them stays within: the steepest few (cliffs, a carved shore) would otherwise set the
// error of the whole terrain and keep every level fine; there the bound does not hold.
inline constexpr double kTerrainLodErrorQuantile = 0.99;

// The screen-space error bound a view draws with unless told otherwise, pixels at the view's
// size, and the range a setting may take (0: no LOD, the full mesh).
inline constexpr double kDefaultTerrainErrorPx = 1.5;
inline constexpr double kMaxTerrainErrorPx = 64.0;
// Morphing to the next level takes the outer part of each level's distance ring, this
// fraction of it.
inline constexpr double kTerrainLodMorphFraction = 0.3;

struct TerrainLodBox {
  glm::vec3 min_m{0.0f};
  glm::vec3 max_m{0.0f};
};

// What a view selects with.
struct TerrainLodView {
  glm::vec3 eye_m{0.0f};
  // Projected size in pixels of one metre seen face-on at one metre:
  // viewport_height_px / (2 tan(fov_y / 2)).
  double pixels_per_unit_slope = 0.0;
  // The largest height error a drawn level may show on screen, pixels; > 0.
  double error_px = 1.5;
};

// One patch to draw: kTerrainLodPatchQuads² quads of `step` samples each from sample
// `origin` (i along x, j along z). Vertices at distance d from the eye morph to the next
// coarser level by clamp((d - morph_start_m) / (morph_end_m - morph_start_m), 0, 1).
struct TerrainLodPatch {
  int level = 0;
  glm::ivec2 origin{0};
  int step = 1;
  float morph_start_m = 0.0f;
  float morph_end_m = 0.0f;
  bool operator==(const TerrainLodPatch&) const = default;
};

// The distances from the eye, metres, at which a view draws one level.
struct TerrainLodRing {
  double near_m = 0.0;  // the level is drawn from this distance ...
  double far_m = 0.0;   // ... to this one, morphing to the next from far - fraction * width
  double morph_start_m = 0.0;
};

class TerrainLodTree {
 public:
  // Bounds of every node and the height error of every level, from the full-resolution
  // samples (a 4097² terrain takes a few tenths of a second).
  explicit TerrainLodTree(const Terrain& terrain);

  int levels() const { return static_cast<int>(level_error_m_.size()); }
  // The vertical distance, metres, between the full-resolution terrain and the mesh a level's
  // grid makes of it that kTerrainLodErrorQuantile of the samples stay within (0 for level 0;
  // never less than the level below).
  double level_error_m(int level) const { return level_error_m_[static_cast<size_t>(level)]; }
  // The distance ring each level is drawn in for a view (the top level's reaches infinity).
  std::vector<TerrainLodRing> rings(const TerrainLodView& view) const;
  // The patches that cover the terrain once at the level the view's error bound allows,
  // skipping nodes `visible` rejects (pass a frustum test; nullptr keeps every node).
  std::vector<TerrainLodPatch> select(
      const TerrainLodView& view,
      const std::function<bool(const TerrainLodBox&)>& visible = nullptr) const;
  // Bounds of a patch's samples, metres.
  TerrainLodBox bounds(const TerrainLodPatch& patch) const;
  // Sample grid size: quads along x and z.
  glm::ivec2 quads() const { return quads_; }

 private:
  struct Node {
    float min_h_m = 0.0f, max_h_m = 0.0f;
  };
  // Nodes of one level, row-major, `count` along x and z; a node is 2 patches wide.
  struct LevelNodes {
    glm::ivec2 count{0};
    std::vector<Node> nodes;
  };
  TerrainLodBox node_box(int level, glm::ivec2 node) const;
  TerrainLodBox box_of(int level, glm::ivec2 origin, int samples) const;
  bool select_node(int level, glm::ivec2 node, const TerrainLodView& view,
                   const std::vector<TerrainLodRing>& rings,
                   const std::function<bool(const TerrainLodBox&)>& visible,
                   std::vector<TerrainLodPatch>& out) const;

  glm::ivec2 quads_{0};
  glm::dvec2 spacing_m_{1.0};
  std::vector<LevelNodes> levels_;       // [0] the finest
  std::vector<double> level_error_m_;    // per level
  std::vector<double> node_diagonal_m_;  // the largest node box diagonal per level
};

// Triangles the patches draw (each patch the whole shared grid).
size_t terrain_lod_triangles(const std::vector<TerrainLodPatch>& patches);

}  // namespace tarn
