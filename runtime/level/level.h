#pragma once
// The level model shared by the editor and the runtime: plain data, no GL, no file IO
// (see level_io.h). Units are metres, +Y up, right-handed; the terrain spans
// x in [0, size_x], z in [0, size_z]. Scalars read from JSON are doubles so that a value
// written as 42.1 is saved as 42.1 again.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace tarn {

// How the heightmap's samples are stored on disk; kept so a save writes the same format.
enum class SampleFormat { kUint8, kUint16, kHalf, kFloat };

// A grid of samples over the terrain extent: sample (i, j) lies at
// x = i * size_x / (width - 1), z = j * size_z / (height - 1); image row j is z.
struct Heightmap {
  int width = 0;
  int height = 0;
  std::vector<float> values;  // normalised 0..1 (any value for float formats), row-major
  SampleFormat format = SampleFormat::kUint16;

  float at(int i, int j) const { return values[static_cast<size_t>(j) * width + i]; }
  bool operator==(const Heightmap&) const = default;
};

// 16-bit surface ids per sample, same grid as the heightmap: 0 = dry, k = surface id k.
struct WaterMask {
  int width = 0;
  int height = 0;
  std::vector<uint16_t> ids;

  uint16_t at(int i, int j) const { return ids[static_cast<size_t>(j) * width + i]; }
  bool operator==(const WaterMask&) const = default;
};

// Flow velocity per sample, same grid as the water mask (docs/level-format.md, "Flow map"):
// x and z components in m/s. A sample's flow belongs to the surface that owns it in the mask;
// flow on dry samples is kept but not used. Empty (0x0): the level has no flow map, the water
// is still everywhere, and the level needs only format version 1.
struct FlowMap {
  int width = 0;
  int height = 0;
  std::vector<glm::vec2> velocity_m_s;          // (x, z) per sample, row-major
  SampleFormat format = SampleFormat::kUint16;  // kUint8 or kUint16: how the file stores it

  bool empty() const { return width == 0; }
  glm::vec2 at(int i, int j) const { return velocity_m_s[static_cast<size_t>(j) * width + i]; }
  bool operator==(const FlowMap&) const = default;
};

struct Terrain {
  std::string heightmap_file = "terrain.png";  // relative to the level folder
  glm::dvec2 size_m{512.0, 512.0};             // extent along x and z
  glm::dvec2 height_m{0.0, 80.0};              // world height of sample value 0 and 1
  Heightmap heightmap;

  // World height of sample (i, j).
  double sample_height_m(int i, int j) const;
  // Bilinear height at a world point, clamped to the terrain extent.
  double height_at_m(double x_m, double z_m) const;
  bool operator==(const Terrain&) const = default;
};

struct FogSettings {
  glm::dvec3 color{0.05, 0.22, 0.25};  // linear RGB, 0..1
  double density = 0.12;               // per metre of water travelled
  bool operator==(const FogSettings&) const = default;
};

enum class SimModel { kWave, kColumns };

struct SimSettings {
  SimModel model = SimModel::kWave;
  double cell_m = 1.0;      // grid spacing h
  double wave_speed = 5.0;  // c, metres per second
  double damping = 0.99;    // velocity factor per step, in (0, 1]
  bool operator==(const SimSettings&) const = default;
};

struct ReflectionSettings {
  double scale = 0.5;       // capture resolution relative to the view, in (0, 1]
  double importance = 1.0;  // grade multiplier, >= 0
  bool operator==(const ReflectionSettings&) const = default;
};

struct WaterSurface {
  int id = 1;  // 1..65535, the value painted into the mask
  std::string name;
  double level_m = 0.0;  // world height of the still surface
  FogSettings fog;
  SimSettings sim;
  ReflectionSettings reflection;
  bool operator==(const WaterSurface&) const = default;
};

struct Water {
  std::string mask_file = "water.png";
  WaterMask mask;
  std::string flow_file = "flow.png";  // written and read only when `flow` is not empty
  FlowMap flow;
  std::vector<WaterSurface> surfaces;

  const WaterSurface* find(int id) const;
  bool operator==(const Water&) const = default;
};

// A key of a prop's path: where the prop's origin is at time t_s (a boat's route).
struct PropPathKey {
  double t_s = 0.0;
  glm::dvec3 position_m{0.0};
  bool operator==(const PropPathKey&) const = default;
};

// Keys at strictly increasing times, sampled like camera paths (Catmull-Rom); the prop
// faces along the path. Empty: the prop does not follow a path.
struct PropPath {
  std::vector<PropPathKey> keys;
  bool loop = false;  // wrap around after the last key (which must equal the first)
  bool operator==(const PropPath&) const = default;
};

