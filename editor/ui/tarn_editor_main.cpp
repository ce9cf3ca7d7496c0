// tarn-editor [LEVEL] [--size WxH] [--autosave S]
#include <cstdio>

#include "ui/editor_app.h"

int main(int argc, char** argv) {
  auto options =
      tarn::editor::parse_editor_options(std::vector<std::string>(argv + 1, argv + argc));
  if (!options) {
    std::fprintf(stderr, "error: %s\n", options.error().message().c_str());
    return 1;
  }
  if (options->show_help) {
    std::fputs(tarn::editor::editor_usage().c_str(), stdout);
    return 0;
  }
  return tarn::editor::run_editor(*options);
}
