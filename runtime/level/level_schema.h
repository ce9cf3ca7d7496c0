#pragma once
// The rules of a valid level, written once: the range of every value, per-section validators
// and the simulation's cell budget. The loader (level_io.cpp), the editor model
// (LevelEditor), the editor's sliders and the command lines all use these, so a value one of
// them accepts the others accept too (docs/level-format.md lists the same limits).
//
// Each validator returns the first broken rule as Error{file, place, reason}: `file` is the
// level.json as messages show it (may be empty), `place` the field path.

#include <cmath>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "level/level.h"
#include "level/water_bounds.h"

namespace tarn::schema {

// Heightmap and mask sides, in samples; checked from the image header before allocating.
inline constexpr int kMaxImageSide = 8192;
inline constexpr int kMinImageSide = 2;

// A closed range [min, max], or (min, max] when min_exclusive. NaN and infinities are never in
// a range.
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool min_exclusive = false;

  bool contains(double v) const {
    return std::isfinite(v) && (min_exclusive ? v > min : v >= min) && v <= max;
  }
  // "[0, 1]" or "(0, 1]", for messages.
  std::string text() const;
};

// --- terrain ---
inline constexpr Range kTerrainSizeRangeM{0.0, 100000.0, true};  // each side, metres
// World heights: both ends of terrain.height_m, every terrain sample and every water level.
// Deeper than the deepest ocean and higher than the highest mountain, and small enough that
// any difference of two heights is exact enough in float on the GPU.
inline constexpr Range kHeightRangeM{-20000.0, 20000.0};

// --- water surfaces ---
inline constexpr int kMaxSurfaceId = 65535;  // ids are the mask's 16-bit values
// Surfaces per level. Each costs the simulation, the renderer and the scheduler a pass of its
// own over its part of the level; the count keeps a crafted level of thousands of one-sample
// surfaces from taking minutes to open.
inline constexpr int kMaxSurfaces = 256;
inline constexpr Range kFogColorRange{0.0, 1.0};         // linear RGB
inline constexpr Range kFogDensityRangePerM{0.0, 10.0};  // 10/m: opaque after 10 cm
inline constexpr Range kCellSizeRangeM{0.05, 1000.0};    // simulation grid spacing h
inline constexpr Range kWaveSpeedRangeMPerS{0.01, 100.0};
// With the two ranges above, c/h <= 2000 per second, so a 1/60 s frame takes at most 48
// sub-steps (sim::substeps_for) on any grid.
inline constexpr Range kDampingRange{0.0, 1.0, true};  // velocity factor per step
inline constexpr Range kReflectionScaleRange{0.0, 1.0, true};
inline constexpr Range kImportanceRange{0.0, 1000.0};
// Cells of all surfaces' simulation grids together (each grid covers its surface's painted
// bounds plus a ring, at its cell size). About 75 bytes per cell in the viewer (CPU fields,
// GPU height textures, water mesh), so this keeps the simulation under about 1.3 GB.
inline constexpr long long kMaxSimulationCells = 16ll * 1024 * 1024;
// Cells per side of one surface's simulation grid: its heights are a GL texture and a water
// mesh of that size (GL 4.5 guarantees 16384 per side; 8192 matches the level images' limit).
// A 100 km strip at 1 m cells is under the cell budget but once made a 100,002-wide texture
// that glTexStorage2D refused.
inline constexpr long long kMaxSimulationGridSide = 8192;

// --- props and paths ---
inline constexpr Range kPositionRangeM{-1.0e6, 1.0e6};  // any world coordinate of a key or prop
inline constexpr Range kYawRangeDeg{-360.0, 360.0};
inline constexpr Range kPropScaleRange{0.01, 100.0};
inline constexpr Range kPropDensityRangeKgM3{1.0, 20000.0};
inline constexpr Range kKeyTimeRangeS{-1.0e6, 1.0e6};  // prop and camera path keys
inline constexpr double kMinKeySpacingS = 1e-3;        // between consecutive keys

// --- schedule, render, cameras ---
inline constexpr int kMinCapturesPerFrame = 0;
inline constexpr int kMaxCapturesPerFrame = 64;
inline constexpr Range kBudgetRangeMs{0.0, 1000.0};
inline constexpr Range kScheduleWeightRange{0.0, 1000.0};
inline constexpr Range kSharePxRange{0.0, 64.0};  // near-level sharing's bound, screen pixels
inline constexpr Range kFresnelExponentRange{0.5, 16.0};
inline constexpr Range kDistortionRange{0.0, 0.25};
// render.terrain_material (TerrainMaterial)
inline constexpr Range kTerrainColorRange{0.0, 1.0};  // linear RGB albedo
// Rock's slope threshold from the horizontal: 0 would make every flat field rock, 90 none.
inline constexpr Range kRockSlopeRangeDeg{0.0, 90.0, true};
inline constexpr Range kShoreBandRangeM{0.0, 1000.0};  // 0: no shore layer
inline constexpr Range kWetBandRangeM{0.0, 100.0};     // 0: no wet band
inline constexpr Range kDetailScaleRangeM{0.01, 10000.0};
inline constexpr Range kToneBalanceStrengthRange{0.0, 1.0};
inline constexpr Range kFoamDecayRangePerS{0.01, 20.0};  // foam's fading rate, 1/s
inline constexpr Range kCausticsDepthRangeM{0.1, 20.0};  // the caustic splat's bed depth
inline constexpr Range kFieldOfViewRangeDeg{1.0, 179.0};

