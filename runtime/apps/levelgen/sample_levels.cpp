#include "apps/levelgen/sample_levels.h"

#include "apps/levelgen/sample_props.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/integer_hash.h"
#include "level/camera_path.h"

namespace tarn::levelgen {
namespace {

// ---- Deterministic noise ------------------------------------------------------------------
// Integer hashing plus + - * / floor and sqrt only: IEEE 754 specifies all of them exactly, so
// the images come out as the same bytes on every machine (a libm sin or exp may differ in its
// last bit between platforms, and one bit can move a uint16 sample).

uint32_t hash_lattice(int i, int j, uint32_t seed) {
  uint32_t h = mix_bits(seed ^ 0x9e3779b9U);
  h = mix_bits(h ^ static_cast<uint32_t>(i));
  return mix_bits(h ^ (static_cast<uint32_t>(j) * 0x85ebca6bU));
}

double mix(double a, double b, double t) {
  return a + (b - a) * t;
}

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Perlin's quintic fade: zero first and second derivatives at the lattice points, so octaves
// show no creases along the grid lines.
double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// Gradient (Perlin-style) noise on the unit lattice, roughly in [-1, 1].
double gradient_noise(double x, double z, uint32_t seed) {
  constexpr double kDiagonal = 0.70710678118654752;
  constexpr double kGradients[8][2] = {{1.0, 0.0},
                                       {-1.0, 0.0},
                                       {0.0, 1.0},
                                       {0.0, -1.0},
                                       {kDiagonal, kDiagonal},
                                       {-kDiagonal, kDiagonal},
                                       {kDiagonal, -kDiagonal},
                                       {-kDiagonal, -kDiagonal}};
  const double floor_x = std::floor(x);
  const double floor_z = std::floor(z);
  const int i = static_cast<int>(floor_x);
  const int j = static_cast<int>(floor_z);
  const double dx = x - floor_x;
  const double dz = z - floor_z;
  auto corner = [&](int di, int dj) {
    const double* g = kGradients[hash_lattice(i + di, j + dj, seed) & 7U];
    return g[0] * (dx - di) + g[1] * (dz - dj);
  };
  const double u = fade(dx);
  const double v = fade(dz);
  // The raw range is about +-0.7; scale it to about +-1.
  return 1.4 * mix(mix(corner(0, 0), corner(1, 0), u), mix(corner(0, 1), corner(1, 1), u), v);
}

// Fractal sum of gradient noise; the first octave has `amplitude_m` and `wavelength_m`, each
// further one half the amplitude and half the wavelength.
struct Fbm {
  double wavelength_m = 100.0;
  double amplitude_m = 1.0;
  int octaves = 4;
  uint32_t seed = 0;
};

double fbm_m(const Fbm& fbm, double x_m, double z_m) {
  double sum_m = 0.0;
  double amplitude_m = fbm.amplitude_m;
  double frequency = 1.0 / fbm.wavelength_m;
  for (int octave = 0; octave < fbm.octaves; ++octave) {
    // A per-octave seed and offset keep the lattices of successive octaves from lining up.
    const uint32_t seed = fbm.seed + static_cast<uint32_t>(octave) * 101U;
    sum_m += amplitude_m * gradient_noise(x_m * frequency + 17.31 * octave,
                                          z_m * frequency - 9.73 * octave, seed);
    amplitude_m *= 0.5;
    frequency *= 2.0;
  }
  return sum_m;
}

// Rounding to 1/steps_per_m: dividing the integer count by steps_per_m (one correctly rounded
// division) gives the double closest to the decimal, so 51.65 is saved as "51.65".
double round_to_steps(double value_m, double steps_per_m) {
  return std::round(value_m * steps_per_m) / steps_per_m;
}
double floor_to_steps(double value_m, double steps_per_m) {
  return std::floor(value_m * steps_per_m) / steps_per_m;
}

// ---- Height grid --------------------------------------------------------------------------

// Inclusive range of sample indices.
struct SampleBox {
  int i0 = 0;
  int j0 = 0;
  int i1 = -1;
  int j1 = -1;
};

// Terrain heights in metres on the heightmap's sample grid, worked on in double before they
// are normalised into the heightmap.
class HeightGrid {
 public:
  HeightGrid(glm::dvec2 size_m, int width, int height)
      : size_m_(size_m),
        width_(width),
        height_(height),
        heights_m_(static_cast<size_t>(width) * height, 0.0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  glm::dvec2 size_m() const { return size_m_; }
  // Sample (i, j) lies at x = i * size_x / (width - 1), z = j * size_z / (height - 1).
  glm::dvec2 position_m(int i, int j) const {
    return {i * size_m_.x / (width_ - 1), j * size_m_.y / (height_ - 1)};
  }
  double& at_m(int i, int j) { return heights_m_[index(i, j)]; }
  double at_m(int i, int j) const { return heights_m_[index(i, j)]; }
  size_t index(int i, int j) const { return static_cast<size_t>(j) * width_ + i; }

  // The samples whose positions lie within `radius_m` (per axis) of `centre_m`, clipped to
  // the grid.
  SampleBox box_around(glm::dvec2 centre_m, glm::dvec2 radius_m) const {
    const glm::dvec2 spacing_m = size_m_ / glm::dvec2(width_ - 1, height_ - 1);
    const glm::dvec2 lo = glm::ceil((centre_m - radius_m) / spacing_m);
    const glm::dvec2 hi = glm::floor((centre_m + radius_m) / spacing_m);
    return {std::max(0, static_cast<int>(lo.x)), std::max(0, static_cast<int>(lo.y)),
            std::min(width_ - 1, static_cast<int>(hi.x)),
            std::min(height_ - 1, static_cast<int>(hi.y))};
  }
  glm::ivec2 nearest_sample(glm::dvec2 p_m) const {
    const glm::dvec2 spacing_m = size_m_ / glm::dvec2(width_ - 1, height_ - 1);
    const glm::dvec2 ij = glm::round(p_m / spacing_m);
    return {std::clamp(static_cast<int>(ij.x), 0, width_ - 1),
            std::clamp(static_cast<int>(ij.y), 0, height_ - 1)};
  }

 private:
  glm::dvec2 size_m_;
  int width_;
  int height_;
  std::vector<double> heights_m_;
};

template <typename HeightFn>
HeightGrid make_height_grid(glm::dvec2 size_m, int width, int height, HeightFn ground_m) {
  HeightGrid grid(size_m, width, height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const glm::dvec2 p = grid.position_m(i, j);
      grid.at_m(i, j) = ground_m(p.x, p.y);
    }
  }
  return grid;
}

// Normalises the heights into a uint16 heightmap, clamped to [0, 1] and rounded to the steps
// the PNG stores (as OpenImageIO reads them back), so the level in memory equals the level
// loaded from disk and the water mask is computed from exactly the heights a loader sees.
Terrain make_terrain(const HeightGrid& grid, glm::dvec2 height_m) {
  Terrain terrain;
  terrain.size_m = grid.size_m();
  terrain.height_m = height_m;
  Heightmap& map = terrain.heightmap;
  map.width = grid.width();
  map.height = grid.height();
  map.format = SampleFormat::kUint16;
  map.values.resize(static_cast<size_t>(map.width) * map.height);
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      const double v =
          std::clamp((grid.at_m(i, j) - height_m.x) / (height_m.y - height_m.x), 0.0, 1.0);
      const auto step = static_cast<uint16_t>(std::lround(v * 65535.0));
      map.values[grid.index(i, j)] = static_cast<float>(step) * (1.0f / 65535.0f);
    }
  }
  return terrain;
}

