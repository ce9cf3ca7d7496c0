# tarn_editor_model: edit operations, brush, undo history, the document with its saves
# and autosave, recent files. Pure: no GL, no ImGui include path, so it builds under the
# sanitizers with the unit tests.
add_library(tarn_editor_model STATIC
  brush.cpp
  controls.cpp
  dirty_tiles.cpp
  flow_brush.cpp
  document.cpp
  heightmap_proposal.cpp
  level_editor.cpp
  level_editor_flow.cpp
  recent_files.cpp
  terrain_view.cpp
  undo_history.cpp)
target_include_directories(tarn_editor_model PUBLIC ${PROJECT_SOURCE_DIR}/editor)
target_link_libraries(tarn_editor_model PUBLIC tarn_level tarn_sim tarn_reflect tarn_world tarn_core
  PRIVATE tarn_warnings nlohmann_json::nlohmann_json)
