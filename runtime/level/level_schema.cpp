#include "level/level_schema.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace tarn::schema {

namespace fs = std::filesystem;

namespace {

// Checks throw this; the public validators turn it into their Status.
struct Refusal {
  Error error;
};

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string index(const std::string& place, size_t i) {
  return place + "[" + std::to_string(i) + "]";
}

class Checker {
 public:
  explicit Checker(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& place, const std::string& reason) const {
    throw Refusal{Error{file_, place, reason}};
  }
  void finite(double v, const std::string& at) const {
    if (!std::isfinite(v)) fail(at, "must be a finite number");
  }
  template <int N>
  void finite(const glm::vec<N, double>& v, const std::string& at) const {
    for (int i = 0; i < N; ++i)
      finite(v[i], index(at, static_cast<size_t>(i)));
  }
  void in(const Range& range, double v, const std::string& at) const {
    finite(v, at);
    if (range.contains(v)) return;
    // The old wording for the common "> 0" rule, which messages and tests know.
    if (range.min_exclusive && range.min == 0.0 && v <= 0.0)
      fail(at, "must be greater than 0, is " + format_number(v) + " (range " + range.text() + ")");
    fail(at, "must be in " + range.text() + ", is " + format_number(v));
  }
  template <int N>
  void in(const Range& range, const glm::vec<N, double>& v, const std::string& at) const {
    for (int i = 0; i < N; ++i)
      in(range, v[i], index(at, static_cast<size_t>(i)));
  }
  void path(const std::string& path, const std::string& at) const {
    if (path.empty()) fail(at, "must not be empty");
    for (const char c : path) {
      const auto byte = static_cast<unsigned char>(c);
      if (byte < 0x20 || byte == 0x7f)
        fail(at, "must not contain control characters, is " + printable(path));
    }
    const fs::path p(path);
    if (p.is_absolute()) fail(at, "must be a path relative to the level folder");
    for (const auto& part : p) {
      if (part == "..") fail(at, "must stay inside the level folder (no \"..\")");
    }
  }
  // Key times: each in range, strictly increasing by at least kMinKeySpacingS.
  void key_time(double t, const double* previous, const std::string& at) const {
    in(kKeyTimeRangeS, t, at);
    if (previous && t <= *previous) fail(at, "times must increase strictly from key to key");
    if (previous && t - *previous < kMinKeySpacingS) {
      fail(at, "must be at least " + format_number(kMinKeySpacingS) +
                   " s after the previous key's time");
    }
  }

 private:
  const std::string& file_;
};

template <typename Body>
Status run(const std::string& file, Body body) {
  try {
    body(Checker(file));
  } catch (const Refusal& refusal) {
    return refusal.error;
  }
  return Ok{};
}

void check_surface(const Checker& c, const WaterSurface& s, const std::string& at) {
  c.in(kHeightRangeM, s.level_m, at + ".level_m");
  c.in(kFogColorRange, s.fog.color, at + ".fog.color");
  c.in(kFogDensityRangePerM, s.fog.density, at + ".fog.density");
  c.in(kCellSizeRangeM, s.sim.cell_m, at + ".sim.cell_m");
  c.in(kWaveSpeedRangeMPerS, s.sim.wave_speed, at + ".sim.wave_speed");
  c.in(kDampingRange, s.sim.damping, at + ".sim.damping");
  c.in(kReflectionScaleRange, s.reflection.scale, at + ".reflection.scale");
  c.in(kImportanceRange, s.reflection.importance, at + ".reflection.importance");
}

void check_prop(const Checker& c, const Prop& p, const std::string& at) {
  c.path(p.asset, at + ".asset");
  c.in(kPositionRangeM, p.position_m, at + ".position");
  c.in(kYawRangeDeg, p.yaw_deg, at + ".yaw_deg");
  c.in(kPropScaleRange, p.scale, at + ".scale");
  c.in(kPropDensityRangeKgM3, p.density_kg_m3, at + ".density");
  const std::vector<PropPathKey>& keys = p.path.keys;
  for (size_t k = 0; k < keys.size(); ++k) {
    const std::string key_at = index(at + ".path.keys", k);
    c.key_time(keys[k].t_s, k > 0 ? &keys[k - 1].t_s : nullptr, key_at + ".t");
    c.in(kPositionRangeM, keys[k].position_m, key_at + ".pos");
  }
  if (p.path.loop && keys.size() > 1 && keys.front().position_m != keys.back().position_m) {
    c.fail(at + ".path.keys", "a looping path must end where it starts");
  }
}

void check_terrain(const Checker& c, const Terrain& t) {
  c.path(t.heightmap_file, "terrain.heightmap");
  if (!image_format_for(t.heightmap_file, kHeightmapFormats)) {
    c.fail("terrain.heightmap",
           "must be a .png, .tif, .tiff or .exr image, is " + printable(t.heightmap_file));
  }
  c.in(kTerrainSizeRangeM, t.size_m, "terrain.size_m");
  c.in(kHeightRangeM, t.height_m, "terrain.height_m");
  if (t.height_m.y <= t.height_m.x)
    c.fail("terrain.height_m", "the maximum must be above the minimum");
}

void check_surfaces(const Checker& c, const std::vector<WaterSurface>& surfaces) {
  if (surfaces.size() > static_cast<size_t>(kMaxSurfaces)) {
    c.fail("water.surfaces", "has " + std::to_string(surfaces.size()) +
                                 " surfaces, more than the limit of " +
                                 std::to_string(kMaxSurfaces));
  }
  std::map<int, size_t> seen;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    const WaterSurface& s = surfaces[i];
    const std::string at = index("water.surfaces", i);
    if (s.id < 1 || s.id > kMaxSurfaceId) {
      c.fail(at + ".id",
             "must be in [1, " + std::to_string(kMaxSurfaceId) + "], is " + std::to_string(s.id));
    }
    if (auto [it, inserted] = seen.emplace(s.id, i); !inserted) {
      c.fail(at + ".id", "id " + std::to_string(s.id) + " is already used by " +
                             index("water.surfaces", it->second));
    }
    check_surface(c, s, at);
  }
}