struct Prop {
  std::string asset;  // glTF/GLB path relative to the level folder
  glm::dvec3 position_m{0.0};
  double yaw_deg = 0.0;
  double scale = 1.0;
  bool floating = false;         // bobs on the water: buoyancy from floaters through its bounds
  bool obstacle = false;         // pins the water cells under it: waves reflect off it
  double density_kg_m3 = 500.0;  // of the whole bounding box, for floating props (water: 1000)
  PropPath path{};               // (braces: aggregate-initialised Props may leave it out)
  bool operator==(const Prop&) const = default;
};

enum class SchedulePolicy { kGraded, kEveryFrame, kRoundRobin, kNearest };

struct ScheduleWeights {
  double distance = 1.0;
  double angle = 1.0;
  double area = 1.0;
  double staleness = 1.0;
  bool operator==(const ScheduleWeights&) const = default;
};

struct ScheduleSettings {
  SchedulePolicy policy = SchedulePolicy::kGraded;
  int captures_per_frame = 2;
  double budget_ms = 0.0;  // 0 = no time budget, only the capture count
  ScheduleWeights weights;
  bool interpolate = true;
  // Near-level sharing's error bound, screen pixels: a group may show the capture of a parallel
  // plane at another height when that is off by at most this much (0 = never share).
  double share_px = 1.0;
  bool operator==(const ScheduleSettings&) const = default;
};

// What the water shader does. Every effect can be switched off, for debugging and for golden
// tests of each effect on its own (the viewer's keys 1-9 toggle them at run time).
struct WaterEffects {
  bool reflection = true;      // planar captures; off: the sky alone is reflected
  bool refraction = true;      // the scene under the surface, bent by the normal
  bool fresnel = true;         // Schlick; off: reflection and refraction mix evenly
  bool fog = true;             // exp(-density * distance through water)
  bool specular = true;        // the sun's highlight
  bool detail_normals = true;  // the animated fBm normal layers
  bool displacement = true;    // simulated heights raise the mesh and bend the normal
  // The terrain's layered procedural material (grass, rock, shore, wet band; TerrainMaterial);
  // off: the plain height-and-slope colouring.
  bool terrain_materials = true;
  // Water faded out where it is shallow (no hard line at the terrain) and a foam band along
  // the simulated waterline.
  bool shoreline = true;
  // Reflection-refraction tone balance (2007 thesis): the refraction brightened under dark
  // reflections and darkened under bright ones, by render.tone_balance_strength.
  bool tone_balance = true;
  // The view from under a surface (level/underwater.h): fog over the ray's path under water,
  // the surface from below (Snell's window, total internal reflection outside it).
  bool underwater = true;
  bool foam = true;      // whitecaps where the simulated water is excited (2007)
  bool caustics = true;  // sunlight focused by the simulated waves onto the bed
  bool operator==(const WaterEffects&) const = default;
};

// Each effect's name in the level format and on command lines, in the order of the viewer's
// keys (viewer_app.cpp, effect_key: 1-9, 0, then F2 on).
struct WaterEffectFlag {
  const char* name;  // "detail_normals"
  bool WaterEffects::*flag;
  // The level format version that added the flag: a level that switches a version-2 flag off
  // needs version 2, and a version-1 file lists only the version-1 flags.
  int since_version = 1;
  // For people: "detail normals".
  std::string label() const {
    std::string text = name;
    for (char& c : text)
      if (c == '_') c = ' ';
    return text;
  }
};
inline constexpr std::array<WaterEffectFlag, 13> kWaterEffectFlags = {
    {{"reflection", &WaterEffects::reflection},
     {"refraction", &WaterEffects::refraction},
     {"fresnel", &WaterEffects::fresnel},
     {"fog", &WaterEffects::fog},
     {"specular", &WaterEffects::specular},
     {"detail_normals", &WaterEffects::detail_normals},
     {"displacement", &WaterEffects::displacement},
     {"terrain_materials", &WaterEffects::terrain_materials, 2},
     {"shoreline", &WaterEffects::shoreline, 2},
     {"tone_balance", &WaterEffects::tone_balance, 2},
     {"underwater", &WaterEffects::underwater, 2},
     {"foam", &WaterEffects::foam, 2},
     {"caustics", &WaterEffects::caustics, 2}}};