// ---- Water features -----------------------------------------------------------------------

// One body of water carved into the terrain: a round basin (b_m == a_m) or a channel along
// the segment a_m..b_m. The shore lies `shore_m` from the centre point or line, wobbled by
// noise so shorelines look grown rather than drawn with a compass.
struct WaterFeature {
  WaterSurface surface;  // id, name, fog, sim, reflection; level_m set when carved
  glm::dvec2 a_m{0.0};
  glm::dvec2 b_m{0.0};
  double shore_m = 10.0;
  double wobble = 0.0;  // the shore distance varies by up to this fraction
  double wobble_wavelength_m = 10.0;
  double depth_m = 1.5;  // deepest point below level_m
  double bank_m = 4.0;   // the ring beyond the shore that stays above level_m: the basin's rim
  double reach_m = 1.5;  // how far beyond the bank the feature's neighbourhood extends
  uint32_t seed = 0;

  glm::dvec2 centre_m() const { return 0.5 * (a_m + b_m); }
  // Distances from the shore, in units of shore_m: 1 is the shore, beyond bank_units() dry
  // land of other features may begin, beyond reach_units() the feature owns nothing.
  double bank_units() const { return 1.0 + bank_m / shore_m; }
  double reach_units() const { return 1.0 + (bank_m + reach_m) / shore_m; }
};

glm::dvec2 closest_point_on_segment(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
  const glm::dvec2 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  if (length2 == 0.0) return a;
  return a + ab * std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0);
}

// Distance from p to the feature's centre point or line in units of its (wobbled) shore
// distance: below 1 under water, 1 on the shore.
double shore_units(const WaterFeature& feature, glm::dvec2 p_m) {
  const glm::dvec2 on_line = closest_point_on_segment(feature.a_m, feature.b_m, p_m);
  const glm::dvec2 out = p_m - on_line;
  const double distance_m = glm::length(out);
  if (distance_m == 0.0) return 0.0;
  // The wobble is read at the unwobbled shore point, so it varies around a basin and along a
  // channel but is the same for every sample on one ray from the centre.
  const glm::dvec2 shore_point = on_line + out * (feature.shore_m / distance_m);
  const glm::dvec2 q = shore_point / feature.wobble_wavelength_m;
  const double wobble = feature.wobble * gradient_noise(q.x, q.y, feature.seed);
  return distance_m / (feature.shore_m * (1.0 + wobble));
}

// The samples that can lie within `units` shore units of the feature.
SampleBox feature_box(const HeightGrid& grid, const WaterFeature& feature, double units) {
  const double radius_m = units * feature.shore_m * (1.0 + feature.wobble);
  const glm::dvec2 half_extent = 0.5 * glm::abs(feature.b_m - feature.a_m) + radius_m;
  return grid.box_around(feature.centre_m(), half_extent);
}

template <typename Fn>
void for_each_sample_within(const HeightGrid& grid, const WaterFeature& feature, double units,
                            Fn fn) {
  const SampleBox box = feature_box(grid, feature, units);
  for (int j = box.j0; j <= box.j1; ++j) {
    for (int i = box.i0; i <= box.i1; ++i) {
      const double u = shore_units(feature, grid.position_m(i, j));
      if (u <= units) fn(i, j, u);
    }
  }
}

// Height of the basin's paraboloid: level_m on the shore, level_m - depth_m on the centre
// point or line, rising beyond the shore until it meets the terrain.
double bowl_m(const WaterFeature& feature, double u) {
  return feature.surface.level_m - feature.depth_m * (1.0 - u * u);
}

// Lowers the terrain to the bowl. Beyond the bank the bowl is lifted away smoothly so the
// carve ends without a seam at the edge of the neighbourhood (where it must end, to leave
// other features' ground alone); within the bank it stays above level_m, so the basin is
// closed whatever the terrain does.
void carve_bowl(HeightGrid& grid, const WaterFeature& feature) {
  constexpr double kLiftAway_m = 100.0;
  for_each_sample_within(grid, feature, feature.reach_units(), [&](int i, int j, double u) {
    const double lift_m = kLiftAway_m * smoothstep(feature.bank_units(), feature.reach_units(), u);
    grid.at_m(i, j) = std::min(grid.at_m(i, j), bowl_m(feature, u) + lift_m);
  });
}

// Raises the bank ring to at least level_m + rim_m, fading out by the edge of the
// neighbourhood: a lake whose level is fixed in advance must not spill over a low saddle.
void raise_rim(HeightGrid& grid, const WaterFeature& feature, double rim_m) {
  const double rim_top_m = feature.surface.level_m + rim_m;
  for_each_sample_within(grid, feature, feature.reach_units(), [&](int i, int j, double u) {
    const double keep = smoothstep(feature.bank_units(), feature.reach_units(), u);
    double& h = grid.at_m(i, j);
    h = mix(std::max(h, rim_top_m), h, keep);
  });
}

// The lowest ground on the bank ring: the highest level the basin holds without spilling.
double lowest_bank_m(const HeightGrid& grid, const WaterFeature& feature) {
  double lowest_m = std::numeric_limits<double>::infinity();
  for_each_sample_within(grid, feature, feature.bank_units(), [&](int i, int j, double u) {
    if (u >= 1.0) lowest_m = std::min(lowest_m, grid.at_m(i, j));
  });
  return lowest_m;
}