void check_schedule(const Checker& c, const ScheduleSettings& s) {
  if (s.captures_per_frame < kMinCapturesPerFrame || s.captures_per_frame > kMaxCapturesPerFrame) {
    c.fail("schedule.captures_per_frame", "must be in [" + std::to_string(kMinCapturesPerFrame) +
                                              ", " + std::to_string(kMaxCapturesPerFrame) + "]");
  }
  c.in(kBudgetRangeMs, s.budget_ms, "schedule.budget_ms");
  c.in(kScheduleWeightRange, s.weights.distance, "schedule.weights.distance");
  c.in(kScheduleWeightRange, s.weights.angle, "schedule.weights.angle");
  c.in(kScheduleWeightRange, s.weights.area, "schedule.weights.area");
  c.in(kScheduleWeightRange, s.weights.staleness, "schedule.weights.staleness");
  c.in(kSharePxRange, s.share_px, "schedule.share_px");
}

void check_render(const Checker& c, const RenderSettings& r) {
  c.in(kFresnelExponentRange, r.fresnel_exponent, "render.fresnel_exponent");
  c.in(kDistortionRange, r.distortion, "render.distortion");
  const TerrainMaterial& m = r.terrain_material;
  const std::string at = "render.terrain_material";
  c.in(kTerrainColorRange, m.grass_color, at + ".grass_color");
  c.in(kTerrainColorRange, m.dry_color, at + ".dry_color");
  c.in(kTerrainColorRange, m.rock_color, at + ".rock_color");
  c.in(kTerrainColorRange, m.shore_color, at + ".shore_color");
  c.in(kRockSlopeRangeDeg, m.rock_slope_deg, at + ".rock_slope_deg");
  c.in(kShoreBandRangeM, m.shore_band_m, at + ".shore_band_m");
  c.in(kWetBandRangeM, m.wet_band_m, at + ".wet_band_m");
  c.in(kDetailScaleRangeM, m.detail_scales_m, at + ".detail_scales_m");
  c.in(kToneBalanceStrengthRange, r.tone_balance_strength, "render.tone_balance_strength");
  c.in(kFoamDecayRangePerS, r.foam_decay_per_s, "render.foam_decay_per_s");
  c.in(kCausticsDepthRangeM, r.caustics_depth_m, "render.caustics_depth_m");
}

void check_simulation(const Checker& c, const SimulationSettings& s) {
  c.in(kWakeDistanceRangeM, s.wake_distance_m, "simulation.wake_distance_m");
  c.in(kMaxCellsPerStepRange, s.max_cells_per_step, "simulation.max_cells_per_step");
}

