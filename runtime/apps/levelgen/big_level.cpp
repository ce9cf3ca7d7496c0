#include "apps/levelgen/big_level.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "level/camera_path.h"

namespace tarn::levelgen {

namespace {

constexpr glm::dvec2 kSizeM{2048.0, 2048.0};
constexpr glm::dvec2 kHeightRangeM{0.0, 300.0};
constexpr double kFreeboardM = 0.4;  // rims stand this far above their water

// Rolling ground: a few octaves of sines at fixed, unrelated directions and phases (no
// lattice, so resampling at any resolution sees the same landscape).
double hills_m(double x, double z) {
  struct Wave {
    double kx, kz, phase, amplitude_m;
  };
  static constexpr Wave kWaves[] = {
      {0.0031, 0.0017, 0.4, 26.0}, {-0.0021, 0.0035, 1.9, 21.0}, {0.0067, -0.0049, 2.7, 8.0},
      {0.0093, 0.0081, 0.8, 5.5},  {-0.0170, 0.0120, 4.1, 2.6},  {0.0290, -0.0230, 5.3, 1.3},
      {0.0610, 0.0470, 3.3, 0.45}, {-0.1130, 0.0890, 1.1, 0.18},
  };
  double h = 0.0;
  for (const Wave& w : kWaves)
    h += w.amplitude_m * std::sin(w.kx * x + w.kz * z + w.phase);
  return h;
}

// The main valley's centre line, winding north (z = 0) to south (z = 2048).
double valley_x_m(double z) {
  return 1024.0 + 180.0 * std::sin(z / 420.0) + 60.0 * std::sin(z / 150.0);
}
// Its floor falls from 150 m in the north to 40 m in the south.
double valley_floor_m(double z) {
  return 150.0 - 110.0 * z / kSizeM.y;
}

double ground_m(double x, double z) {
  const double across_m = std::abs(x - valley_x_m(z));
  // Valley sides rise 55 m over 400 m each way; the hills ride on top, damped on the floor.
  const double side = std::min(across_m / 400.0, 1.0);
  const double sides_m = 55.0 * side * side * (3.0 - 2.0 * side);
  return valley_floor_m(z) + sides_m + hills_m(x, z) * (0.25 + 0.75 * side);
}

// A water body: a disc (a == b) or a capsule along a..b, its shore `shore_m` from the centre
// point or line, its level set when it is placed.
struct Body {
  WaterSurface surface;
  glm::dvec2 a_m{0.0}, b_m{0.0};
  double shore_m = 10.0;
  double depth_m = 2.0;
  double bank_m = 3.0;  // the rim ring beyond the shore, raised above the water
};

double distance_to_body_m(const Body& body, glm::dvec2 p) {
  const glm::dvec2 ab = body.b_m - body.a_m;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - body.a_m, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (body.a_m + t * ab));
}

// Whether two bodies' shores and rims (plus a sample's margin) would meet: their centre
// lines, sampled every metre or so, come closer than both reaches.
bool too_close(const Body& a, const Body& b) {
  const double reach_m = a.shore_m + a.bank_m + b.shore_m + b.bank_m + 1.0;
  const int n = 1 + static_cast<int>(glm::length(a.b_m - a.a_m));
  for (int t = 0; t <= n; ++t) {
    if (distance_to_body_m(b, a.a_m + (a.b_m - a.a_m) * (static_cast<double>(t) / n)) < reach_m)
      return true;
  }
  return false;
}

struct Grid {
  int samples;
  double spacing_m;
  std::vector<double> heights_m;
  std::vector<int> owner;  // which body's shore-and-rim each sample lies in (-1: none)
  double& at(int i, int j) { return heights_m[static_cast<size_t>(j) * samples + i]; }
  glm::dvec2 position(int i, int j) const { return glm::dvec2(i, j) * spacing_m; }
};

// Visits the samples within shore + bank of a body, with u = distance / shore.
template <typename Visit>
void for_each_near(const Grid& grid, const Body& body, Visit visit) {
  const double reach_m = body.shore_m + body.bank_m;
  const glm::dvec2 lo = glm::min(body.a_m, body.b_m) - reach_m;
  const glm::dvec2 hi = glm::max(body.a_m, body.b_m) + reach_m;
  const int i0 = std::max(0, static_cast<int>(std::ceil(lo.x / grid.spacing_m)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(lo.y / grid.spacing_m)));
  const int i1 = std::min(grid.samples - 1, static_cast<int>(std::floor(hi.x / grid.spacing_m)));
  const int j1 = std::min(grid.samples - 1, static_cast<int>(std::floor(hi.y / grid.spacing_m)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const double d = distance_to_body_m(body, grid.position(i, j));
      if (d <= reach_m) visit(i, j, d / body.shore_m);
    }
  }
}

WaterSurface surface_named(int id, const std::string& name) {
  WaterSurface s;
  s.id = id;
  s.name = name;
  return s;
}

// The bodies, placed on the landscape as a function (not the grid), so every resolution gets
// the same water at the same levels.
std::vector<Body> place_bodies(int surfaces) {
  std::vector<Body> bodies;
  int id = 1;
  // Lakes on the valley sides and in side basins.
  const glm::dvec3 lakes[] = {{600, 300, 70},  {1500, 420, 90},  {420, 900, 60},  {1660, 1050, 110},
                              {520, 1500, 80}, {1560, 1700, 75}, {300, 1900, 55}, {1850, 250, 50},
                              {900, 1250, 45}, {1250, 600, 40}};
  int n = 1;
  for (const glm::dvec3& l : lakes) {
    Body lake;
    lake.surface = surface_named(id++, "lake " + std::to_string(n++));
    lake.a_m = lake.b_m = {l.x, l.y};
    lake.shore_m = l.z;
    lake.depth_m = 4.0 + l.z / 30.0;
    lake.bank_m = 6.0;
    bodies.push_back(lake);
  }
  // A chain of ponds down the valley floor, every 40 m from z = 60 m.
  for (int k = 0; k < 48; ++k) {
    const double z = 60.0 + 40.0 * k;
    Body pond;
    pond.surface = surface_named(id++, "valley pond " + std::to_string(k + 1));
    pond.a_m = pond.b_m = {valley_x_m(z), z};
    pond.shore_m = 9.0 + 4.0 * std::sin(k * 1.7);
    pond.depth_m = 1.5;
    pond.bank_m = 3.0;
    bodies.push_back(pond);
  }
  // Ten streams running down the valley sides to the floor, each eight stepped segments of
  // 22 m with 7 m weirs between them; a stream that would touch another body moves south.
  for (int s = 0; s < 10; ++s) {
    const double side = s % 2 == 0 ? -1.0 : 1.0;
    std::vector<Body> steps;
    for (int attempt = 0; attempt < 40 && steps.empty(); ++attempt) {
      const double z0 = 150.0 + 190.0 * s + 11.0 * attempt;
      const glm::dvec2 top(valley_x_m(z0) + side * 330.0, z0 + 20.0);
      const glm::dvec2 bottom(valley_x_m(z0 + 20.0) + side * 60.0, z0 + 20.0);
      const glm::dvec2 dir = glm::normalize(bottom - top);
      for (int k = 0; k < 8; ++k) {
        Body step;
        step.surface = surface_named(
            id + k, "stream " + std::to_string(s + 1) + " step " + std::to_string(k + 1));
        step.a_m = top + dir * (29.0 * k);
        step.b_m = step.a_m + dir * 22.0;
        step.shore_m = 1.6;
        step.depth_m = 0.5;
        step.bank_m = 1.5;
        steps.push_back(step);
      }
      const bool clear = std::all_of(steps.begin(), steps.end(), [&](const Body& step) {
        return std::none_of(bodies.begin(), bodies.end(),
                            [&](const Body& other) { return too_close(step, other); });
      });
      if (!clear) steps.clear();
    }
    if (steps.empty()) throw std::logic_error("stream " + std::to_string(s + 1) + " finds no room");
    bodies.insert(bodies.end(), steps.begin(), steps.end());
    id += static_cast<int>(steps.size());
  }
  // Hill tarns, as many as asked beyond the 138: discs of 4-8 m at the points of a
  // low-discrepancy (R2) sequence over the level, each kept where it touches no other body.
  constexpr double kR2X = 0.7548776662466927, kR2Z = 0.5698402909980532;
  for (int k = 0; static_cast<int>(bodies.size()) < surfaces; ++k) {
    if (k > 100000) throw std::logic_error("no room for " + std::to_string(surfaces) + " bodies");
    const double fx = std::fmod(0.5 + kR2X * k, 1.0), fz = std::fmod(0.5 + kR2Z * k, 1.0);
    Body tarn;
    tarn.a_m = tarn.b_m = {60.0 + fx * (kSizeM.x - 120.0), 60.0 + fz * (kSizeM.y - 120.0)};
    tarn.shore_m = 4.0 + 4.0 * std::fmod(0.37 * k, 1.0);
    tarn.depth_m = 1.0;
    tarn.bank_m = 2.0;
    if (std::any_of(bodies.begin(), bodies.end(),
                    [&](const Body& other) { return too_close(tarn, other); }))
      continue;
    tarn.surface = surface_named(id, "hill tarn " + std::to_string(id - kBigValleySurfaces));
    ++id;
    bodies.push_back(tarn);
  }
  // Each level: the lowest natural ground along the body's centre line, less a little, to
  // 1 cm, so the water sits in the ground and the rim holds it where the ground falls away.
  for (Body& body : bodies) {
    double lowest_m = 1e9;
    for (int t = 0; t <= 16; ++t) {
      const glm::dvec2 p = body.a_m + (body.b_m - body.a_m) * (t / 16.0);
      lowest_m = std::min(lowest_m, ground_m(p.x, p.y));
    }
    body.surface.level_m = std::floor((lowest_m - 0.3) * 100.0) / 100.0;
  }
  return bodies;
}

// Raises each body's rim, then carves its bowl; the mask is every sample inside a shore.
// Bodies whose shores and rims overlap would merge, and throw.
void carve(Grid& grid, const std::vector<Body>& bodies, WaterMask& mask) {
  for (size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    for_each_near(grid, body, [&](int i, int j, double) {
      int& owner = grid.owner[static_cast<size_t>(j) * grid.samples + i];
      if (owner >= 0 && owner != static_cast<int>(b)) {
        throw std::logic_error(body.surface.name + " overlaps " +
                               bodies[static_cast<size_t>(owner)].surface.name);
      }
      owner = static_cast<int>(b);
    });
  }
  for (const Body& body : bodies) {
    const double rim_units = 1.0 + body.bank_m / body.shore_m;
    const double level_m = body.surface.level_m;
    for_each_near(grid, body, [&](int i, int j, double u) {
      double& h = grid.at(i, j);
      if (u < 1.0) {
        h = std::min(h, level_m - 0.15 - body.depth_m * (1.0 - u * u));
        mask.ids[static_cast<size_t>(j) * grid.samples + i] =
            static_cast<uint16_t>(body.surface.id);
      } else {
        // 1 at the shore, 0 at the rim's outer edge.
        const double w = 1.0 - (u - 1.0) / (rim_units - 1.0);
        const double rim_m = std::max(h, level_m + kFreeboardM);
        h = h + (rim_m - h) * std::clamp(w * 1.5, 0.0, 1.0);
      }
    });
  }
}

Terrain to_terrain(const Grid& grid) {
  Terrain terrain;
  terrain.size_m = kSizeM;
  terrain.height_m = kHeightRangeM;
  Heightmap& map = terrain.heightmap;
  map.width = map.height = grid.samples;
  map.format = SampleFormat::kUint16;
  map.values.resize(grid.heights_m.size());
  for (size_t k = 0; k < grid.heights_m.size(); ++k) {
    const double v = std::clamp(
        (grid.heights_m[k] - kHeightRangeM.x) / (kHeightRangeM.y - kHeightRangeM.x), 0.0, 1.0);
    // Rounded to the 16-bit steps the PNG stores, so the level equals the one loaded back.
    map.values[k] = static_cast<float>(std::lround(v * 65535.0)) * (1.0f / 65535.0f);
  }
  return terrain;
}

CameraKey key_at(const Terrain& terrain, double t_s, glm::dvec2 xz, double above_m,
                 glm::dvec3 look_at) {
  CameraKey key;
  key.t_s = t_s;
  key.position_m = {xz.x, std::round((terrain.height_at_m(xz.x, xz.y) + above_m) * 10.0) / 10.0,
                    xz.y};
  key.look_at_m = glm::round(look_at * 10.0) / 10.0;
  return key;
}

void add_cameras(Level& level, const std::vector<Body>& bodies) {
  const Terrain& t = level.terrain;
  // High over the north end, looking down the whole valley.
  CameraPath overview;
  overview.keys = {key_at(t, 0.0, {1024.0, -150.0}, 420.0, {1024.0, 60.0, 1100.0}),
                   key_at(t, 20.0, {1300.0, -100.0}, 420.0, {1000.0, 60.0, 1200.0})};
  level.cameras["overview"] = overview;
  // Low down the valley over the chain of ponds, north to south.
  CameraPath valley;
  for (int k = 0; k <= 10; ++k) {
    const double z = 40.0 + 190.0 * k;
    const double ahead = z + 160.0;
    valley.keys.push_back(key_at(t, 6.0 * k, {valley_x_m(z), z}, 18.0,
                                 {valley_x_m(ahead), valley_floor_m(ahead), ahead}));
  }
  level.cameras["valley"] = valley;
  // Across the largest lake, the terrain far beyond it.
  const Body& lake = bodies[3];
  const glm::dvec2 c = lake.a_m;
  CameraPath lakeside;
  lakeside.keys = {key_at(t, 0.0, c + glm::dvec2(-lake.shore_m - 30.0, -40.0), 12.0,
                          {c.x + 40.0, lake.surface.level_m, c.y + 20.0}),
                   key_at(t, 15.0, c + glm::dvec2(-lake.shore_m - 30.0, 60.0), 14.0,
                          {c.x + 40.0, lake.surface.level_m, c.y - 20.0})};
  level.cameras["lakeside"] = lakeside;
}

void add_props(Level& level, const std::vector<Body>& bodies) {
  // Rocks on the lakes' shores and a floating crate on each lake.
  for (size_t b = 0; b < 10; ++b) {
    const Body& lake = bodies[b];
    for (int r = 0; r < 3; ++r) {
      const double angle = 0.9 + 2.1 * r + 0.37 * static_cast<double>(b);
      const glm::dvec2 p =
          lake.a_m + (lake.shore_m - 2.0) * glm::dvec2(std::cos(angle), std::sin(angle));
      Prop rock;
      rock.asset = "props/rock.glb";
      rock.position_m = {p.x, lake.surface.level_m, p.y};
      rock.yaw_deg = 40.0 * r;
      rock.scale = 1.5 + 0.5 * r;
      rock.obstacle = true;
      level.props.push_back(rock);
    }
    Prop crate;
    crate.asset = "props/crate.glb";
    crate.position_m = {lake.a_m.x + 5.0, lake.surface.level_m + 0.6, lake.a_m.y - 5.0};
    crate.yaw_deg = 20.0;
    crate.floating = true;
    level.props.push_back(crate);
  }
}

}  // namespace

