#pragma once
// One water surface's simulation domain: a grid of cells with a height offset u (metres
// above the still level), a vertical velocity v (m/s) and a pinned flag. Pinned cells hold
// u = v = 0 and are where waves reflect: dry land, shores, obstacles, and always the grid's
// outer ring (so the stencils never leave the grid).

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "sim/sim_params.h"

namespace tarn::sim {

class ThreadPool;

// The cells a drop touches, in grid units: its centre, its radius (at least half a cell) and
// the inclusive box of cells around it, clipped to the grid (empty when wholly outside).
// Shared by the CPU and GPU drops so both touch exactly the same cells.
struct DropCells {
  glm::vec2 centre_cells{0.0f};
  float radius_cells = 0.0f;
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
  bool empty() const { return i1 < i0 || j1 < j0; }
};
DropCells drop_cells(glm::vec2 origin_m, float cell_m, int width, int height, glm::vec2 point_m,
                     float radius_m);

// The value of a row-major width x height field (each >= 2) at grid point (gx, gz), bilinear
// between the four cells around it; a point off the grid reads the nearest point of its outer
// ring. The flow's advection samples u and v with it (wave_advect.comp does the same sums).
float bilinear_cells(const float* field, int width, int height, float gx, float gz);

class HeightField {
 public:
  // A width x height grid (each >= 3) whose cell (i, j) centre lies at
  // origin_m + (i, j) * params.cell_m in world x/z. Params must be valid (see validate()).
  static Result<HeightField> create(int width, int height, const SimParams& params,
                                    glm::vec2 origin_m = glm::vec2(0.0f));

  int width() const { return width_; }
  int height() const { return height_; }
  const SimParams& params() const { return params_; }
  glm::vec2 origin_m() const { return origin_m_; }

  // Row-major, width * height, row j = grid row j.
  std::span<const float> heights() const { return u_; }
  std::span<float> heights() { return u_; }
  std::span<const float> velocities() const { return v_; }
  std::span<const uint8_t> pinned() const { return pinned_; }

  bool is_pinned(int i, int j) const { return pinned_[index(i, j)] != 0; }
  // Pins or frees a cell; the outer ring stays pinned whatever is asked. Pinning zeroes it.
  void set_pinned(int i, int j, bool pinned);

  // The water's current (x, z per cell in m/s, row-major like heights()): the level's flow map
  // under the surface. Each step() ends by carrying the field along it (semi-Lagrangian
  // advection, advect_along_flow). Only free cells of non-zero flow move; an empty span, or
  // one of zeros, leaves every step as it was bit for bit (and costs nothing). Non-finite
  // velocities count as zero. The span must be empty or hold a value per cell.
  void set_flow(std::span<const glm::vec2> velocity_m_s);
  std::span<const glm::vec2> flow() const { return flow_; }
  // Whether any free cell flows (set_pinned may change it).
  bool has_flow();

  // Advances by dt_s, in as many sub-steps as the stability rule needs, then carries the
  // field along the flow by dt_s (when it has any). Rows are shared out over `pool` when one
  // is given; the result is the same bit for bit either way.
  void step(double dt_s, ThreadPool* pool = nullptr);
  int last_substeps() const { return last_substeps_; }
  // `count` steps of dt_s, the same bit for bit as calling step() `count` times; the wave
  // model without flow does them two sub-steps per sweep over memory, which is nearly twice as
  // fast once the grid no longer fits in cache.
  void step_many(double dt_s, int count, ThreadPool* pool = nullptr);

  // Disturbances. A drop adds a smooth bump (cosine profile) of amplitude_m at a world
  // point; pinned cells are left at zero.
  void add_drop(glm::vec2 point_m, float radius_m, float amplitude_m);
  // Adds to u at one cell (tarn-sim's --impulse).
  void add_impulse(int i, int j, float amplitude_m);

  // Bilinear read-back at a world point (x, z); outside the grid the still level (0).
  float height_at(glm::vec2 point_m) const;
  // Unit normal from central differences (2007 eq. 9), bilinearly interpolated.
  glm::vec3 normal_at(glm::vec2 point_m) const;

  // Sum over free cells of 0.5 v^2 - 0.5 (c/h)^2 u L(u), L the 9-point operator (per unit mass):
  // the quantity damping removes and the undamped wave model keeps nearly constant.
  double energy() const;
  // Bytes the field holds on the heap (its state, masks, runs and scratch), for reports.
  size_t memory_bytes() const;

 private:
  HeightField(int width, int height, const SimParams& params, glm::vec2 origin_m);
  size_t index(int i, int j) const { return static_cast<size_t>(j) * width_ + i; }
  void substep(float dt_s, ThreadPool* pool);
  void rebuild_runs();
  void wave_two_substeps(float dt_s, ThreadPool* pool);
  void rebuild_flowing_cells();
  void advect_along_flow(float dt_s, ThreadPool* pool);

  int width_;
  int height_;
  SimParams params_;
  glm::vec2 origin_m_;
  std::vector<float> u_, v_;
  std::vector<float> u_next_, v_next_;
  std::vector<uint8_t> pinned_;
  std::vector<float> free_;  // 1 for free cells, 0 for pinned: branch-free masking
  // Free cells of each row as [begin, end) runs: the wave step visits only these.
  std::vector<std::pair<int, int>> runs_;
  std::vector<size_t> run_start_;  // runs of row j: runs_[run_start_[j] .. run_start_[j + 1])
  bool runs_dirty_ = true;
  std::vector<std::vector<float>> band_scratch_;  // per thread band, for wave_two_substeps
  std::vector<glm::vec2> flow_;                   // m/s per cell, or empty: no flow
  std::vector<uint32_t> flowing_cells_;           // free cells of non-zero flow, row-major order
  bool flowing_dirty_ = false;
  std::vector<float> advected_;  // u then v of each flowing cell, for advect_along_flow
  int last_substeps_ = 0;
};

}  // namespace tarn::sim