// The terrain's procedural layers (effect terrain_materials, docs/water-rendering.md): grass
// below, dry grass on high ground, rock where the ground is steeper than rock_slope_deg,
// shore colour within shore_band_m of the nearest water, and a darker wet band up to
// wet_band_m above that water's level. Colours are linear RGB albedo, 0..1.
struct TerrainMaterial {
  glm::dvec3 grass_color{0.16, 0.30, 0.08};
  glm::dvec3 dry_color{0.42, 0.38, 0.24};  // the highest ground
  glm::dvec3 rock_color{0.40, 0.38, 0.35};
  glm::dvec3 shore_color{0.52, 0.46, 0.33};  // sand; a darker brown reads as mud
  double rock_slope_deg = 35.0;              // slope from the horizontal where rock takes over
  double shore_band_m = 3.0;                 // horizontal distance from the water's edge
  double wet_band_m = 0.35;                  // height above the water's level that is wet
  // Wavelengths of the two procedural detail layers, metres: the coarse one varies the colour
  // over patches, the fine one over a few steps.
  glm::dvec2 detail_scales_m{14.0, 1.6};
  bool operator==(const TerrainMaterial&) const = default;
};

struct RenderSettings {
  WaterEffects effects;
  TerrainMaterial terrain_material;
  double fresnel_exponent = 5.0;  // Schlick's power; 5 is the physical fit
  double distortion = 0.04;       // lookup offset per unit of normal tilt, in screen fractions
  // How far the tone balance moves the refraction's brightness, [0, 1]: 0 leaves it as it is,
  // 1 doubles it under a black reflection and darkens it to nothing under a bright one.
  double tone_balance_strength = 0.5;
  // Excitement foam's fading rate, 1/s: foam *= exp(-rate * dt) (sim/excitement_foam.h).
  double foam_decay_per_s = 0.8;
  // The depth below the still level (m) the caustic pattern is splatted at: where its light
  // is focused as the bed there would see it (render/water_surface_effects.h).
  double caustics_depth_m = 2.0;
  bool operator==(const RenderSettings&) const = default;
};

// How much water is stepped (docs/simulation.md, "Sleeping surfaces"): surfaces farther from
// the camera than wake_distance_m, or out of view, sleep; of the rest the nearest are stepped
// until max_cells_per_step is spent. The defaults keep the sample levels' water all awake.
struct SimulationSettings {
  double wake_distance_m = 2000.0;  // from the camera to a surface's box
  int max_cells_per_step = 0;       // cells of the awake surfaces' grids together; 0 = no budget
  bool operator==(const SimulationSettings&) const = default;
};

struct CameraKey {
  double t_s = 0.0;
  glm::dvec3 position_m{0.0};
  glm::dvec3 look_at_m{0.0};
  bool operator==(const CameraKey&) const = default;
};

// A named camera path: keys at strictly increasing times, sampled with camera_path.h.
struct CameraPath {
  std::vector<CameraKey> keys;
  double fov_deg = 55.0;  // vertical field of view
  bool loop = false;      // wrap around after the last key instead of holding it
  bool operator==(const CameraPath&) const = default;
};

struct Level {
  std::string name;
  Terrain terrain;
  Water water;
  std::vector<Prop> props;
  ScheduleSettings schedule;
  RenderSettings render;
  SimulationSettings simulation;
  std::map<std::string, CameraPath> cameras;  // sorted by name, so saves are stable
  bool operator==(const Level&) const = default;
};

// The newest level format this program reads and writes (docs/level-format.md, "Versions").
inline constexpr int kLevelFormatVersion = 2;
// The oldest format version that can hold `level`: 2 when it uses a version-2 feature (a
// flow map; a render setting added with issue 16 away from its default: a version-2 effect
// switched off, terrain_material, tone_balance_strength, foam_decay_per_s,
// caustics_depth_m), else 1. A save writes this number, so a level that uses nothing new keeps the
// bytes of a version-1 file. Every version-2 feature is listed here, and only here.
int required_format_version(const Level& level);

const char* to_string(SimModel model);
const char* to_string(SchedulePolicy policy);
// Every policy, in the order names are listed in messages.
inline constexpr std::array<SchedulePolicy, 4> kSchedulePolicies = {
    SchedulePolicy::kGraded, SchedulePolicy::kEveryFrame, SchedulePolicy::kRoundRobin,
    SchedulePolicy::kNearest};
// The policy whose to_string() is `name`; none for anything else.
std::optional<SchedulePolicy> schedule_policy_named(std::string_view name);
const char* to_string(SampleFormat format);

}  // namespace tarn
