#include "level/terrain_lod.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tarn {

namespace {

// Samples along a node's side at a level: two patches of kTerrainLodPatchQuads quads.
int node_samples(int level) {
  return 2 * kTerrainLodPatchQuads << level;
}

float box_distance_sq(const TerrainLodBox& box, glm::vec3 eye_m) {
  const glm::vec3 d = glm::max(glm::max(box.min_m - eye_m, eye_m - box.max_m), glm::vec3(0.0f));
  return glm::dot(d, d);
}

bool within(const TerrainLodBox& box, glm::vec3 eye_m, double radius_m) {
  return static_cast<double>(box_distance_sq(box, eye_m)) <= radius_m * radius_m;
}

// The vertical distance between the samples and the mesh of a grid with `step` samples per
// quad (each quad split along the diagonal the renderer's grid uses, from its +x corner to its
// +z corner; quads past the terrain's edge clamped to it) that all but the worst
// 1 - kTerrainLodErrorQuantile of the samples stay within.
double grid_error_m(const std::vector<float>& heights_m, glm::ivec2 size, int step) {
  const auto at = [&](int i, int j) {
    return static_cast<double>(heights_m[static_cast<size_t>(j) * size.x + i]);
  };
  std::vector<float> errors_m;
  errors_m.reserve(heights_m.size());
  for (int j0 = 0; j0 + 1 < size.y; j0 += step) {
    const int j1 = std::min(j0 + step, size.y - 1);
    for (int i0 = 0; i0 + 1 < size.x; i0 += step) {
      const int i1 = std::min(i0 + step, size.x - 1);
      const double h00 = at(i0, j0), h10 = at(i1, j0), h01 = at(i0, j1), h11 = at(i1, j1);
      for (int j = j0; j <= j1; ++j) {
        const double v = static_cast<double>(j - j0) / (j1 - j0);
        for (int i = i0; i <= i1; ++i) {
          const double u = static_cast<double>(i - i0) / (i1 - i0);
          const double mesh = u + v <= 1.0
                                  ? h00 + u * (h10 - h00) + v * (h01 - h00)
                                  : h11 + (1.0 - u) * (h01 - h11) + (1.0 - v) * (h10 - h11);
          errors_m.push_back(static_cast<float>(std::abs(at(i, j) - mesh)));
        }
      }
    }
  }
  if (errors_m.empty()) return 0.0;
  const auto rank =
      static_cast<size_t>(kTerrainLodErrorQuantile * static_cast<double>(errors_m.size() - 1));
  std::nth_element(errors_m.begin(), errors_m.begin() + static_cast<std::ptrdiff_t>(rank),
                   errors_m.end());
  return errors_m[rank];
}

}  // namespace

TerrainLodTree::TerrainLodTree(const Terrain& terrain) {
  const Heightmap& map = terrain.heightmap;
  const glm::ivec2 size(map.width, map.height);
  quads_ = size - 1;
  spacing_m_ = terrain.size_m / glm::dvec2(quads_);
  std::vector<float> heights_m(map.values.size());
  for (int j = 0; j < size.y; ++j)
    for (int i = 0; i < size.x; ++i)
      heights_m[static_cast<size_t>(j) * size.x + i] =
          static_cast<float>(terrain.sample_height_m(i, j));

  // The top level is the first whose nodes would cover the whole terrain on their own.
  int top = 0;
  while (node_samples(top) < std::max(quads_.x, quads_.y))
    ++top;
  levels_.resize(static_cast<size_t>(top) + 1);
  for (int level = 0; level <= top; ++level) {
    LevelNodes& nodes = levels_[static_cast<size_t>(level)];
    const int samples = node_samples(level);
    nodes.count = (quads_ + (samples - 1)) / samples;
    nodes.nodes.resize(static_cast<size_t>(nodes.count.x) * nodes.count.y);
    for (int z = 0; z < nodes.count.y; ++z) {
      for (int x = 0; x < nodes.count.x; ++x) {
        Node& node = nodes.nodes[static_cast<size_t>(z) * nodes.count.x + x];
        node.min_h_m = std::numeric_limits<float>::infinity();
        node.max_h_m = -std::numeric_limits<float>::infinity();
        if (level == 0) {
          const int i1 = std::min((x + 1) * samples, quads_.x);
          const int j1 = std::min((z + 1) * samples, quads_.y);
          for (int j = z * samples; j <= j1; ++j) {
            for (int i = x * samples; i <= i1; ++i) {
              const float h = heights_m[static_cast<size_t>(j) * size.x + i];
              node.min_h_m = std::min(node.min_h_m, h);
              node.max_h_m = std::max(node.max_h_m, h);
            }
          }
          continue;
        }
        const LevelNodes& finer = levels_[static_cast<size_t>(level) - 1];
        for (int cz = 2 * z; cz <= std::min(2 * z + 1, finer.count.y - 1); ++cz) {
          for (int cx = 2 * x; cx <= std::min(2 * x + 1, finer.count.x - 1); ++cx) {
            const Node& child = finer.nodes[static_cast<size_t>(cz) * finer.count.x + cx];
            node.min_h_m = std::min(node.min_h_m, child.min_h_m);
            node.max_h_m = std::max(node.max_h_m, child.max_h_m);
          }
        }
      }
    }
  }

  level_error_m_.assign(levels_.size(), 0.0);
  node_diagonal_m_.assign(levels_.size(), 0.0);
  for (int level = 0; level <= top; ++level) {
    if (level > 0) {
      level_error_m_[static_cast<size_t>(level)] =
          std::max(level_error_m_[static_cast<size_t>(level) - 1],
                   grid_error_m(heights_m, size, 1 << level));
    }
    const LevelNodes& nodes = levels_[static_cast<size_t>(level)];
    for (int z = 0; z < nodes.count.y; ++z) {
      for (int x = 0; x < nodes.count.x; ++x) {
        const TerrainLodBox box = node_box(level, {x, z});
        node_diagonal_m_[static_cast<size_t>(level)] =
            std::max(node_diagonal_m_[static_cast<size_t>(level)],
                     static_cast<double>(glm::length(box.max_m - box.min_m)));
      }
    }
  }
}

