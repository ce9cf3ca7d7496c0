// tarn-viewer LEVEL [options]: a level in a window, or rendered headless. Its options are
// declared once in viewer_options.cpp: `tarn-viewer --help` lists them, README.md explains them.
#include <cstdio>

#include "assets/gltf_asset.h"
#include "viewer/viewer_app.h"

namespace {

// --check-asset FILE: one summary line for a glTF/GLB (exit 0), or its error (exit 1).
int check_asset(const std::string& path) {
  const auto asset = tarn::assets::load_gltf_asset(path);
  if (!asset) return tarn::apps::report(asset.error());
  std::printf("%s: %s\n", path.c_str(), tarn::assets::summarize_asset(*asset).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return tarn::apps::run_tool(tarn::viewer::kViewerCommandLine, argc, argv,
                              [](const tarn::viewer::ViewerOptions& o) {
                                if (o.check_asset_path) return check_asset(*o.check_asset_path);
                                return tarn::viewer::run_viewer(o);
                              });
}
