#pragma once
// A deterministic CPU estimate of each reflective surface's visible water pixels, from the
// heightmap alone: what the GPU's occlusion queries measure (water pixels that pass the depth
// test in the main pass), for tarn-schedule and tests without a GPU. Same meaning: 0 = no ray
// from the eye reaches the surface's water (behind a hill, off screen or seen from below).
//
// Each surface's painted bounds carry a grid of up to kOcclusionGrid x kOcclusionGrid points
// (nearest mask sample; the ones painted with the surface's id are its water). A frame tests
// each point against the view frustum, and each water point in it with a ray from the eye
// against a min-max pyramid of the terrain (cells of the sample grid, bilinear at the
// finest level; the last cell before the water point is left out so the pond's own shore does
// not hide it). visible_px = the bounds' projected pixels (screen_fraction x view pixels) x
// visible water points / grid points in the frustum. Props and the water of other surfaces do
// not occlude here (the GPU queries count them).

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "level/level.h"
#include "reflect/reflection_scheduler.h"
#include "reflect/view_geometry.h"

namespace tarn::reflect {

inline constexpr int kOcclusionGrid = 12;  // points per side of a surface's sample grid

class OcclusionEstimate {
 public:
  // The terrain's pyramid and each painted surface's sample grid; `surfaces` as
  // reflective_surfaces(level) gives them.
  OcclusionEstimate(const Level& level, std::span<const ReflectiveSurface> surfaces);

  // Visible water pixels of each surface (in `surfaces` order, as given to the constructor) for
  // a camera drawing view_px pixels.
  std::vector<double> visible_px(const CameraState& camera, glm::ivec2 view_px) const;

  // Whether the terrain hides world point `to_m` from `from_m` (the segment between them
  // passes under the terrain somewhere before the last `skip_last_m` metres, measured in xz).
  bool terrain_hides(glm::vec3 from_m, glm::vec3 to_m, double skip_last_m = 0.0) const;

 private:
  struct Point {
    glm::vec3 position_m{0.0f};
    bool water = false;
  };
  struct SurfaceGrid {
    Box bounds;
    glm::vec4 plane{0.0f};
    std::vector<Point> points;
  };
  struct PyramidLevel {
    int width = 0, height = 0;  // cells at this level
    std::vector<float> min_m, max_m;
  };
  bool hides(size_t level, int ci, int cj, glm::dvec3 from_g, glm::dvec3 to_g, double t0,
             double t1) const;
  double height_m(double gx, double gz) const;  // bilinear, in sample-grid coordinates

  int samples_x_ = 0, samples_z_ = 0;
  std::vector<float> heights_m_;  // the terrain's samples in world metres, row-major
  glm::dvec2 spacing_m_{1.0};
  std::vector<PyramidLevel> pyramid_;  // [0] = the finest cells
  std::vector<SurfaceGrid> grids_;
};

}  // namespace tarn::reflect