Level make_big_valley(int samples, int surfaces) {
  Grid grid{samples, kSizeM.x / (samples - 1), {}, {}};
  grid.heights_m.resize(static_cast<size_t>(samples) * samples);
  grid.owner.assign(grid.heights_m.size(), -1);
  for (int j = 0; j < samples; ++j)
    for (int i = 0; i < samples; ++i)
      grid.at(i, j) = ground_m(i * grid.spacing_m, j * grid.spacing_m);
  const std::vector<Body> bodies = place_bodies(surfaces);

  Level level;
  level.name = "Big Valley";
  level.water.mask.width = level.water.mask.height = samples;
  level.water.mask.ids.assign(grid.heights_m.size(), 0);
  carve(grid, bodies, level.water.mask);
  level.terrain = to_terrain(grid);
  for (const Body& body : bodies)
    level.water.surfaces.push_back(body.surface);
  level.schedule.captures_per_frame = 4;
  // Most of the valley's water is far from any one view: it sleeps beyond 400 m and out of
  // view, and a step advances at most 64 Ki cells (the nearest surfaces first).
  level.simulation.wake_distance_m = 400.0;
  level.simulation.max_cells_per_step = 65536;
  add_cameras(level, bodies);
  add_props(level, bodies);
  return level;
}

}  // namespace tarn::levelgen
