#pragma once
// Disturbances that objects and clicks put into the water.
//
// - Ripple particles (2007 thesis, "Particle-Based Disturbances"): an expanding ring that
//   decays exponentially and is removed once it has faded. A point moving faster than the
//   rings spread leaves a trail of them that forms a V-shaped wake. Particles are an
//   analytic layer added on top of the simulated heights, as in the thesis.
// - Footprint pushes (the thesis's "interaction image"): an object's submerged footprint
//   with its lowest and highest point and its velocity pushes simulated water down inside
//   and up just ahead of it, conserving volume, so the simulation carries the waves away.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "sim/height_field.h"

namespace tarn::sim {

struct Ripple {
  glm::vec2 centre_m{0.0f};
  double born_s = 0.0;
  float amplitude_m = 0.05f;
  float speed_m_s = 2.0f;  // ring radius growth
  float decay_s = 1.5f;    // e-folding time of the amplitude
  float width_m = 1.5f;    // crest-to-edge width of the ring
};

class RippleLayer {
 public:
  void add(const Ripple& ripple) { ripples_.push_back(ripple); }
  // A point moving from `from_m` at t0_s to `to_m` at t1_s drops a ripple every spacing_m.
  void add_wake(glm::vec2 from_m, glm::vec2 to_m, double t0_s, double t1_s, const Ripple& style,
                float spacing_m = 1.0f);
  // Forgets ripples that have faded below 0.1 mm.
  void expire(double now_s);

  float height_at(glm::vec2 point_m, double now_s) const;
  // Adds the ripples' heights at now_s into `heights`, a grid with the field's geometry.
  void accumulate(const HeightField& geometry, std::span<float> heights, double now_s) const;
  size_t size() const { return ripples_.size(); }
  std::span<const Ripple> ripples() const { return ripples_; }

 private:
  std::vector<Ripple> ripples_;
};

struct Footprint {
  glm::vec2 centre_m{0.0f};
  glm::vec2 half_size_m{1.0f};  // a rectangle...
  float yaw_rad = 0.0f;         // ...turned by yaw about +Y
  float bottom_m = -0.5f;       // lowest point of the object, relative to the still level
  float top_m = 0.5f;           // highest point
  glm::vec3 velocity_m_s{0.0f};
};

// The cells (inclusive, the outer ring left out) a footprint may change on a grid of
// `width` x `height` cells `cell_m` apart with cell (0, 0) at origin_m: its rectangle and the
// rim round it. Empty (i0 > i1 or j0 > j1) when it misses the grid.
struct FootprintCells {
  int i0 = 0, j0 = 0, i1 = -1, j1 = -1;
  bool empty() const { return i0 > i1 || j0 > j1; }
};
FootprintCells footprint_cells(glm::vec2 origin_m, float cell_m, int width, int height,
                               const Footprint& footprint);

// Pushes the water in `field` for one step of dt_s (see the header comment). The GPU's
// wave_footprint.comp does the same on a GPU surface's heights.
void apply_footprint(HeightField& field, const Footprint& footprint, float dt_s);

}  // namespace tarn::sim