// Which feature's neighbourhood each sample lies in (-1: none). Neighbourhoods must not
// overlap, so two bodies of water can never merge and no sample belongs to two surfaces.
class Neighbourhoods {
 public:
  explicit Neighbourhoods(const HeightGrid& grid)
      : owner_(static_cast<size_t>(grid.width()) * grid.height(), -1) {}

  void claim(const HeightGrid& grid, const std::vector<WaterFeature>& features, int index) {
    const WaterFeature& feature = features[static_cast<size_t>(index)];
    for_each_sample_within(grid, feature, feature.reach_units(), [&](int i, int j, double) {
      int& owner = owner_[grid.index(i, j)];
      if (owner >= 0 && owner != index) {
        throw std::logic_error(feature.surface.name + " overlaps the neighbourhood of " +
                               features[static_cast<size_t>(owner)].surface.name);
      }
      owner = index;
    });
  }
  int owner(size_t sample) const { return owner_[sample]; }

 private:
  std::vector<int> owner_;
};

// Paints the feature's footprint into the mask: the samples below its level connected
// (4-neighbours) to its centre, all within its own neighbourhood; a basin that leaks out of
// it is not closed and throws.
void paint_footprint(const Terrain& terrain, const Neighbourhoods& neighbourhoods, int index,
                     const WaterFeature& feature, const HeightGrid& grid, WaterMask& mask) {
  const WaterSurface& surface = feature.surface;
  const auto id = static_cast<uint16_t>(surface.id);
  auto below_level = [&](int i, int j) { return terrain.sample_height_m(i, j) < surface.level_m; };
  const glm::ivec2 start = grid.nearest_sample(feature.centre_m());
  if (!below_level(start.x, start.y)) {
    throw std::logic_error(surface.name + ": the centre is not below the water level");
  }
  std::vector<glm::ivec2> pending{start};
  mask.ids[grid.index(start.x, start.y)] = id;
  int count = 0;
  while (!pending.empty()) {
    const glm::ivec2 s = pending.back();
    pending.pop_back();
    ++count;
    for (const glm::ivec2 step :
         {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)}) {
      const glm::ivec2 n = s + step;
      if (n.x < 0 || n.y < 0 || n.x >= mask.width || n.y >= mask.height) continue;
      const size_t k = grid.index(n.x, n.y);
      if (mask.ids[k] == id || !below_level(n.x, n.y)) continue;
      // Other surfaces' samples lie in their own neighbourhoods, so this also rules out merging.
      if (neighbourhoods.owner(k) != index) {
        throw std::logic_error(surface.name +
                               ": the basin is not closed (water escapes at sample (" +
                               std::to_string(n.x) + ", " + std::to_string(n.y) + "))");
      }
      mask.ids[k] = id;
      pending.push_back(n);
    }
  }
  if (count < kMinFootprintSamples) {
    throw std::logic_error(surface.name + ": footprint of only " + std::to_string(count) +
                           " samples");
  }
}

// Claims every feature's neighbourhood (checking they stay apart), then paints the mask.
Water make_water(const Terrain& terrain, const HeightGrid& grid,
                 const std::vector<WaterFeature>& features) {
  Neighbourhoods neighbourhoods(grid);
  for (size_t k = 0; k < features.size(); ++k) {
    neighbourhoods.claim(grid, features, static_cast<int>(k));
  }
  Water water;
  water.mask.width = grid.width();
  water.mask.height = grid.height();
  water.mask.ids.assign(static_cast<size_t>(grid.width()) * grid.height(), 0);
  for (size_t k = 0; k < features.size(); ++k) {
    paint_footprint(terrain, neighbourhoods, static_cast<int>(k), features[k], grid, water.mask);
    water.surfaces.push_back(features[k].surface);
  }
  return water;
}

WaterSurface make_surface(int id, std::string name, double level_m) {
  WaterSurface surface;
  surface.id = id;
  surface.name = std::move(name);
  surface.level_m = level_m;
  return surface;
}

// ---- Camera paths -------------------------------------------------------------------------

// A camera key given by where it is over the ground: `clearance_m` above the terrain at xz.
struct CameraStop {
  double t_s;
  glm::dvec2 xz_m;
  double clearance_m;
  glm::dvec3 look_at_m;
};

// Positions rounded to 0.1 m so level.json stays readable.
CameraPath make_camera_path(const Terrain& terrain, const std::vector<CameraStop>& stops) {
  CameraPath path;
  for (const CameraStop& stop : stops) {
    const double ground_m = terrain.height_at_m(stop.xz_m.x, stop.xz_m.y);
    CameraKey key;
    key.t_s = stop.t_s;
    key.position_m = {round_to_steps(stop.xz_m.x, 10.0),
                      round_to_steps(ground_m + stop.clearance_m, 10.0),
                      round_to_steps(stop.xz_m.y, 10.0)};
    key.look_at_m = glm::round(stop.look_at_m * 10.0) / 10.0;
    path.keys.push_back(key);
  }
  return path;
}

// Samples the path as the runtime does and throws if the camera ever comes within
// `margin_m` of the ground, or a key looks at a point below it. (Between keys the look-at
// point may pass under a hill between two lakes; it only aims the camera.)
void check_camera_clearance(const Terrain& terrain, const std::string& name, const CameraPath& path,
                            double margin_m) {
  if (path.keys.size() < 2) throw std::logic_error("camera " + name + " needs two keys");
  for (const CameraKey& key : path.keys) {
    const glm::dvec3 target = key.look_at_m;
    if (target.y < terrain.height_at_m(target.x, target.z)) {
      throw std::logic_error("camera " + name + " looks at a point under the ground at t = " +
                             std::to_string(key.t_s) + " s");
    }
  }
  const double t0_s = path.keys.front().t_s;
  const double duration_s = camera_path_duration_s(path);
  constexpr int kSteps = 2000;
  for (int step = 0; step <= kSteps; ++step) {
    const double t_s = t0_s + duration_s * step / kSteps;
    const glm::dvec3 eye = sample_camera_path(path, t_s).position_m;
    const double eye_clearance_m = eye.y - terrain.height_at_m(eye.x, eye.z);
    if (eye_clearance_m < margin_m) {
      throw std::logic_error("camera " + name + " is only " + std::to_string(eye_clearance_m) +
                             " m above the ground at t = " + std::to_string(t_s) + " s");
    }
  }
}

void add_camera(Level& level, const std::string& name, const std::vector<CameraStop>& stops,
                double margin_m) {
  CameraPath path = make_camera_path(level.terrain, stops);
  check_camera_clearance(level.terrain, name, path, margin_m);
  level.cameras[name] = std::move(path);
}

