#include "level/shore_field.h"

#include <cmath>
#include <limits>

namespace tarn {

namespace {

// The squared-distance transform of one line of n samples spaced `spacing_m` apart:
// out[q] = min over p of ((q - p) spacing)^2 + f[p], and nearest[q] the p attaining it. f is
// +inf where a line holds no site. Felzenszwalb and Huttenlocher's lower envelope of parabolas.
void transform_line(const std::vector<double>& f, double spacing_m, std::vector<double>& out,
                    std::vector<int>& nearest, std::vector<int>& hull,
                    std::vector<double>& bounds) {
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  const double s2 = spacing_m * spacing_m;
  // Where the parabolas of sites p and q (p < q) cross, in sample units.
  const auto crossing = [&](int p, int q) {
    return ((f[q] + s2 * q * q) - (f[p] + s2 * p * p)) / (2.0 * s2 * (q - p));
  };
  int k = -1;  // the last parabola of the envelope
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    double s = -inf;
    while (k >= 0 && (s = crossing(hull[k], q)) <= bounds[k])
      --k;
    ++k;
    hull[k] = q;
    bounds[k] = k == 0 ? -inf : s;
  }
  if (k < 0) {
    out.assign(n, inf);
    nearest.assign(n, -1);
    return;
  }
  int at = 0;
  for (int q = 0; q < n; ++q) {
    while (at < k && bounds[at + 1] < q)
      ++at;
    const int p = hull[at];
    out[q] = s2 * (q - p) * (q - p) + f[p];
    nearest[q] = p;
  }
}

}  // namespace

ShoreField compute_shore_field(const Terrain& terrain, const Water& water) {
  ShoreField field;
  const int w = terrain.heightmap.width, h = terrain.heightmap.height;
  field.width = w;
  field.height = h;
  const size_t count = static_cast<size_t>(w) * h;
  field.distance_m.assign(count, kNoShoreM);
  field.level_m.assign(count, -kNoShoreM);
  if (w < 2 || h < 2) return field;
  const bool has_mask = water.mask.width == w && water.mask.height == h;
  const double spacing_x_m = terrain.size_m.x / (w - 1), spacing_z_m = terrain.size_m.y / (h - 1);

  // The wet samples' levels (NaN where dry).
  std::vector<double> wet_level(count, std::nan(""));
  if (has_mask) {
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const uint16_t id = water.mask.at(i, j);
        if (id == 0) continue;
        const WaterSurface* surface = water.find(id);
        if (surface && terrain.sample_height_m(i, j) < surface->level_m)
          wet_level[static_cast<size_t>(j) * w + i] = surface->level_m;
      }
    }
  }

  const double inf = std::numeric_limits<double>::infinity();
  // Pass 1, along z in each column: squared distance to the column's nearest wet sample, and
  // which row it is in.
  std::vector<double> column_d2(count), f(h), out(h);
  std::vector<int> column_row(count), nearest(h), hull(std::max(w, h));
  std::vector<double> bounds(std::max(w, h));
  for (int i = 0; i < w; ++i) {
    for (int j = 0; j < h; ++j)
      f[j] = std::isnan(wet_level[static_cast<size_t>(j) * w + i]) ? inf : 0.0;
    transform_line(f, spacing_z_m, out, nearest, hull, bounds);
    for (int j = 0; j < h; ++j) {
      column_d2[static_cast<size_t>(j) * w + i] = out[j];
      column_row[static_cast<size_t>(j) * w + i] = nearest[j];
    }
  }
  // Pass 2, along x in each row over the columns' results: the nearest wet sample of all.
  f.resize(w);
  out.resize(w);
  nearest.resize(w);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i)
      f[i] = column_d2[static_cast<size_t>(j) * w + i];
    transform_line(f, spacing_x_m, out, nearest, hull, bounds);
    for (int i = 0; i < w; ++i) {
      if (nearest[i] < 0) continue;
      const size_t at = static_cast<size_t>(j) * w + i;
      const int site_i = nearest[i];
      const int site_j = column_row[static_cast<size_t>(j) * w + site_i];
      field.distance_m[at] = static_cast<float>(std::sqrt(out[i]));
      field.level_m[at] = static_cast<float>(wet_level[static_cast<size_t>(site_j) * w + site_i]);
    }
  }
  return field;
}

}  // namespace tarn
