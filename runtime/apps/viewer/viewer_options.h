#pragma once
// tarn-viewer's command line, parsed into a value (no GL here, so it is unit-tested). Every
// option is declared once in viewer_options.cpp; `tarn-viewer --help` lists them.

#include <optional>
#include <string>
#include <vector>

#include "common/command_line.h"
#include "level/level.h"
#include "level/terrain_lod.h"
#include "reflect/reflection_scheduler.h"
#include "world/water_lod.h"

namespace tarn::viewer {

// A world point (metres) where a ripple is dropped into whichever surface lies there.
struct DropPoint {
  float x_m = 0.0f;
  float z_m = 0.0f;
  bool operator==(const DropPoint&) const = default;
};

struct ViewerOptions {
  std::string level_path;
  bool headless = false;
  int width = 1280;
  int height = 720;
  std::optional<std::string> camera;  // named camera path; default view when absent
  std::optional<int> frames;          // headless default 1; window default: until closed
  std::optional<double> dt_s;         // fixed time step; headless default 1/60
  std::optional<std::string> screenshot_png;
  // --sequence DIR: every sequence_every-th frame as DIR/frame-NNNNN.png (N the frame number);
  // in a window as the window shows it, HUD and overlay included.
  std::optional<std::string> sequence_dir;
  int sequence_every = 1;
  std::vector<DropPoint> drops;  // ripples dropped at frame 0 (--drop X,Z)
  bool gpu_water = false;        // --water-sim gpu: wave-model surfaces step on the GPU
  float exposure = 1.0f;         // multiplies the HDR scene before tone mapping
  // --terrain-error-px: the terrain LOD's screen-space error bound, pixels (0: the full mesh).
  double terrain_error_px = kDefaultTerrainErrorPx;
  // --water-lod-px: the pixels a drawn water cell may cover (world/water_lod.h; 0: a vertex
  // per simulation cell).
  double water_lod_px = world::kDefaultWaterLodPx;
  // --check-asset FILE: load one glTF/GLB, print its summary and exit (no LEVEL needed).
  std::optional<std::string> check_asset_path;
  reflect::ScheduleOverrides schedule;  // of the level's, as tarn-schedule takes them
  // --no-occlusion: plan the reflections by the surfaces' bounds, not by the visible water
  // pixels the GPU counted (as tarn-schedule --no-occlusion does without the estimate).
  bool no_occlusion = false;
  std::optional<std::string> trace_jsonl;  // --trace: one JSON line per rendered frame
  // --effects: which water effects are on, replacing the level's; absent = the level's.
  std::optional<WaterEffects> effects;
  bool overlay = false;  // start with the reflection overlay shown (key O toggles it)
  // --heights-view M: the water coloured by its simulated height, full colour at M metres
  // (key H toggles it, at M or WaterRenderer::kDefaultHeightsViewM).
  std::optional<float> heights_view_m;
  // --reflection-lookup march: each capture's reflection found by marching the reflected ray
  // through the capture's depth instead of projecting the water point (plain, the default).
  bool reflection_march = false;
  // --memory-report (headless): resident memory sampled from /proc/self/statm after the warm-up
  // (the first tenth of the frames) and every 100 frames after it; one line with its largest
  // growth over the warm-up's (the soak test reads it).
  bool memory_report = false;
};

// "all", "none", "all,-NAME[,-NAME...]" (every effect but the named ones), or a comma-separated
// list of kWaterEffectFlags' names: the effects that are on. None for anything else.
std::optional<WaterEffects> parse_effects(const std::string& list);

inline constexpr double kDefaultHeadlessDtS = 1.0 / 60.0;

// The command line: apps::parse_command_line(kViewerCommandLine, args) parses argv[1..] (an
// Error names the option and the reason), apps::help_text() is --help, apps::run_tool() the main.
extern const apps::ToolInterface<ViewerOptions> kViewerCommandLine;

}  // namespace tarn::viewer