glm::dvec3 point_above_ground(const Terrain& terrain, double x_m, double z_m, double above_m) {
  return {x_m, terrain.height_at_m(x_m, z_m) + above_m, z_m};
}

// "overview": a slow drift `up_m` over the ground from `from_xz_m` to `to_xz_m` (both beyond
// the map's edge) in `duration_s`, looking at the ground 1 m over (centre_x, centre_z): the
// whole map in view.
void add_overview_camera(Level& level, glm::dvec2 centre_xz_m, glm::dvec2 from_xz_m,
                         glm::dvec2 to_xz_m, double up_m, double duration_s) {
  const glm::dvec3 centre = point_above_ground(level.terrain, centre_xz_m.x, centre_xz_m.y, 1.0);
  add_camera(level, "overview",
             {{0.0, from_xz_m, up_m, centre}, {duration_s, to_xz_m, up_m, centre}}, 50.0);
}

glm::dvec3 surface_point(const WaterFeature& feature) {
  const glm::dvec2 c = feature.centre_m();
  return {c.x, feature.surface.level_m, c.y};
}

// ---- Twin Lakes ---------------------------------------------------------------------------

constexpr glm::dvec2 kTwinLakesSize_m{512.0, 512.0};
constexpr glm::dvec2 kTwinLakesHeight_m{0.0, 80.0};
constexpr int kTwinLakesSamples = 513;
constexpr Fbm kTwinLakesHills{160.0, 9.0, 5, 1001U};

// High moor in the north-west corner falling to a valley floor in the south-east, with
// rolling hills on top.
double twin_lakes_ground_m(double x_m, double z_m) {
  const double fall_m = 72.0 - 60.0 * (x_m + z_m) / 1024.0;
  return fall_m + fbm_m(kTwinLakesHills, x_m, z_m);
}

struct LakeRecipe {
  WaterFeature feature;
  double shelf_m;       // the land around the lake is levelled towards level_m + shelf_m
  double shelf_fade_m;  // over this distance beyond the bank the shelf fades into the hills
  double rim_m;         // the bank is kept at least this far above the level
};

// A round lake basin; its bank (the rim that must stay dry) is wide, so the bowl meets the
// shelf inside it rather than at the edge of the lake's neighbourhood.
LakeRecipe make_lake(WaterSurface surface, glm::dvec2 centre_m, double shore_m, double depth_m,
                     uint32_t seed) {
  LakeRecipe lake;
  lake.feature.surface = std::move(surface);
  lake.feature.a_m = lake.feature.b_m = centre_m;
  lake.feature.shore_m = shore_m;
  lake.feature.wobble = 0.25;
  lake.feature.wobble_wavelength_m = 0.8 * shore_m;
  lake.feature.depth_m = depth_m;
  lake.feature.bank_m = 0.45 * shore_m;
  lake.feature.reach_m = 10.0;
  lake.feature.seed = seed;
  lake.shelf_m = 4.0;
  lake.shelf_fade_m = 60.0;
  lake.rim_m = 2.5;
  return lake;
}

std::vector<LakeRecipe> twin_lakes_recipes() {
  // The twins lie 250 m apart, so the 24 m between their levels falls over a gentle slope.
  LakeRecipe upper = make_lake(make_surface(1, "Upper lake", 42.0), {175.0, 265.0}, 55.0, 7.0, 11U);

  WaterSurface lower_surface = make_surface(2, "Lower lake", 18.0);
  // Lowland water: greener and murkier; the wider surface gets faster waves and a sharper
  // capture, and matters more to the scheduler.
  lower_surface.fog = {{0.09, 0.20, 0.12}, 0.18};
  lower_surface.sim.wave_speed = 6.0;
  lower_surface.sim.damping = 0.992;
  lower_surface.reflection = {0.6, 1.2};
  LakeRecipe lower = make_lake(lower_surface, {390.0, 400.0}, 62.0, 9.0, 23U);

  WaterSurface tarn_surface = make_surface(3, "Tarn", 60.0);
  // Cold clear mountain water: dark blue, thin fog; small, so a finer sim and a cheaper capture.
  tarn_surface.fog = {{0.02, 0.07, 0.16}, 0.06};
  tarn_surface.sim = {SimModel::kWave, 0.5, 3.5, 0.985};
  tarn_surface.reflection = {0.35, 0.8};
  LakeRecipe tarn = make_lake(tarn_surface, {118.0, 108.0}, 22.0, 4.5, 37U);
  tarn.feature.wobble = 0.2;
  tarn.feature.bank_m = 10.0;
  tarn.feature.reach_m = 8.0;
  tarn.shelf_m = 3.5;
  tarn.shelf_fade_m = 40.0;
  tarn.rim_m = 2.0;
  return {upper, lower, tarn};
}

// Levels the land around the lake towards level_m + shelf_m (keeping a little of the hills),
// fading back into the untouched hills: the basin sits in a natural hollow, not on a dam.
void level_shelf(HeightGrid& grid, const LakeRecipe& lake) {
  const WaterFeature& feature = lake.feature;
  const double shelf_top_m = feature.surface.level_m + lake.shelf_m;
  const double fade_end_units = feature.bank_units() + lake.shelf_fade_m / feature.shore_m;
  for_each_sample_within(grid, feature, fade_end_units, [&](int i, int j, double u) {
    const glm::dvec2 p = grid.position_m(i, j);
    const double shelf_m = shelf_top_m + 0.3 * fbm_m(kTwinLakesHills, p.x, p.y);
    const double keep = smoothstep(feature.bank_units(), fade_end_units, u);
    grid.at_m(i, j) = mix(shelf_m, grid.at_m(i, j), keep);
  });
}

