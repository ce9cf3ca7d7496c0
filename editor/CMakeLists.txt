# The level editor. editor/model is pure (no GL, no ImGui) and builds under the sanitizers
# with the unit tests; editor/ui is the Dear ImGui application, tarn-editor.
add_subdirectory(model)
if(NOT TARN_UNIT_TESTS_ONLY)
  add_subdirectory(ui)
endif()
