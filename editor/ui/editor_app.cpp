#include "ui/editor_app.h"

#include <cstdio>
#include <cstdlib>

#include "gl/gl_context.h"
#include "level/level_io.h"
#include "ui/editor_session.h"

namespace tarn::editor {

int run_editor(const EditorOptions& options) {
  // A level named on the command line must load: bad input is refused before any window opens,
  // with the same one-line error every tool prints.
  if (!options.level_path.empty()) {
    auto loaded = load_level(options.level_path);
    if (!loaded) {
      std::fprintf(stderr, "error: %s\n", loaded.error().message().c_str());
      return 1;
    }
  }
  // The editor is a window or nothing; say so in its own words (the GL layer's message
  // suggests the viewer's --headless).
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    std::fprintf(stderr,
                 "error: display: no display (DISPLAY is not set); the editor needs a window "
                 "(tarn-viewer LEVEL --headless renders without one)\n");
    return 1;
  }
  auto window = gl::Window::create(options.width, options.height, "tarn-editor");
  if (!window) {
    std::fprintf(stderr, "error: %s\n", window.error().message().c_str());
    return 1;
  }
  EditorSession session(options, std::move(*window));
  return session.run();
}

}  // namespace tarn::editor