void add_twin_lakes_cameras(Level& level, const std::vector<WaterFeature>& lakes) {
  const glm::dvec3 upper = surface_point(lakes[0]);
  const glm::dvec3 lower = surface_point(lakes[1]);
  const glm::dvec3 tarn = surface_point(lakes[2]);
  const glm::dvec3 between_twins =
      point_above_ground(level.terrain, 0.5 * (upper.x + lower.x), 0.5 * (upper.z + lower.z), 1.0);
  // Up the east side past the lower lake, across the north over the tarn, down the west side,
  // ending on a view across both twins.
  add_camera(level, "flyby",
             {{0.0, {470.0, 500.0}, 30.0, lower},
              {4.0, {500.0, 300.0}, 35.0, lower},
              {8.0, {330.0, 190.0}, 35.0, upper},
              {12.0, {210.0, 60.0}, 30.0, tarn},
              {16.0, {40.0, 150.0}, 30.0, upper},
              {20.0, {70.0, 420.0}, 40.0, between_twins}},
             10.0);
  // 16 m over the lower lake's north-west water, looking south-east across the boat's loop:
  // the rocks, the crate and the jetty all in view.
  const glm::dvec2 harbour_eye(lower.x - 6.0, lower.z - 20.0);
  const double harbour_clearance_m =
      lower.y + 16.0 - level.terrain.height_at_m(harbour_eye.x, harbour_eye.y);
  add_camera(level, "harbour",
             {{0.0, harbour_eye, harbour_clearance_m, {lower.x + 14.0, lower.y, lower.z + 14.0}},
              {30.0,
               harbour_eye + glm::dvec2(2.0, 0.0),
               harbour_clearance_m,
               {lower.x + 14.0, lower.y, lower.z + 14.0}}},
             1.0);
  // 10 m over the lake beside the rocks, looking down at them.
  const glm::dvec2 rocks_eye(lower.x + 22.0, lower.z - 14.0);
  const double rocks_clearance_m =
      lower.y + 10.0 - level.terrain.height_at_m(rocks_eye.x, rocks_eye.y);
  add_camera(level, "rocks",
             {{0.0, rocks_eye, rocks_clearance_m, {lower.x + 36.0, lower.y, lower.z + 3.0}},
              {30.0,
               rocks_eye + glm::dvec2(0.0, 2.0),
               rocks_clearance_m,
               {lower.x + 36.0, lower.y, lower.z + 4.0}}},
             1.0);
  // 3 m over the lower lake, close to the floating crate: the boat passes behind it at ~22 s.
  const glm::dvec2 crate_eye(lower.x - 18.0, lower.z + 2.0);
  const double crate_clearance_m =
      lower.y + 3.0 - level.terrain.height_at_m(crate_eye.x, crate_eye.y);
  add_camera(level, "crate",
             {{0.0, crate_eye, crate_clearance_m, {lower.x - 10.0, lower.y, lower.z + 12.0}},
              {30.0,
               crate_eye + glm::dvec2(1.0, 0.0),
               crate_clearance_m,
               {lower.x - 10.0, lower.y, lower.z + 12.0}}},
             1.0);
  // Just above the lower lake, looking south at the jetty and its reflection.
  const glm::dvec2 jetty_eye(lower.x - 16.0, lower.z + 36.0);
  const double jetty_clearance_m =
      lower.y + 1.5 - level.terrain.height_at_m(jetty_eye.x, jetty_eye.y);
  add_camera(level, "jetty",
             {{0.0, jetty_eye, jetty_clearance_m, {lower.x - 6.0, lower.y + 0.2, lower.z + 52.0}},
              {30.0,
               jetty_eye + glm::dvec2(4.0, 0.0),
               jetty_clearance_m,
               {lower.x - 6.0, lower.y + 0.2, lower.z + 52.0}}},
             1.0);
  // A dive into the lower lake and out again: from 2 m over its north-west water down to
  // 1.5 m under the surface (about 1.8 to 7.2 s), on towards the middle, and back up, looking
  // ahead across the lake all the way (the view from under a surface, issue 16).
  const auto dive_stop = [&](double t_s, glm::dvec2 xz, double above_water_m, glm::dvec3 look) {
    return CameraStop{t_s, xz, lower.y + above_water_m - level.terrain.height_at_m(xz.x, xz.y),
                      look};
  };
  add_camera(level, "dive",
             {dive_stop(0.0, {lower.x - 20.0, lower.z + 20.0}, 2.0,
                        {lower.x + 5.0, lower.y - 1.0, lower.z - 5.0}),
              dive_stop(3.0, {lower.x - 12.0, lower.z + 12.0}, -1.5,
                        {lower.x + 10.0, lower.y - 2.0, lower.z - 8.0}),
              dive_stop(6.0, {lower.x - 4.0, lower.z + 4.0}, -1.5,
                        {lower.x + 15.0, lower.y - 1.5, lower.z - 10.0}),
              dive_stop(9.0, {lower.x + 4.0, lower.z - 4.0}, 2.0,
                        {lower.x + 20.0, lower.y, lower.z - 12.0})},
             0.5);
  // A slow drift high over the south edge, the whole map in view.
  add_overview_camera(level, {256.0, 250.0}, {256.0, 560.0}, {226.0, 560.0}, 400.0, 12.0);
}

// ---- Terraces -----------------------------------------------------------------------------

constexpr glm::dvec2 kTerracesSize_m{256.0, 256.0};
constexpr glm::dvec2 kTerracesHeight_m{0.0, 60.0};
constexpr int kTerracesSamples = 257;
constexpr Fbm kTerracesUndulation{48.0, 0.5, 3, 2002U};

constexpr double kTerracesTop_m = 55.0;    // ground at z = 0
constexpr double kPlateauFall_m = 14.0;    // gentle fall over the whole slope
constexpr double kRiserDrop_m = 12.0;      // each step down
constexpr double kRiserHalfWidth_m = 7.0;  // the step's bank, either side of its centre line
constexpr double kRiserWander_m = 3.0;     // how far a riser's line wanders along x
constexpr int kTerraceCount = 4;
constexpr double kRiserZ_m[kTerraceCount - 1] = {64.0, 128.0, 192.0};
// Each terrace leans a little along x, alternating, like contoured fairways; in metres from
// its middle to its edge.
constexpr double kTerraceTilt_m[kTerraceCount] = {1.2, -1.5, 1.0, -1.3};

double riser_centre_z_m(int riser, double x_m) {
  return kRiserZ_m[riser] + kRiserWander_m * gradient_noise(x_m / 70.0, 3.7 * riser, 2003U);
}

// From 55 m at z = 0 down to 5 m at z = 256: a gentle fall plus three smooth 12 m steps.
double terraces_ground_m(double x_m, double z_m) {
  double h_m = kTerracesTop_m - kPlateauFall_m * z_m / kTerracesSize_m.y;
  // step_below[k]: how far down the riser between terrace k and k + 1 this point is (0..1).
  double step_below[kTerraceCount + 1] = {1.0, 0.0, 0.0, 0.0, 0.0};
  for (int riser = 0; riser < kTerraceCount - 1; ++riser) {
    const double centre_m = riser_centre_z_m(riser, x_m);
    step_below[riser + 1] =
        smoothstep(centre_m - kRiserHalfWidth_m, centre_m + kRiserHalfWidth_m, z_m);
    h_m -= kRiserDrop_m * step_below[riser + 1];
  }
  const double across = x_m / (0.5 * kTerracesSize_m.x) - 1.0;  // -1 .. 1
  for (int terrace = 0; terrace < kTerraceCount; ++terrace) {
    const double on_terrace = step_below[terrace] - step_below[terrace + 1];
    h_m += on_terrace * kTerraceTilt_m[terrace] * across;
  }
  return h_m + fbm_m(kTerracesUndulation, x_m, z_m);
}

