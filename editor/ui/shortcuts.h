#pragma once
// Every keyboard and mouse shortcut of the editor, as one table: the Help window (F1) lists it
// and the README copies it, so the two cannot drift apart from what the code binds by much.

#include <span>

namespace tarn::editor {

struct Shortcut {
  const char* keys;    // "Ctrl+S"
  const char* action;  // "Save"
};

std::span<const Shortcut> editor_shortcuts();

}  // namespace tarn::editor
