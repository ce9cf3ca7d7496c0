#include "reflect/occlusion.h"

#include <algorithm>
#include <cmath>

#include "level/level_schema.h"
#include "level/terrain_grid.h"
#include "level/water_bounds.h"
#include "reflect/view_geometry.h"

namespace tarn::reflect {

namespace {

// k evenly spread sample indices from lo to hi inclusive, without repeats.
std::vector<int> spread(int lo, int hi, int k) {
  std::vector<int> out;
  for (int n = 0; n < k; ++n) {
    const int v =
        lo + static_cast<int>(std::lround(static_cast<double>(hi - lo) * n / std::max(k - 1, 1)));
    if (out.empty() || out.back() != v) out.push_back(v);
  }
  return out;
}

bool in_clip(const glm::mat4& view_projection, glm::vec3 p) {
  const glm::vec4 c = view_projection * glm::vec4(p, 1.0f);
  return c.w > 0.0f && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w;
}

}  // namespace

OcclusionEstimate::OcclusionEstimate(const Level& level,
                                     std::span<const ReflectiveSurface> surfaces) {
  const Terrain& terrain = level.terrain;
  samples_x_ = terrain.heightmap.width;
  samples_z_ = terrain.heightmap.height;
  spacing_m_ = sample_spacing_m(terrain);
  heights_m_.resize(static_cast<size_t>(samples_x_) * samples_z_);
  for (int j = 0; j < samples_z_; ++j) {
    for (int i = 0; i < samples_x_; ++i)
      heights_m_[static_cast<size_t>(j) * samples_x_ + i] =
          static_cast<float>(terrain.sample_height_m(i, j));
  }

  // The pyramid: level 0 holds each cell's corner min and max, each level above the min and
  // max of up to 2 x 2 cells below, up to one cell.
  PyramidLevel cells;
  cells.width = std::max(samples_x_ - 1, 1);
  cells.height = std::max(samples_z_ - 1, 1);
  cells.min_m.resize(static_cast<size_t>(cells.width) * cells.height);
  cells.max_m.resize(cells.min_m.size());
  for (int j = 0; j < cells.height; ++j) {
    for (int i = 0; i < cells.width; ++i) {
      float lo = heights_m_[static_cast<size_t>(j) * samples_x_ + i], hi = lo;
      for (int dj = 0; dj <= 1; ++dj) {
        for (int di = 0; di <= 1; ++di) {
          const int si = std::min(i + di, samples_x_ - 1), sj = std::min(j + dj, samples_z_ - 1);
          const float h = heights_m_[static_cast<size_t>(sj) * samples_x_ + si];
          lo = std::min(lo, h);
          hi = std::max(hi, h);
        }
      }
      cells.min_m[static_cast<size_t>(j) * cells.width + i] = lo;
      cells.max_m[static_cast<size_t>(j) * cells.width + i] = hi;
    }
  }
  pyramid_.push_back(std::move(cells));
  while (pyramid_.back().width > 1 || pyramid_.back().height > 1) {
    const PyramidLevel& below = pyramid_.back();
    PyramidLevel up;
    up.width = (below.width + 1) / 2;
    up.height = (below.height + 1) / 2;
    up.min_m.assign(static_cast<size_t>(up.width) * up.height, 1e30f);
    up.max_m.assign(up.min_m.size(), -1e30f);
    for (int j = 0; j < below.height; ++j) {
      for (int i = 0; i < below.width; ++i) {
        const size_t from = static_cast<size_t>(j) * below.width + i;
        const size_t to = static_cast<size_t>(j / 2) * up.width + i / 2;
        up.min_m[to] = std::min(up.min_m[to], below.min_m[from]);
        up.max_m[to] = std::max(up.max_m[to], below.max_m[from]);
      }
    }
    pyramid_.push_back(std::move(up));
  }

  // Each surface's points over its painted bounds, found in one pass over the mask for all of
  // them (a pass per surface made a level of many small surfaces slow to open).
  const WaterMask& mask = level.water.mask;
  std::vector<MaskBounds> bounds_by_id(static_cast<size_t>(schema::kMaxSurfaceId) + 1);
  for (const MaskBounds& b : painted_bounds(level.water)) {
    if (b.id >= 1 && b.id <= schema::kMaxSurfaceId) bounds_by_id[static_cast<size_t>(b.id)] = b;
  }
  for (const ReflectiveSurface& s : surfaces) {
    SurfaceGrid grid;
    grid.bounds = {glm::min(s.bounds_min_m, s.bounds_max_m),
                   glm::max(s.bounds_min_m, s.bounds_max_m)};
    grid.plane = s.plane;
    const MaskBounds b = s.id >= 1 && s.id <= schema::kMaxSurfaceId
                             ? bounds_by_id[static_cast<size_t>(s.id)]
                             : MaskBounds{s.id};
    if (!b.empty()) {
      const float level_m = -s.plane.w / std::max(s.plane.y, 1e-6f);
      for (int j : spread(b.min_j, b.max_j, kOcclusionGrid)) {
        for (int i : spread(b.min_i, b.max_i, kOcclusionGrid)) {
          const glm::dvec2 xz = sample_position_m(terrain, i, j);
          grid.points.push_back(
              {glm::vec3(static_cast<float>(xz.x), level_m, static_cast<float>(xz.y)),
               mask.at(i, j) == s.id});
        }
      }
    }
    grids_.push_back(std::move(grid));
  }
}

double OcclusionEstimate::height_m(double gx, double gz) const {
  gx = std::clamp(gx, 0.0, static_cast<double>(samples_x_ - 1));
  gz = std::clamp(gz, 0.0, static_cast<double>(samples_z_ - 1));
  const int i = std::min(static_cast<int>(gx), std::max(samples_x_ - 2, 0));
  const int j = std::min(static_cast<int>(gz), std::max(samples_z_ - 2, 0));
  const int i1 = std::min(i + 1, samples_x_ - 1), j1 = std::min(j + 1, samples_z_ - 1);
  const double fx = gx - i, fz = gz - j;
  auto h = [&](int a, int b) {
    return static_cast<double>(heights_m_[static_cast<size_t>(b) * samples_x_ + a]);
  };
  return (h(i, j) * (1 - fx) + h(i1, j) * fx) * (1 - fz) +
         (h(i, j1) * (1 - fx) + h(i1, j1) * fx) * fz;
}

// Whether the segment from_g + t (to_g - from_g), t in [t0, t1], passes under the terrain
// within cell (ci, cj) of pyramid level `level`. Grid coordinates: x and z in samples, y in m.
bool OcclusionEstimate::hides(size_t level, int ci, int cj, glm::dvec3 from_g, glm::dvec3 to_g,
                              double t0, double t1) const {
  const PyramidLevel& l = pyramid_[level];
  if (ci >= l.width || cj >= l.height) return false;
  const double span = std::ldexp(1.0, static_cast<int>(level));
  const double x0 = ci * span, x1 = std::min((ci + 1) * span, static_cast<double>(samples_x_ - 1));
  const double z0 = cj * span, z1 = std::min((cj + 1) * span, static_cast<double>(samples_z_ - 1));
  const glm::dvec3 d = to_g - from_g;
  // Clip [t0, t1] to the cell's rectangle (slabs in x and z).
  auto clip = [&](double origin, double dir, double lo, double hi) {
    if (std::abs(dir) < 1e-12) return origin >= lo && origin <= hi;
    double ta = (lo - origin) / dir, tb = (hi - origin) / dir;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    return t0 <= t1;
  };
  if (!clip(from_g.x, d.x, x0, x1) || !clip(from_g.z, d.z, z0, z1)) return false;
  const double ya = from_g.y + t0 * d.y, yb = from_g.y + t1 * d.y;
  const size_t k = static_cast<size_t>(cj) * l.width + ci;
  if (std::min(ya, yb) > l.max_m[k]) return false;
  if (std::max(ya, yb) < l.min_m[k]) return true;
  if (level == 0) {
    for (double t : {t0, 0.5 * (t0 + t1), t1}) {
      const glm::dvec3 p = from_g + t * d;
      if (p.y < height_m(p.x, p.z)) return true;
    }
    return false;
  }
  for (int dj = 0; dj <= 1; ++dj) {
    for (int di = 0; di <= 1; ++di) {
      if (hides(level - 1, 2 * ci + di, 2 * cj + dj, from_g, to_g, t0, t1)) return true;
    }
  }
  return false;
}

bool OcclusionEstimate::terrain_hides(glm::vec3 from_m, glm::vec3 to_m, double skip_last_m) const {
  if (pyramid_.empty() || samples_x_ < 2 || samples_z_ < 2) return false;
  const glm::dvec3 from_g(from_m.x / spacing_m_.x, from_m.y, from_m.z / spacing_m_.y);
  const glm::dvec3 to_g(to_m.x / spacing_m_.x, to_m.y, to_m.z / spacing_m_.y);
  const double length_m = glm::length(glm::dvec2(to_m.x - from_m.x, to_m.z - from_m.z));
  const double t_end = length_m > skip_last_m ? 1.0 - skip_last_m / length_m : 0.0;
  if (t_end <= 0.0) return false;
  return hides(pyramid_.size() - 1, 0, 0, from_g, to_g, 0.0, t_end);
}

std::vector<double> OcclusionEstimate::visible_px(const CameraState& camera,
                                                  glm::ivec2 view_px) const {
  const glm::mat4 view_projection = camera.view_projection();
  const std::array<glm::vec4, 6> frustum = frustum_planes(view_projection);
  const double pixels = static_cast<double>(std::max(view_px.x, 0)) * std::max(view_px.y, 0);
  // The water point's own cell and the one before it hold the pond's shore: left out.
  const double skip_m = 1.5 * std::max(spacing_m_.x, spacing_m_.y);
  std::vector<double> out;
  out.reserve(grids_.size());
  for (const SurfaceGrid& grid : grids_) {
    if (grid.points.empty() || height_above_plane_m(grid.plane, camera.position_m) <= 0.0f ||
        !box_intersects_frustum(frustum, grid.bounds)) {
      out.push_back(0.0);
      continue;
    }
    int in_view = 0, seen = 0, seen_anywhere = 0;
    for (const Point& p : grid.points) {
      const bool inside = in_clip(view_projection, p.position_m);
      in_view += inside ? 1 : 0;
      if (!p.water) continue;
      const bool unhidden = !terrain_hides(camera.position_m, p.position_m, skip_m);
      seen_anywhere += unhidden ? 1 : 0;
      seen += unhidden && inside ? 1 : 0;
    }
    const double box_px =
        static_cast<double>(screen_fraction(view_projection, grid.bounds)) * pixels;
    // A close view may see the bounds between grid points: then the share of all points.
    const double share =
        in_view > 0 ? static_cast<double>(seen) / in_view
                    : static_cast<double>(seen_anywhere) / static_cast<double>(grid.points.size());
    out.push_back(box_px * share);
  }
  return out;
}

}  // namespace tarn::reflect