struct PondPlacement {
  double x_m;
  double z_m;
  double radius_m;
};

// Two staggered rows per terrace, so levels differ within a terrace as well as between them.
constexpr PondPlacement kPonds[] = {
    // Terrace 1 (top, about 51..56 m).
    {30.0, 20.0, 11.0},
    {80.0, 39.0, 7.0},
    {132.0, 17.0, 10.0},
    {181.0, 37.0, 8.0},
    {228.0, 21.0, 9.0},
    // Terrace 2.
    {226.0, 85.0, 7.0},
    {176.0, 104.0, 6.0},
    {126.0, 83.0, 8.0},
    {76.0, 105.0, 7.0},
    {27.0, 86.0, 7.0},
    // Terrace 3.
    {34.0, 150.0, 8.0},
    {84.0, 168.0, 6.0},
    {134.0, 147.0, 7.0},
    {186.0, 167.0, 7.0},
    {232.0, 149.0, 6.0},
    // Terrace 4 (bottom, about 5..11 m).
    {224.0, 218.0, 12.0},
    {172.0, 238.0, 8.0},
    {120.0, 215.0, 10.0},
    {68.0, 237.0, 9.0},
    {24.0, 214.0, 8.0}};

struct StreamPlacement {
  glm::dvec2 from_m;
  glm::dvec2 to_m;
  double width_m;
};

// One stream piece per terrace, running roughly along it (across the slope) so it can be level.
constexpr StreamPlacement kStreams[] = {{{64.0, 14.0}, {92.0, 17.0}, 3.2},
                                        {{152.0, 79.0}, {188.0, 82.0}, 2.8},
                                        {{58.0, 141.0}, {82.0, 144.0}, 3.0},
                                        {{150.0, 209.0}, {182.0, 214.0}, 3.6}};

constexpr double kPondFreeboard_m = 0.2;  // the water stands this far below the lowest bank

struct FogPreset {
  double r, g, b, density;
};
// Golf-course water: clear teal, peaty brown, algae green, slate blue.
constexpr FogPreset kPondFogs[] = {{0.05, 0.22, 0.25, 0.12},
                                   {0.16, 0.11, 0.05, 0.25},
                                   {0.08, 0.21, 0.09, 0.20},
                                   {0.06, 0.12, 0.20, 0.10}};

WaterFeature make_pond(int number, const PondPlacement& placement) {
  WaterFeature pond;
  pond.surface = make_surface(number, "Pond " + std::to_string(number), 0.0);
  const FogPreset& fog = kPondFogs[static_cast<size_t>(number) % std::size(kPondFogs)];
  pond.surface.fog = {{fog.r, fog.g, fog.b}, fog.density};
  // Small surfaces: a fine sim grid and low-resolution captures, weighted by size.
  pond.surface.sim = {SimModel::kWave, 0.5, 3.5 + 0.25 * (number % 4),
                      (985 + 2 * (number % 3)) / 1000.0};
  pond.surface.reflection = {(5 + number % 3) / 20.0,
                             round_to_steps(placement.radius_m / 10.0, 20.0)};
  pond.a_m = pond.b_m = {placement.x_m, placement.z_m};
  pond.shore_m = placement.radius_m;
  pond.wobble = 0.15;
  pond.wobble_wavelength_m = placement.radius_m * 0.9;
  pond.depth_m = 1.2 + 0.08 * placement.radius_m;
  pond.bank_m = 4.0;
  pond.seed = 3000U + static_cast<uint32_t>(number);
  return pond;
}

WaterFeature make_stream(int number, int id, const StreamPlacement& placement) {
  WaterFeature stream;
  stream.surface = make_surface(id, "Stream " + std::to_string(number), 0.0);
  stream.surface.fog = {{0.07, 0.17, 0.14}, 0.15};
  // Kopecky's water columns suit a narrow channel; shallow water damps quickly.
  stream.surface.sim = {SimModel::kColumns, 0.5, 3.0, 0.97};
  stream.surface.reflection = {0.25, 0.6};
  stream.a_m = placement.from_m;
  stream.b_m = placement.to_m;
  stream.shore_m = 0.5 * placement.width_m;
  stream.wobble = 0.12;
  stream.wobble_wavelength_m = 6.0;
  stream.depth_m = 0.8;
  stream.bank_m = 3.0;
  stream.seed = 4000U + static_cast<uint32_t>(number);
  return stream;
}

void add_terraces_cameras(Level& level, const std::vector<WaterFeature>& features) {
  // Straight down the slope along the gap between the ponds near x = 100 m, a few metres over
  // the fairway, looking left and right across the ponds. The keys sit on the top edges of the
  // risers, so the smooth path descends over each terrace and never cuts into a step.
  auto pond = [&](int number) { return surface_point(features[static_cast<size_t>(number) - 1]); };
  add_camera(level, "walk",
             {{0.0, {105.0, 4.0}, 5.0, pond(3)},
              {5.0, {102.0, 56.0}, 6.0, pond(8)},
              {10.0, {100.0, 120.0}, 6.0, pond(12)},
              {15.0, {108.0, 184.0}, 6.0, pond(18)},
              {20.0, {92.0, 250.0}, 5.0, pond(17)}},
             1.5);
  add_overview_camera(level, {128.0, 128.0}, {128.0, 330.0}, {148.0, 330.0}, 220.0, 10.0);
}

// ---- Many ponds and Ridge: the scheduler's levels at scale -----------------------------------

// Gives each feature the level its bank can hold (rounded down to 1 cm, kPondFreeboard_m below
// the lowest bank), lowered in 7 cm steps until it is more than the scheduler's coplanar
// offset (5 cm) from every level before it, so every surface is its own reflection group;
// then carves it. Lowering keeps a basin closed.
void level_distinct_and_carve(HeightGrid& grid, std::vector<WaterFeature>& features) {
  constexpr double kDistinct_m = 0.06;
  constexpr double kStep_m = 0.07;
  std::vector<double> taken_m;
  for (WaterFeature& feature : features) {
    double level_m = floor_to_steps(lowest_bank_m(grid, feature) - kPondFreeboard_m, 100.0);
    for (bool clash = true; clash;) {
      clash = std::any_of(taken_m.begin(), taken_m.end(), [&](double other_m) {
        return std::abs(other_m - level_m) < kDistinct_m;
      });
      if (clash) level_m = round_to_steps(level_m - kStep_m, 100.0);
    }
    taken_m.push_back(level_m);
    feature.surface.level_m = level_m;
    carve_bowl(grid, feature);
  }
}

