#pragma once
// tarn-editor's command line, parsed into a value (no GL, no ImGui here, so it is unit-tested).
// Every option is declared once in editor_options.cpp; `tarn-editor --help` lists them.

#include <optional>
#include <string>
#include <vector>

#include "common/command_line.h"
#include "model/document.h"  // kDefaultAutosaveIntervalS

namespace tarn::editor {

struct EditorOptions {
  std::string level_path;  // empty: start with no level open (File > New or Open)
  int width = 1280;        // window size in pixels
  int height = 720;
  double autosave_interval_s = kDefaultAutosaveIntervalS;  // 0 = autosave off
};

// apps::parse_command_line(kEditorCommandLine, args) parses argv[1..] (an Error names the
// option and the reason); apps::help_text() is --help.
extern const apps::ToolInterface<EditorOptions> kEditorCommandLine;

}  // namespace tarn::editor