void check_camera(const Checker& c, const std::string& name, const CameraPath& path) {
  if (name.empty()) c.fail("cameras", "a camera path needs a name");
  const std::string at = field_place("cameras", name);
  if (path.keys.empty()) c.fail(at + ".keys", "needs at least one key");
  c.in(kFieldOfViewRangeDeg, path.fov_deg, at + ".fov_deg");
  for (size_t i = 0; i < path.keys.size(); ++i) {
    const CameraKey& k = path.keys[i];
    const std::string key_at = index(at + ".keys", i);
    c.key_time(k.t_s, i > 0 ? &path.keys[i - 1].t_s : nullptr, key_at + ".t");
    c.in(kPositionRangeM, k.position_m, key_at + ".pos");
    c.in(kPositionRangeM, k.look_at_m, key_at + ".look_at");
    if (glm::length(k.look_at_m - k.position_m) < 1e-6)
      c.fail(key_at + ".look_at", "must differ from pos");
  }
  if (path.loop && path.keys.size() > 1 &&
      (path.keys.front().position_m != path.keys.back().position_m ||
       path.keys.front().look_at_m != path.keys.back().look_at_m)) {
    c.fail(at + ".keys", "a looping path must end on the pose it starts with");
  }
}

bool plain(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char ch) {
    const auto byte = static_cast<unsigned char>(ch);
    return byte > 0x20 && byte < 0x7f && ch != '"' && ch != '\\' && ch != '.' && ch != '[';
  });
}

}  // namespace

std::string Range::text() const {
  return (min_exclusive ? "(" : "[") + format_number(min) + ", " + format_number(max) + "]";
}

const char* to_string(ImageFormat format) {
  switch (format) {
    case ImageFormat::kPng:
      return "png";
    case ImageFormat::kTiff:
      return "tiff";
    case ImageFormat::kOpenExr:
      return "openexr";
  }
  return "?";
}

std::optional<ImageFormat> image_format_for(const std::string& file_name,
                                            std::span<const ImageFormat> allowed) {
  std::string extension = fs::path(file_name).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  std::optional<ImageFormat> format;
  if (extension == ".png") format = ImageFormat::kPng;
  if (extension == ".tif" || extension == ".tiff") format = ImageFormat::kTiff;
  if (extension == ".exr") format = ImageFormat::kOpenExr;
  if (!format || std::find(allowed.begin(), allowed.end(), *format) == allowed.end()) return {};
  return format;
}

std::string printable(std::string_view text) {
  return plain(text) ? std::string(text) : json_literal(text);
}

std::string json_literal(std::string_view text) {
  // JSON escapes every control character; non-ASCII is written as \u escapes and invalid
  // UTF-8 replaced, so nothing reaches a terminal raw.
  return nlohmann::json(std::string(text))
      .dump(-1, ' ', true, nlohmann::json::error_handler_t::replace);
}

std::string field_place(const std::string& parent, std::string_view key) {
  const std::string shown = printable(key);
  return parent.empty() ? shown : parent + "." + shown;
}

Status validate_relative_path(const std::string& path, const std::string& place,
                              const std::string& file) {
  return run(file, [&](const Checker& c) { c.path(path, place); });
}

Status validate_terrain(const Terrain& terrain, const std::string& file) {
  return run(file, [&](const Checker& c) { check_terrain(c, terrain); });
}

Status validate_surface(const WaterSurface& surface, const std::string& place,
                        const std::string& file) {
  return run(file, [&](const Checker& c) { check_surface(c, surface, place); });
}

Status validate_surfaces(const std::vector<WaterSurface>& surfaces, const std::string& file) {
  return run(file, [&](const Checker& c) { check_surfaces(c, surfaces); });
}

Status validate_prop(const Prop& prop, const std::string& place, const std::string& file) {
  return run(file, [&](const Checker& c) { check_prop(c, prop, place); });
}

Status validate_schedule(const ScheduleSettings& schedule, const std::string& file) {
  return run(file, [&](const Checker& c) { check_schedule(c, schedule); });
}

Status validate_render(const RenderSettings& render, const std::string& file) {
  return run(file, [&](const Checker& c) { check_render(c, render); });
}

Status validate_simulation(const SimulationSettings& simulation, const std::string& file) {
  return run(file, [&](const Checker& c) { check_simulation(c, simulation); });
}

Status validate_camera(const std::string& name, const CameraPath& path, const std::string& file) {
  return run(file, [&](const Checker& c) { check_camera(c, name, path); });
}

namespace {
bool same_file(const std::string& a, const std::string& b) {
  return fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
}
}  // namespace

float flow_from_stored(uint16_t stored, SampleFormat format) {
  const double middle = format == SampleFormat::kUint8 ? 128.0 : 32768.0;
  const double step = middle - 1.0;
  return static_cast<float>(std::max(-1.0, (stored - middle) / step) * kMaxFlowSpeedMPerS);
}

