#pragma once
// The terrain view: contour lines and slope shading over the editor's viewport, so hollows,
// passes and steep ground can be read before filling or painting. What is drawn and at which
// interval is decided here; the mask overlay (editor/ui/mask_overlay.cpp) only draws it.
// Pure: no GL, no ImGui.

#include <glm/glm.hpp>

namespace tarn::editor {

struct TerrainView {
  // Every fifth contour line is drawn stronger, as on a topographic map.
  static constexpr int kMajorContourEvery = 5;
  // Slope shading reaches full colour at this slope from the horizontal (steeper stays full).
  static constexpr double kFullSlopeDeg = 45.0;

  bool on = false;                  // the C key / View > Terrain view
  bool contours = true;             // within the view: contour lines ...
  bool slope_shading = true;        // ... and slope shading
  double contour_interval_m = 1.0;  // heights between lines; kContourIntervalRangeM (controls.h)
};

// A round interval for a terrain whose heights span `height_range_m` (min, max metres): 1, 2 or
// 5 times a power of ten, the smallest giving at most about 25 lines over the range, within
// kContourIntervalRangeM. A flat terrain gets 1 m.
double default_contour_interval_m(glm::dvec2 height_range_m);

}  // namespace tarn::editor
