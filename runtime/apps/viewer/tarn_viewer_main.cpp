// tarn-viewer LEVEL [--headless] [--size WxH] [--camera NAME] [--frames N] [--dt S]
//             [--screenshot FILE.png]
#include <cstdio>

#include "assets/gltf_asset.h"
#include "viewer/viewer_app.h"

int main(int argc, char** argv) {
  auto options =
      tarn::viewer::parse_viewer_options(std::vector<std::string>(argv + 1, argv + argc));
  if (!options) {
    std::fprintf(stderr, "error: %s\n", options.error().message().c_str());
    return 1;
  }
  if (options->show_help) {
    std::fputs(tarn::viewer::viewer_usage().c_str(), stdout);
    return 0;
  }
  if (options->check_asset_path) {
    const auto asset = tarn::assets::load_gltf_asset(*options->check_asset_path);
    if (!asset) {
      std::fprintf(stderr, "error: %s\n", asset.error().message().c_str());
      return 1;
    }
    std::printf("%s: %s\n", options->check_asset_path->c_str(),
                tarn::assets::summarize_asset(*asset).c_str());
    return 0;
  }
  return tarn::viewer::run_viewer(*options);
}
