# tarn-editor: the Dear ImGui level editor.
