// The terrain LOD's selection, headless: the patches cover the terrain once, neighbours are
// at most one level apart and meet where the finer one has finished morphing and the
// coarser one has not begun (so the edges are one line of samples: no cracks), every patch's
// level is within the error bound where it is drawn, and the triangle count follows the error
// bound, not the terrain's size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "level/terrain_lod.h"
#include "terrain_fixture.h"

namespace tarn {
namespace {

using testing::lod_landscape;

// A 1280 × 720 view with a 55° vertical field of view.
TerrainLodView view_from(glm::vec3 eye_m, double error_px = 1.5) {
  TerrainLodView view;
  view.eye_m = eye_m;
  view.pixels_per_unit_slope = 720.0 / (2.0 * std::tan(glm::radians(55.0) / 2.0));
  view.error_px = error_px;
  return view;
}

// Which patch covers each quad of the sample grid (-1: none).
std::vector<int> patch_of_quad(const TerrainLodTree& tree,
                               const std::vector<TerrainLodPatch>& patches, int* overlaps) {
  const glm::ivec2 quads = tree.quads();
  std::vector<int> owner(static_cast<size_t>(quads.x) * quads.y, -1);
  *overlaps = 0;
  for (size_t p = 0; p < patches.size(); ++p) {
    const int side = kTerrainLodPatchQuads * patches[p].step;
    for (int j = patches[p].origin.y; j < std::min(patches[p].origin.y + side, quads.y); ++j) {
      for (int i = patches[p].origin.x; i < std::min(patches[p].origin.x + side, quads.x); ++i) {
        int& o = owner[static_cast<size_t>(j) * quads.x + i];
        if (o >= 0) ++*overlaps;
        o = static_cast<int>(p);
      }
    }
  }
  return owner;
}

const std::vector<glm::vec3> kEyes = {
    {1024.0f, 160.0f, 1024.0f},  // low over the middle
    {30.0f, 110.0f, 40.0f},      // near a corner
    {1500.0f, 900.0f, -600.0f},  // high, off the terrain
    {700.0f, 104.0f, 1900.0f},   // near the ground
};

TEST(TerrainLod, PatchesCoverEveryQuadOnce) {
  for (int samples : {257, 1025, 1000}) {  // 1000: not a power of two plus one
    const TerrainLodTree tree(lod_landscape(samples));
    for (const glm::vec3 eye : kEyes) {
      const std::vector<TerrainLodPatch> patches = tree.select(view_from(eye));
      int overlaps = 0;
      const std::vector<int> owner = patch_of_quad(tree, patches, &overlaps);
      EXPECT_EQ(overlaps, 0) << samples << " samples, eye " << eye.x << "," << eye.z;
      EXPECT_EQ(std::count(owner.begin(), owner.end(), -1), 0)
          << samples << " samples, eye " << eye.x << "," << eye.z;
    }
  }
}

// Where two patches of different levels share an edge, the finer one's vertices there have
// finished morphing (they lie on the coarser grid) and the coarser one's have not started:
// both edges are the same samples, joined without a gap.
TEST(TerrainLod, NeighboursDifferByOneLevelAndMeetFullyMorphed) {
  const Terrain terrain = lod_landscape(1025);
  const TerrainLodTree tree(terrain);
  const glm::dvec2 spacing = terrain.size_m / glm::dvec2(tree.quads());
  int boundaries = 0;
  for (const glm::vec3 eye : kEyes) {
    const std::vector<TerrainLodPatch> patches = tree.select(view_from(eye));
    int overlaps = 0;
    const std::vector<int> owner = patch_of_quad(tree, patches, &overlaps);
    const glm::ivec2 quads = tree.quads();
    const auto check_edge = [&](int a, int b, int i, int j) {
      const TerrainLodPatch& pa = patches[static_cast<size_t>(a)];
      const TerrainLodPatch& pb = patches[static_cast<size_t>(b)];
      if (pa.level == pb.level) return;
      ASSERT_EQ(std::abs(pa.level - pb.level), 1) << "eye " << eye.x << "," << eye.z;
      const TerrainLodPatch& finer = pa.level < pb.level ? pa : pb;
      const TerrainLodPatch& coarser = pa.level < pb.level ? pb : pa;
      // The shared corner sample (i, j), where the vertex shader puts it.
      const glm::vec3 p(static_cast<float>(i * spacing.x),
                        static_cast<float>(terrain.sample_height_m(i, j)),
                        static_cast<float>(j * spacing.y));
      const float d = glm::length(p - eye);
      EXPECT_GE(d, finer.morph_end_m) << "finer patch not fully morphed at " << i << "," << j;
      EXPECT_LE(d, coarser.morph_start_m) << "coarser patch morphing at " << i << "," << j;
      ++boundaries;
    };
    for (int j = 0; j < quads.y; ++j) {
      for (int i = 0; i < quads.x; ++i) {
        const int here = owner[static_cast<size_t>(j) * quads.x + i];
        if (i + 1 < quads.x)
          check_edge(here, owner[static_cast<size_t>(j) * quads.x + i + 1], i + 1, j);
        if (j + 1 < quads.y)
          check_edge(here, owner[static_cast<size_t>(j + 1) * quads.x + i], i, j + 1);
      }
    }
  }
  EXPECT_GT(boundaries, 0);  // the views do cross levels
}

// Every patch is drawn no nearer than the distance at which its level's height error
// projects to the error bound, and starts morphing to the next level no nearer than where
// that level's does.
TEST(TerrainLod, EveryPatchIsWithinTheErrorBound) {
  const TerrainLodTree tree(lod_landscape(1025));
  ASSERT_GE(tree.levels(), 5);
  for (int level = 1; level < tree.levels(); ++level)
    EXPECT_GE(tree.level_error_m(level), tree.level_error_m(level - 1));
  EXPECT_GT(tree.level_error_m(1), 0.0);
  for (const double error_px : {0.5, 1.5, 4.0}) {
    for (const glm::vec3 eye : kEyes) {
      const TerrainLodView view = view_from(eye, error_px);
      const auto projected_px = [&](int level, double distance_m) {
        return tree.level_error_m(level) * view.pixels_per_unit_slope / distance_m;
      };
      for (const TerrainLodPatch& patch : tree.select(view)) {
        const TerrainLodBox box = tree.bounds(patch);
        const glm::vec3 d = glm::max(glm::max(box.min_m - eye, eye - box.max_m), glm::vec3(0.0f));
        const double nearest_m = glm::length(d);
        if (patch.level > 0) {
          EXPECT_LE(projected_px(patch.level, nearest_m), error_px * 1.001);
        }
        if (patch.level + 1 < tree.levels()) {
          EXPECT_LE(projected_px(patch.level + 1, patch.morph_start_m), error_px * 1.001);
        }
      }
    }
  }
}

TEST(TerrainLod, TrianglesFollowTheErrorBoundNotTheTerrainSize) {
  const glm::vec3 eye(1024.0f, 160.0f, 700.0f);
  std::map<int, size_t> triangles;
  for (int samples : {257, 513, 1025, 2049}) {
    const TerrainLodTree tree(lod_landscape(samples));
    triangles[samples] = terrain_lod_triangles(tree.select(view_from(eye)));
    // Far below drawing every quad.
    if (samples >= 1025) {
      EXPECT_LT(triangles[samples], static_cast<size_t>(samples - 1) * (samples - 1) * 2 / 8);
    }
  }
  // Sixteen times the samples, about the same triangles.
  EXPECT_LE(triangles[2049], triangles[513] * 3 / 2) << triangles[513] << " vs " << triangles[2049];
  // A looser bound draws fewer triangles.
  const TerrainLodTree tree(lod_landscape(1025));
  EXPECT_LT(terrain_lod_triangles(tree.select(view_from(eye, 6.0))),
            terrain_lod_triangles(tree.select(view_from(eye, 1.5))));
}

TEST(TerrainLod, NodesTheViewRejectsAreLeftOut) {
  const TerrainLodTree tree(lod_landscape(513));
  const TerrainLodView view = view_from({1024.0f, 160.0f, 1024.0f});
  // Keep only what lies west of x = 950 m.
  const auto west = [](const TerrainLodBox& box) { return box.min_m.x < 950.0f; };
  const std::vector<TerrainLodPatch> all = tree.select(view);
  const std::vector<TerrainLodPatch> kept = tree.select(view, west);
  EXPECT_LT(kept.size(), all.size());
  for (const TerrainLodPatch& patch : kept)
    EXPECT_LT(tree.bounds(patch).min_m.x, 950.0f);
}

}  // namespace
}  // namespace tarn
