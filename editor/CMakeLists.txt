# The level editor. editor/model is pure (no GL, no ImGui) and builds under the sanitizers
# with the unit tests; editor/ui is the Dear ImGui application, tarn-editor, with a few GL-free
# libraries (options, the command table, the viewer launcher) that build in the same way.
add_subdirectory(model)
add_subdirectory(ui)
