#include "ui/editor_options.h"

#include <CLI/CLI.hpp>

#include "core/parse_number.h"

namespace tarn::editor {

namespace {

// Autosave intervals besides 0 (off): under a second would save all the time; a day is
// effectively off.
constexpr apps::NumberRange kAutosaveIntervalRangeS{1.0, 86400.0};

void declare(CLI::App& app, EditorOptions& o) {
  apps::add_positional(
      app, "LEVEL", o.level_path,
      "a level folder or its level.json to open\n(default: none; File > New/Open)");
  apps::add_size_option(app, o.width, o.height, "window size in pixels (default 1280x720)");
  apps::add_value(app, "--autosave", "S",
                  "seconds between autosaves to the recovery folder\n(default 120; 0 = off)",
                  [&o](const std::string& text) {
                    const auto s = parse_number<double>(text);
                    if (!s || (*s != 0.0 && !kAutosaveIntervalRangeS.contains(*s))) {
                      return "needs seconds between autosaves, 0 (off) or " +
                             kAutosaveIntervalRangeS.text();
                    }
                    o.autosave_interval_s = *s;
                    return std::string();
                  });
}

}  // namespace

const apps::ToolInterface<EditorOptions> kEditorCommandLine{
    .usage = "tarn-editor [LEVEL] [options]",
    .about = "",
    .declare = declare,
    .check = nullptr,
    .footer =
        "Recovery copies go to $XDG_STATE_HOME/tarn/recovery (else "
        "~/.local/state/tarn/recovery), the\nrecent files list to "
        "$XDG_CONFIG_HOME/tarn/recent.json (else ~/.config/tarn/recent.json).\nPress F1 "
        "in the editor for every shortcut.\n",
};

}  // namespace tarn::editor