TerrainLodBox TerrainLodTree::box_of(int level, glm::ivec2 origin, int samples) const {
  const LevelNodes& nodes = levels_[static_cast<size_t>(level)];
  const glm::ivec2 node = glm::min(origin / node_samples(level), nodes.count - 1);
  const Node& n = nodes.nodes[static_cast<size_t>(node.y) * nodes.count.x + node.x];
  const glm::dvec2 lo = glm::dvec2(origin) * spacing_m_;
  const glm::dvec2 hi = glm::dvec2(glm::min(origin + samples, quads_)) * spacing_m_;
  return {glm::vec3(static_cast<float>(lo.x), n.min_h_m, static_cast<float>(lo.y)),
          glm::vec3(static_cast<float>(hi.x), n.max_h_m, static_cast<float>(hi.y))};
}

TerrainLodBox TerrainLodTree::node_box(int level, glm::ivec2 node) const {
  return box_of(level, node * node_samples(level), node_samples(level));
}

TerrainLodBox TerrainLodTree::bounds(const TerrainLodPatch& patch) const {
  // A patch of level L is one node of level L - 1 (a level-0 patch lies in a level-0 node).
  return box_of(std::max(patch.level - 1, 0), patch.origin, kTerrainLodPatchQuads * patch.step);
}

std::vector<TerrainLodRing> TerrainLodTree::rings(const TerrainLodView& view) const {
  const int top = levels() - 1;
  // Beyond this distance a level's error projects to at most error_px.
  const auto acceptable_from_m = [&](int level) {
    return level_error_m(std::min(level, top)) * view.pixels_per_unit_slope / view.error_px;
  };
  const double keep = 1.0 - kTerrainLodMorphFraction;
  std::vector<TerrainLodRing> rings(levels_.size());
  for (int level = 0; level <= top; ++level) {
    TerrainLodRing& ring = rings[static_cast<size_t>(level)];
    ring.near_m = level == 0 ? 0.0 : rings[static_cast<size_t>(level) - 1].far_m;
    if (level == top) {
      ring.far_m = ring.morph_start_m = std::numeric_limits<double>::infinity();
      break;
    }
    // Morphing to level + 1 starts only where level + 1 is good enough, and no sooner than a
    // node's diagonal past the finer ring's edge: where this level meets the next coarser
    // one (at least that far out), its vertices have finished morphing and the coarser
    // level's have not begun, so the two edges are the same line of samples.
    const double finer_diagonal_m =
        level == 0 ? node_diagonal_m_[0] : node_diagonal_m_[static_cast<size_t>(level) - 1];
    const double unmorphed_m =
        std::max({finer_diagonal_m, acceptable_from_m(level + 1) - ring.near_m, 0.0});
    ring.far_m = ring.near_m + unmorphed_m / keep;
    ring.morph_start_m = ring.near_m + unmorphed_m;
  }
  return rings;
}

bool TerrainLodTree::select_node(int level, glm::ivec2 node, const TerrainLodView& view,
                                 const std::vector<TerrainLodRing>& rings,
                                 const std::function<bool(const TerrainLodBox&)>& visible,
                                 std::vector<TerrainLodPatch>& out) const {
  const TerrainLodBox box = node_box(level, node);
  const TerrainLodRing& ring = rings[static_cast<size_t>(level)];
  if (!within(box, view.eye_m, ring.far_m)) return false;  // the parent draws it coarser
  if (visible && !visible(box)) return true;
  const bool refine = level > 0 && within(box, view.eye_m, ring.near_m);
  const LevelNodes* finer = level > 0 ? &levels_[static_cast<size_t>(level) - 1] : nullptr;
  for (int q = 0; q < 4; ++q) {
    const glm::ivec2 child = node * 2 + glm::ivec2(q & 1, q >> 1);
    TerrainLodPatch patch;
    patch.level = level;
    patch.step = 1 << level;
    patch.origin = child * (kTerrainLodPatchQuads * patch.step);
    if (patch.origin.x >= quads_.x || patch.origin.y >= quads_.y) continue;
    if (refine && child.x < finer->count.x && child.y < finer->count.y &&
        select_node(level - 1, child, view, rings, visible, out)) {
      continue;
    }
    if (visible && !visible(bounds(patch))) continue;
    patch.morph_start_m = static_cast<float>(ring.morph_start_m);
    patch.morph_end_m = static_cast<float>(ring.far_m);
    out.push_back(patch);
  }
  return true;
}

std::vector<TerrainLodPatch> TerrainLodTree::select(
    const TerrainLodView& view, const std::function<bool(const TerrainLodBox&)>& visible) const {
  const std::vector<TerrainLodRing> ring_list = rings(view);
  std::vector<TerrainLodPatch> patches;
  const int top = levels() - 1;
  const LevelNodes& roots = levels_[static_cast<size_t>(top)];
  for (int z = 0; z < roots.count.y; ++z)
    for (int x = 0; x < roots.count.x; ++x)
      select_node(top, {x, z}, view, ring_list, visible, patches);
  return patches;
}

size_t terrain_lod_triangles(const std::vector<TerrainLodPatch>& patches) {
  return patches.size() * 2 * kTerrainLodPatchQuads * kTerrainLodPatchQuads;
}

}  // namespace tarn