// The many-pond level: 1024 x 1024 m, 513 x 513 samples 2 m apart.
constexpr glm::dvec2 kManyPondsSize_m{1024.0, 1024.0};
constexpr glm::dvec2 kManyPondsHeight_m{0.0, 80.0};
constexpr int kManyPondsSamples = 513;
constexpr int kManyPondsPerSide = 12;         // 144 ponds on a jittered 12 x 12 grid
constexpr double kManyPondsRoad_x_m = 512.0;  // the drive path runs north along x = 512 m

struct ManyPondsRecipe {
  Fbm plateau;           // the rolls on the plateau
  uint32_t jitter_seed;  // where each pond sits in its cell and how big it is
};

ManyPondsRecipe many_ponds_recipe(int variant) {
  // Variant 0 is the committed level; others move the rolls (so every pond's level differs)
  // and the ponds, for checking a result is not tuned to one sample.
  const auto v = static_cast<uint32_t>(variant);
  return {{280.0, 7.0, 5, 5005U + 97U * v}, 6006U + 131U * v};
}

double many_ponds_ground_m(const Fbm& plateau, double x_m, double z_m) {
  // A plateau about 40 m up, falling 6 m from west to east under the rolls.
  return 40.0 - 6.0 * x_m / kManyPondsSize_m.x + fbm_m(plateau, x_m, z_m);
}

// Ponds in id order nearest first to (kManyPondsRoad_x_m, 350 m), the stretch of road the
// first 10 s of `drive` cross: cutting the level to its first N surfaces (tarn-bench
// reflections --sweep) keeps the N the camera sees best.
std::vector<WaterFeature> many_ponds_features(const ManyPondsRecipe& recipe) {
  struct Placement {
    glm::dvec2 centre_m;
    double radius_m;
    double order_m;
  };
  std::vector<Placement> placements;
  const double cell_m = kManyPondsSize_m.x / kManyPondsPerSide;
  for (int cj = 0; cj < kManyPondsPerSide; ++cj) {
    for (int ci = 0; ci < kManyPondsPerSide; ++ci) {
      const uint32_t h = hash_lattice(ci, cj, recipe.jitter_seed);
      auto unit = [&](int shift) { return ((h >> shift) & 255U) / 255.0; };  // [0, 1]
      glm::dvec2 centre((ci + 0.5) * cell_m + (unit(0) - 0.5) * 0.4 * cell_m,
                        (cj + 0.5) * cell_m + (unit(8) - 0.5) * 0.4 * cell_m);
      // Keep the road clear: ponds in the cells beside it sit at least 30 m off it.
      const double off_road_m = centre.x - kManyPondsRoad_x_m;
      if (std::abs(off_road_m) < 30.0) centre.x = kManyPondsRoad_x_m + (off_road_m < 0 ? -30 : 30);
      const double radius_m = 8.0 + 8.0 * unit(16);
      placements.push_back(
          {centre, radius_m, glm::length(centre - glm::dvec2(kManyPondsRoad_x_m, 350.0))});
    }
  }
  std::stable_sort(placements.begin(), placements.end(),
                   [](const Placement& a, const Placement& b) { return a.order_m < b.order_m; });
  std::vector<WaterFeature> features;
  int id = 1;
  for (const Placement& placement : placements) {
    features.push_back(make_pond(id++, {placement.centre_m.x, placement.centre_m.y,
                                        std::round(placement.radius_m * 10.0) / 10.0}));
  }
  return features;
}

void add_many_ponds_cameras(Level& level) {
  // Driving north along the road at 20 m/s, 4 m over the ground, looking 80 m ahead and a
  // little to the side so ponds on both sides pass through the view; keys every 2.5 s so the
  // path follows the rolls.
  std::vector<CameraStop> drive;
  constexpr double kDriveSpeed_m_per_s = 20.0;
  for (int k = 0; k <= 16; ++k) {
    const double t_s = 2.5 * k;
    const double z_m = 100.0 + kDriveSpeed_m_per_s * t_s;
    const double sway_m = 25.0 * gradient_noise(z_m / 150.0, 0.5, 7007U);
    drive.push_back(
        {t_s,
         {kManyPondsRoad_x_m, z_m},
         4.0,
         point_above_ground(level.terrain, kManyPondsRoad_x_m + sway_m, z_m + 80.0, 1.0)});
  }
  add_camera(level, "drive", drive, 1.5);
  // A fly-over 60 m up along the diagonal at 50 m/s, looking 200 m ahead and down.
  std::vector<CameraStop> fly;
  for (int k = 0; k <= 5; ++k) {
    const double t_s = 5.0 * k;
    const glm::dvec2 xz(120.0 + 35.36 * t_s, 120.0 + 35.36 * t_s);
    fly.push_back(
        {t_s, xz, 60.0, point_above_ground(level.terrain, xz.x + 141.0, xz.y + 141.0, 1.0)});
  }
  add_camera(level, "flyover", fly, 20.0);
  add_overview_camera(level, {512.0, 512.0}, {512.0, 1250.0}, {552.0, 1250.0}, 700.0, 10.0);
}

// The ridge level: 512 x 512 m, 257 x 257 samples 2 m apart.
constexpr glm::dvec2 kRidgeSize_m{512.0, 512.0};
constexpr glm::dvec2 kRidgeHeight_m{0.0, 80.0};
constexpr int kRidgeSamples = 257;
constexpr Fbm kRidgeRolls{120.0, 1.5, 4, 8008U};
constexpr double kRidgeCrest_z_m = 250.0;
constexpr double kRidgeCrest_m = 52.0;      // crest height in the middle
constexpr double kRidgeHalfWidth_m = 60.0;  // from the crest to where the slope meets the plain

