#pragma once
// tarn-editor: the level editor application (window, panels, viewport). See editor_session.h.

#include "ui/editor_options.h"

namespace tarn::editor {

// Returns the process exit code; errors are printed as one `error: ...` line on stderr.
int run_editor(const EditorOptions& options);

}  // namespace tarn::editor
