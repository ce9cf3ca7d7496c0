#pragma once
// tarn-editor's command line, parsed into a value (no GL, no ImGui here, so it is unit-tested).

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "model/document.h"  // kDefaultAutosaveIntervalS

namespace tarn::editor {

struct EditorOptions {
  std::string level_path;  // empty: start with no level open (File > New or Open)
  int width = 1280;        // window size in pixels
  int height = 720;
  double autosave_interval_s = kDefaultAutosaveIntervalS;  // 0 = autosave off
  bool show_help = false;
};

// Parses argv[1..]; an Error names the option and the reason.
Result<EditorOptions> parse_editor_options(const std::vector<std::string>& args);
std::string editor_usage();

}  // namespace tarn::editor