// A plain about 20 m up in the south (z < 250) and 10 m up in the north, split by an east-west
// ridge whose crest stands 30-40 m above them.
double ridge_ground_m(double x_m, double z_m) {
  const double plain_m = 20.0 - 10.0 * smoothstep(kRidgeCrest_z_m, kRidgeCrest_z_m + 80.0, z_m);
  const double across = std::abs(z_m - kRidgeCrest_z_m) / kRidgeHalfWidth_m;  // 0 on the crest
  const double crest_m = kRidgeCrest_m + 4.0 * gradient_noise(x_m / 90.0, 1.5, 8009U);
  const double ridge = 1.0 - smoothstep(0.0, 1.0, across);
  return mix(plain_m, crest_m, ridge) + fbm_m(kRidgeRolls, x_m, z_m);
}

// Seven ponds on the camera's side (south), twelve behind the ridge (north).
constexpr PondPlacement kRidgePonds[] = {
    // South of the ridge, ahead of the path's start and beside it.
    {200.0, 80.0, 9.0},
    {310.0, 95.0, 10.0},
    {215.0, 140.0, 8.0},
    {300.0, 150.0, 9.0},
    {160.0, 120.0, 7.0},
    {355.0, 130.0, 8.0},
    {225.0, 40.0, 8.0},
    // North of the ridge: hidden until the camera nears the crest.
    {260.0, 360.0, 12.0},
    {200.0, 400.0, 10.0},
    {330.0, 410.0, 11.0},
    {150.0, 350.0, 9.0},
    {390.0, 350.0, 10.0},
    {260.0, 460.0, 12.0},
    {100.0, 430.0, 10.0},
    {420.0, 460.0, 9.0},
    {180.0, 480.0, 8.0},
    {340.0, 480.0, 9.0},
    {60.0, 370.0, 8.0},
    {460.0, 400.0, 8.0}};

void add_ridge_cameras(Level& level) {
  // A jog at 7.5 m/s north across the plain, up the ridge and over it, 2 m over the ground (keys
  // every 3 s so the path follows the slope), looking 120 m ahead: at the crest and then down at
  // the ponds beyond, which come into view, the farthest first, as the eye nears the top.
  auto at = [&](double x_m, double z_m, double above_m) {
    return point_above_ground(level.terrain, x_m, z_m, above_m);
  };
  std::vector<CameraStop> climb;
  for (int k = 0; k <= 12; ++k) {
    const double t_s = 3.0 * k;
    const double z_m = 20.0 + 7.5 * t_s;
    const double x_m = 255.0 + 0.15 * t_s;
    climb.push_back({t_s, {x_m, z_m}, 2.0, at(x_m + 3.0, z_m + 120.0, 1.0)});
  }
  add_camera(level, "climb", climb, 1.0);
  add_overview_camera(level, {256.0, 256.0}, {256.0, 650.0}, {286.0, 650.0}, 400.0, 10.0);
}

}  // namespace

Level make_twin_lakes() {
  HeightGrid grid =
      make_height_grid(kTwinLakesSize_m, kTwinLakesSamples, kTwinLakesSamples, twin_lakes_ground_m);
  const std::vector<LakeRecipe> recipes = twin_lakes_recipes();
  std::vector<WaterFeature> lakes;
  // Shelves first, lowest lake first: where two shelves' fades overlap the higher one wins,
  // and raising ground never opens a basin. Rims and basins come after, each within its own
  // neighbourhood, and nothing touches them once they are cut.
  std::vector<const LakeRecipe*> by_level;
  for (const LakeRecipe& lake : recipes) {
    by_level.push_back(&lake);
  }
  std::sort(by_level.begin(), by_level.end(), [](const LakeRecipe* a, const LakeRecipe* b) {
    return a->feature.surface.level_m < b->feature.surface.level_m;
  });
  for (const LakeRecipe* lake : by_level) {
    level_shelf(grid, *lake);
  }
  for (const LakeRecipe& lake : recipes) {
    raise_rim(grid, lake.feature, lake.rim_m);
    carve_bowl(grid, lake.feature);
    lakes.push_back(lake.feature);
  }

  Level level;
  level.name = "Twin Lakes";
  level.terrain = make_terrain(grid, kTwinLakesHeight_m);
  level.water = make_water(level.terrain, grid, lakes);
  add_twin_lakes_cameras(level, lakes);
  add_twin_lakes_props(level);
  return level;
}

Level make_terraces() {
  HeightGrid grid =
      make_height_grid(kTerracesSize_m, kTerracesSamples, kTerracesSamples, terraces_ground_m);
  std::vector<WaterFeature> features;
  int id = 1;
  for (const PondPlacement& pond : kPonds) {
    features.push_back(make_pond(id++, pond));
  }
  int stream_number = 1;
  for (const StreamPlacement& stream : kStreams) {
    features.push_back(make_stream(stream_number++, id++, stream));
  }
  // Each feature takes the level its bank can hold, rounded down to 1 cm, before it is carved.
  for (WaterFeature& feature : features) {
    feature.surface.level_m =
        floor_to_steps(lowest_bank_m(grid, feature) - kPondFreeboard_m, 100.0);
    carve_bowl(grid, feature);
  }

  Level level;
  level.name = "Terraces";
  level.terrain = make_terrain(grid, kTerracesHeight_m);
  level.water = make_water(level.terrain, grid, features);
  level.schedule.captures_per_frame = 4;
  add_terraces_cameras(level, features);
  return level;
}

}  // namespace tarn::levelgen

namespace tarn::levelgen {

Level make_many_ponds(int variant) {
  const ManyPondsRecipe recipe = many_ponds_recipe(variant);
  HeightGrid grid = make_height_grid(
      kManyPondsSize_m, kManyPondsSamples, kManyPondsSamples,
      [&](double x_m, double z_m) { return many_ponds_ground_m(recipe.plateau, x_m, z_m); });
  std::vector<WaterFeature> features = many_ponds_features(recipe);
  level_distinct_and_carve(grid, features);

  Level level;
  level.name = variant == 0 ? "Many Ponds" : "Many Ponds " + std::to_string(variant);
  level.terrain = make_terrain(grid, kManyPondsHeight_m);
  level.water = make_water(level.terrain, grid, features);
  add_many_ponds_cameras(level);
  return level;
}

Level make_ridge() {
  HeightGrid grid = make_height_grid(kRidgeSize_m, kRidgeSamples, kRidgeSamples, ridge_ground_m);
  std::vector<WaterFeature> features;
  int id = 1;
  for (const PondPlacement& pond : kRidgePonds)
    features.push_back(make_pond(id++, pond));
  level_distinct_and_carve(grid, features);

  Level level;
  level.name = "Ridge";
  level.terrain = make_terrain(grid, kRidgeHeight_m);
  level.water = make_water(level.terrain, grid, features);
  add_ridge_cameras(level);
  return level;
}

}  // namespace tarn::levelgen
