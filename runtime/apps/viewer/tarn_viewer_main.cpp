// tarn-viewer LEVEL [--headless] [--size WxH] [--camera NAME] [--frames N] [--dt S]
//             [--screenshot FILE.png]
#include <cstdio>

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
  return tarn::viewer::run_viewer(*options);
}
