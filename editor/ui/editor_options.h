#pragma once
// tarn-editor's command line, parsed into a value (no GL, no ImGui here, so it is unit-tested).

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace tarn::editor {

inline constexpr double kDefaultAutosaveIntervalS = 120.0;

struct EditorOptions {
  std::string level_path;  // empty: start with no level open (File > New or Open)
  int width = 1280;        // window size in pixels
  int height = 720;
  double autosave_interval_s = kDefaultAutosaveIntervalS;  // 0 = autosave off
  // Where recent files and crash-recovery copies live; empty = the per-user default
  // ($XDG_STATE_HOME/tarn, else ~/.local/state/tarn). Tests give a private folder.
  std::string state_dir;
  bool show_help = false;
};

// Parses argv[1..]; an Error names the option and the reason.
Result<EditorOptions> parse_editor_options(const std::vector<std::string>& args);
std::string editor_usage();

}  // namespace tarn::editor