uint16_t flow_to_stored(float velocity_m_s, SampleFormat format) {
  const double middle = format == SampleFormat::kUint8 ? 128.0 : 32768.0;
  const double step = middle - 1.0;
  const double v = std::isfinite(velocity_m_s) ? std::clamp(static_cast<double>(velocity_m_s),
                                                            -kMaxFlowSpeedMPerS, kMaxFlowSpeedMPerS)
                                               : 0.0;
  return static_cast<uint16_t>(std::lround(middle + v / kMaxFlowSpeedMPerS * step));
}

Status validate_flow_file(const Level& level, const std::string& file) {
  return run(file, [&](const Checker& c) {
    const std::string& flow = level.water.flow_file;
    c.path(flow, "water.flow");
    if (!image_format_for(flow, kFlowFormats))
      c.fail("water.flow", "must be a .png image, is " + printable(flow));
    if (same_file(flow, "level.json")) c.fail("water.flow", "must not be level.json");
    if (same_file(flow, level.terrain.heightmap_file) || same_file(flow, level.water.mask_file))
      c.fail("water.flow", "must be a different file from terrain.heightmap and water.mask");
  });
}

Status validate_fields(const Level& level, const std::string& file) {
  if (!level.water.flow.empty())
    if (Status flow = validate_flow_file(level, file); !flow) return flow;
  return run(file, [&](const Checker& c) {
    const Terrain& t = level.terrain;
    check_terrain(c, t);
    c.path(level.water.mask_file, "water.mask");
    if (!image_format_for(level.water.mask_file, kMaskFormats)) {
      c.fail("water.mask", "must be a .png image, is " + printable(level.water.mask_file));
    }
    // Each file of the folder is written once per save: two fields naming the same file would
    // overwrite one with the other.
    if (same_file(t.heightmap_file, "level.json"))
      c.fail("terrain.heightmap", "must not be level.json");
    if (same_file(level.water.mask_file, "level.json"))
      c.fail("water.mask", "must not be level.json");
    if (same_file(t.heightmap_file, level.water.mask_file))
      c.fail("water.mask", "must be a different file from terrain.heightmap");
    check_surfaces(c, level.water.surfaces);
    for (size_t i = 0; i < level.props.size(); ++i)
      check_prop(c, level.props[i], index("props", i));
    check_schedule(c, level.schedule);
    check_render(c, level.render);
    check_simulation(c, level.simulation);
    for (const auto& [name, path] : level.cameras)
      check_camera(c, name, path);
  });
}

Status validate_images(const Level& level, const std::string& folder_shown) {
  const Heightmap& map = level.terrain.heightmap;
  const std::string height_file = (fs::path(folder_shown) / level.terrain.heightmap_file).string();
  const std::string mask_file = (fs::path(folder_shown) / level.water.mask_file).string();
  if (Status heights = run(
          height_file,
          [&](const Checker& c) {
            if (map.width < kMinImageSide || map.height < kMinImageSide ||
                map.width > kMaxImageSide || map.height > kMaxImageSide ||
                map.values.size() != static_cast<size_t>(map.width) * map.height) {
              c.fail("image size", "must be between " + std::to_string(kMinImageSide) + " and " +
                                       std::to_string(kMaxImageSide) + " samples per side");
            }
            for (int j = 0; j < map.height; ++j) {
              for (int i = 0; i < map.width; ++i) {
                const std::string at =
                    "pixel (" + std::to_string(i) + ", " + std::to_string(j) + ")";
                if (!std::isfinite(map.at(i, j))) c.fail(at, "is not a finite number");
                const double height = level.terrain.sample_height_m(i, j);
                if (!kHeightRangeM.contains(height)) {
                  c.fail(at, "height " + format_number(height) + " m is outside " +
                                 kHeightRangeM.text() + " m (terrain.height_m maps the samples)");
                }
              }
            }
          });
      !heights) {
    return heights;
  }

  const Status mask_ids = run(mask_file, [&](const Checker& c) {
    const WaterMask& mask = level.water.mask;
    if (mask.width != map.width || mask.height != map.height ||
        mask.ids.size() != static_cast<size_t>(mask.width) * mask.height) {
      c.fail("image size", std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                               " does not match the heightmap's " + std::to_string(map.width) +
                               "x" + std::to_string(map.height));
    }
    std::vector<uint8_t> known(kMaxSurfaceId + 1, 0);
    for (const WaterSurface& s : level.water.surfaces)
      if (s.id >= 1 && s.id <= kMaxSurfaceId) known[static_cast<size_t>(s.id)] = 1;
    for (int j = 0; j < mask.height; ++j) {
      for (int i = 0; i < mask.width; ++i) {
        const int id = mask.at(i, j);
        if (id != 0 && !known[static_cast<size_t>(id)]) {
          c.fail("pixel (" + std::to_string(i) + ", " + std::to_string(j) + ")",
                 "value " + std::to_string(id) + " names no surface in level.json");
        }
      }
    }
  });
  if (!mask_ids) return mask_ids;

  const FlowMap& flow = level.water.flow;
  if (flow.empty()) return Ok{};
  const std::string flow_file = (fs::path(folder_shown) / level.water.flow_file).string();
  return run(flow_file, [&](const Checker& c) {
    if (flow.width != map.width || flow.height != map.height ||
        flow.velocity_m_s.size() != static_cast<size_t>(flow.width) * flow.height) {
      c.fail("image size", std::to_string(flow.width) + "x" + std::to_string(flow.height) +
                               " does not match the water mask's " + std::to_string(map.width) +
                               "x" + std::to_string(map.height));
    }
    if (flow.format != SampleFormat::kUint8 && flow.format != SampleFormat::kUint16)
      c.fail("pixel format", "must be 8- or 16-bit integer samples");
    for (int j = 0; j < flow.height; ++j) {
      for (int i = 0; i < flow.width; ++i) {
        const glm::vec2 v = flow.at(i, j);
        // The place is spelled out only for a bad sample: a map may hold 67 million.
        if (kFlowComponentRangeMPerS.contains(v.x) && kFlowComponentRangeMPerS.contains(v.y))
          continue;
        const std::string at = "pixel (" + std::to_string(i) + ", " + std::to_string(j) + ")";
        c.in(kFlowComponentRangeMPerS, v.x, at + " x");
        c.in(kFlowComponentRangeMPerS, v.y, at + " z");
      }
    }
  });
}

