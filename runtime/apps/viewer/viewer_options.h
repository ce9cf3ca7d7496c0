#pragma once
// tarn-viewer's command line, parsed into a value (no GL here, so it is unit-tested).

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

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
  std::vector<DropPoint> drops;  // ripples dropped at frame 0 (--drop X,Z)
  bool gpu_water = false;        // --water-sim gpu: wave-model surfaces step on the GPU
  float exposure = 1.0f;         // multiplies the HDR scene before tone mapping
  // --check-asset FILE: load one glTF/GLB, print its summary and exit (no LEVEL needed).
  std::optional<std::string> check_asset_path;
  bool show_help = false;
};

inline constexpr double kDefaultHeadlessDtS = 1.0 / 60.0;

// Parses argv[1..]; an Error names the option and the reason.
Result<ViewerOptions> parse_viewer_options(const std::vector<std::string>& args);
std::string viewer_usage();

}  // namespace tarn::viewer