// --- simulation budget (SimulationSettings) ---
inline constexpr Range kWakeDistanceRangeM{0.0, 1.0e6};
// Cells stepped per step; 0 is no budget, and more than every grid together is no budget
// either, so the range ends at kMaxSimulationCells.
inline constexpr Range kMaxCellsPerStepRange{0.0, static_cast<double>(kMaxSimulationCells)};

// The image formats a level may name, by extension (lower case, with the dot): the heightmap
// PNG, TIFF or OpenEXR, the water mask PNG. The loader also checks the file's first bytes.
enum class ImageFormat { kPng, kTiff, kOpenExr };
const char* to_string(ImageFormat format);  // "png", "tiff", "openexr": OpenImageIO's names
// The format a file name's extension names, if it is one of `allowed`.
std::optional<ImageFormat> image_format_for(const std::string& file_name,
                                            std::span<const ImageFormat> allowed);
inline constexpr std::array<ImageFormat, 3> kHeightmapFormats = {
    ImageFormat::kPng, ImageFormat::kTiff, ImageFormat::kOpenExr};
inline constexpr std::array<ImageFormat, 1> kMaskFormats = {ImageFormat::kPng};
inline constexpr std::array<ImageFormat, 1> kFlowFormats = {ImageFormat::kPng};

// --- flow map (level format version 2) ---
// Each flow component (x and z) in [-kMaxFlowSpeedMPerS, kMaxFlowSpeedMPerS] m/s: faster than
// a mountain stream's 3-5 m/s, within what an 8-bit map still resolves (0.08 m/s a step).
inline constexpr double kMaxFlowSpeedMPerS = 10.0;
inline constexpr Range kFlowComponentRangeMPerS{-kMaxFlowSpeedMPerS, kMaxFlowSpeedMPerS};
// The stored encoding, signed-normalised around the middle value (GL's SNORM rule shifted by
// half the range): 16-bit v = (s - 32768) / 32767 * max, 8-bit v = (s - 128) / 127 * max, the
// lowest value (0) clamped to -max like SNORM's -32768. So 32768 (128) is exactly still water.
float flow_from_stored(uint16_t stored, SampleFormat format);
// The nearest stored value; `velocity_m_s` is clamped into the range first.
uint16_t flow_to_stored(float velocity_m_s, SampleFormat format);
// The flow map's file name (when the level has one): a .png path inside the folder, naming
// neither level.json nor the other images.
Status validate_flow_file(const Level& level, const std::string& file);

// --- echoing user text in messages ---
// `text` as messages may show it: unchanged when it is plain printable ASCII without quotes,
// else as a JSON string literal ("a\nb", "\u001b[31m"), so no echoed key, name or path can
// break the one-line error or reach the terminal as a control sequence.
std::string printable(std::string_view text);
// Always the JSON string literal, quotes included.
std::string json_literal(std::string_view text);
// `parent.key` with the key quoted as above ("cameras.\"a\\nb\"").
std::string field_place(const std::string& parent, std::string_view key);

// --- validators, one per section (fields only; nothing here reads a file) ---
// A path inside level.json: relative, inside the folder (no ".."), no control characters.
Status validate_relative_path(const std::string& path, const std::string& place,
                              const std::string& file);
Status validate_terrain(const Terrain& terrain, const std::string& file);
// One surface at `place` ("water.surfaces[2]"): level, fog, simulation, reflection.
Status validate_surface(const WaterSurface& surface, const std::string& place,
                        const std::string& file);
// The list: count, ids (range, unique) and each surface.
Status validate_surfaces(const std::vector<WaterSurface>& surfaces, const std::string& file);
Status validate_prop(const Prop& prop, const std::string& place, const std::string& file);
Status validate_schedule(const ScheduleSettings& schedule, const std::string& file);
Status validate_render(const RenderSettings& render, const std::string& file);
Status validate_simulation(const SimulationSettings& simulation, const std::string& file);
Status validate_camera(const std::string& name, const CameraPath& path, const std::string& file);
// Everything above for a whole level, plus the rules between sections (file names).
Status validate_fields(const Level& level, const std::string& file);

// --- the images and the simulation budget (need the decoded images) ---
// The heightmap's size and samples (finite, heights within kHeightRangeM), the mask's size
// and ids, and the flow map's (if any) size, format and velocities; messages name the image
// files inside `folder_shown`.
Status validate_images(const Level& level, const std::string& folder_shown);

// The simulation grid of one surface: its painted bounds widened by one cell all round, at
// its cell size (make_surface_field builds exactly this grid). Sizes are computed in doubles
// and capped, so a tiny cell cannot overflow them.
struct SimulationGrid {
  glm::dvec2 origin_m{0.0};
  long long width = 0;
  long long height = 0;
  double cells() const { return static_cast<double>(width) * static_cast<double>(height); }
};
SimulationGrid simulation_grid(const Terrain& terrain, const MaskBounds& bounds, double cell_m);
// Refuses surfaces whose grids together exceed kMaxSimulationCells, or one of whose grids is
// wider or taller than kMaxSimulationGridSide (the budget is checked first); `bounds[i]` are the
// painted bounds of surfaces[i] (painted_bounds(level.water)).
Status validate_simulation_budget(const Terrain& terrain, const std::vector<WaterSurface>& surfaces,
                                  const std::vector<MaskBounds>& bounds, const std::string& file);

}  // namespace tarn::schema
