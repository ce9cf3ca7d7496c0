# tarn_editor_model: edit operations, brush, undo stack (no GL, no ImGui).
