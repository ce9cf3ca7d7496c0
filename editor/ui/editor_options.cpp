#include "ui/editor_options.h"

#include "core/parse_number.h"

namespace tarn::editor {

std::string editor_usage() {
  return R"(usage: tarn-editor [LEVEL] [options]
  LEVEL              a level folder or its level.json to open (default: none; File > New/Open)
  --size WxH         window size in pixels (default 1280x720)
  --autosave S       seconds between autosaves to the recovery folder (default 120; 0 = off)
  --help             this text
Recovery copies go to $XDG_STATE_HOME/tarn/recovery (else ~/.local/state/tarn/recovery), the
recent files list to $XDG_CONFIG_HOME/tarn/recent.json (else ~/.config/tarn/recent.json).
Press F1 in the editor for every shortcut.
)";
}

Result<EditorOptions> parse_editor_options(const std::vector<std::string>& args) {
  EditorOptions options;
  auto fail = [](const std::string& option, const std::string& reason) {
    return Error{"", option, reason};
  };
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    auto value = [&]() -> std::optional<std::string> {
      if (k + 1 >= args.size()) return std::nullopt;
      return args[++k];
    };
    if (arg == "--help" || arg == "-h") {
      options.show_help = true;
    } else if (arg == "--size") {
      auto v = value();
      if (!v) return fail(arg, "needs a value like 1280x720");
      auto size = parse_pixel_size(*v);
      if (!size) {
        return fail(arg, "expected WxH like 1280x720, each side between 16 and 8192 pixels, got '" +
                             *v + "'");
      }
      options.width = size->width;
      options.height = size->height;
    } else if (arg == "--autosave") {
      auto v = value();
      auto s = v ? parse_number<double>(*v) : std::nullopt;
      // An interval under a second would save all the time; a day is effectively off.
      if (!s || (*s != 0.0 && (*s < 1.0 || *s > 86400.0))) {
        return fail(arg, "needs seconds between autosaves, 0 (off) or in [1, 86400]");
      }
      options.autosave_interval_s = *s;
    } else if (arg.starts_with("-")) {
      return fail(arg, "unknown option (see --help)");
    } else if (options.level_path.empty()) {
      options.level_path = arg;
    } else {
      return fail(arg, "only one LEVEL may be given");
    }
  }
  return options;
}

}  // namespace tarn::editor
