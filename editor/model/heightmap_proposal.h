#pragma once
// What File > New from heightmap proposes for an image, from the image itself rather than a
// fixed 512 m and 0-80 m: the terrain's size from its samples and a cell size (the samples lie
// on both edges, so W samples span W - 1 cells), and the heights of black and white from the
// values it holds. The dialog shows both and the user may change them before Create.
//
// The heights, by what the samples are:
//  - float or half samples with a value outside [0, 1] are heights in metres, as GIS elevation
//    models and many terrain tools write them: black 0 m, white 1 m, so a sample's height is
//    its value;
//  - 8/16-bit samples (and floats within [0, 1]) are normalised with no unit: the lowest sample
//    becomes 0 m and the highest kReliefPerSide of the terrain's longer side above it (a
//    512 m terrain rises 64 m, the relief of the Twin Lakes sample level). An image spanning
//    less than 1/256 of its scale (one value: no relief) is stretched as if it spanned 1/256,
//    and black and white always stay inside schema::kHeightRangeM.

#include <string>

#include <glm/glm.hpp>

#include "level/level.h"
#include "level/level_schema.h"

namespace tarn::editor {

inline constexpr double kDefaultNewCellM = 1.0;  // one sample a metre
// Cell sizes the dialog takes; the terrain's size must stay in schema::kTerrainSizeRangeM too.
inline constexpr schema::Range kNewCellRangeM{0.01, 1000.0};
// The proposed relief of a normalised image, as a share of the terrain's longer side.
inline constexpr double kReliefPerSide = 1.0 / 8.0;

struct HeightmapProposal {
  int width_samples = 0;
  int height_samples = 0;
  double cell_m = kDefaultNewCellM;
  glm::dvec2 size_m{0.0};    // (W - 1, H - 1) cells of cell_m
  glm::dvec2 height_m{0.0};  // terrain.height_m: the heights of sample values 0 and 1
  float lowest_value = 0.0f;
  float highest_value = 0.0f;
  bool values_are_metres = false;

  // "257 × 257 samples, 2.0 m apart = 512 × 512 m"
  std::string size_text() const;
  // "values 0.100-0.918 of full scale: ground 0.0-64.0 m" or "values are heights: 12.3-87.5 m"
  std::string height_text() const;
};

// The proposal for `heightmap` (as read_heightmap reads it) at `cell_m` metres a cell.
HeightmapProposal propose_new_level(const Heightmap& heightmap, double cell_m);
// The same image at another cell size: the size follows, the heights are kept (the user may have
// changed them).
HeightmapProposal with_cell_size(HeightmapProposal proposal, double cell_m);

}  // namespace tarn::editor
