// tarn-editor [LEVEL] [--size WxH] [--autosave S] (`tarn-editor --help`, README.md)
#include "ui/editor_app.h"

int main(int argc, char** argv) {
  return tarn::apps::run_tool(tarn::editor::kEditorCommandLine, argc, argv,
                              tarn::editor::run_editor);
}