SimulationGrid simulation_grid(const Terrain& terrain, const MaskBounds& bounds, double cell_m) {
  SimulationGrid grid;
  if (bounds.empty() || terrain.heightmap.width < 2 || terrain.heightmap.height < 2) return grid;
  const double sample_dx = terrain.size_m.x / (terrain.heightmap.width - 1);
  const double sample_dz = terrain.size_m.y / (terrain.heightmap.height - 1);
  // Painted extent in metres, widened by one cell each side for the pinned ring.
  const double h = cell_m;
  const glm::dvec2 lo(bounds.min_i * sample_dx - h, bounds.min_j * sample_dz - h);
  const glm::dvec2 hi(bounds.max_i * sample_dx + h, bounds.max_j * sample_dz + h);
  // Capped far above any budget before the conversion, which would overflow otherwise.
  constexpr double kCap = 1e12;
  grid.origin_m = lo;
  grid.width = static_cast<long long>(std::min(std::ceil((hi.x - lo.x) / h) + 1.0, kCap));
  grid.height = static_cast<long long>(std::min(std::ceil((hi.y - lo.y) / h) + 1.0, kCap));
  return grid;
}

Status validate_simulation_budget(const Terrain& terrain, const std::vector<WaterSurface>& surfaces,
                                  const std::vector<MaskBounds>& bounds, const std::string& file) {
  double total = 0.0;
  for (size_t i = 0; i < surfaces.size() && i < bounds.size(); ++i) {
    const WaterSurface& s = surfaces[i];
    const SimulationGrid grid = simulation_grid(terrain, bounds[i], s.sim.cell_m);
    total += grid.cells();
    if (total > static_cast<double>(kMaxSimulationCells)) {
      return Error{file, index("water.surfaces", i) + ".sim.cell_m",
                   "the simulation grids need " + format_number(total) +
                       " cells up to this surface (this one " + std::to_string(grid.width) + "x" +
                       std::to_string(grid.height) + " at " + format_number(s.sim.cell_m) +
                       " m), over the budget of " + std::to_string(kMaxSimulationCells) +
                       " cells for the whole level: use larger cells"};
    }
    if (std::max(grid.width, grid.height) > kMaxSimulationGridSide) {
      return Error{file, index("water.surfaces", i) + ".sim.cell_m",
                   "the simulation grid of this surface is " + std::to_string(grid.width) + "x" +
                       std::to_string(grid.height) + " cells at " + format_number(s.sim.cell_m) +
                       " m, over the limit of " + std::to_string(kMaxSimulationGridSide) +
                       " cells per side: use larger cells"};
    }
  }
  return Ok{};
}

}  // namespace tarn::schema
