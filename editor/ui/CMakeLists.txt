# tarn-editor: the Dear ImGui level editor.

# The command line, parsed without GL so the unit tests can cover it.
add_library(tarn_editor_options STATIC editor_options.cpp)
target_include_directories(tarn_editor_options PUBLIC ${PROJECT_SOURCE_DIR}/editor)
target_link_libraries(tarn_editor_options PUBLIC tarn_tool_cli PRIVATE tarn_warnings)

# The command table's data part: ids, labels, chords, menus, lookup and the bindings' rules
# (no GL, no ImGui; the keys, the menus, the Help window and the README test all read it).
add_library(tarn_editor_commands STATIC commands.cpp)
target_include_directories(tarn_editor_commands PUBLIC ${PROJECT_SOURCE_DIR}/editor)
target_link_libraries(tarn_editor_commands PRIVATE tarn_warnings)

# The plain state the panels and tools share (tool and brush, view toggles, props, the water and
# schedule previews, the status line): no GL, no ImGui.
add_library(tarn_editor_state STATIC busy_stages.cpp editor_state.cpp status_line.cpp)
target_include_directories(tarn_editor_state PUBLIC ${PROJECT_SOURCE_DIR}/editor)
target_link_libraries(tarn_editor_state PUBLIC tarn_reflect tarn_world tarn_editor_commands
  PRIVATE tarn_warnings)

# The viewport camera: orbit, top-down, zoom toward the cursor, framing the selection, flying
# (no GL, no input library: the session feeds it pixels, keys held and dt).
add_library(tarn_editor_camera STATIC viewport_camera.cpp)
target_include_directories(tarn_editor_camera PUBLIC ${PROJECT_SOURCE_DIR}/editor)
target_link_libraries(tarn_editor_camera PUBLIC tarn_level PRIVATE tarn_warnings)

# Starting tarn-viewer for Play and its scratch folders (processes and files, no GL).
add_library(tarn_editor_launcher STATIC viewer_launcher.cpp)
target_include_directories(tarn_editor_launcher PUBLIC ${PROJECT_SOURCE_DIR}/editor)
target_link_libraries(tarn_editor_launcher PUBLIC tarn_core PRIVATE tarn_warnings)

# The libraries above are GL-free: they build with the unit tests (tests/unit), also under the
# sanitizers. The application needs GL, GLFW and ImGui.
if(TARN_UNIT_TESTS_ONLY)
  return()
endif()

# The application.
add_executable(tarn-editor
  command_ui.cpp
  edit_widgets.cpp
  editor_app.cpp
  editor_camera_input.cpp
  editor_flow_tool.cpp
  editor_panels.cpp
  editor_session.cpp
  mask_overlay.cpp
  props_panel.cpp
  schedule_panel.cpp
  surface_panel.cpp
  tarn_editor_main.cpp
  water_tools.cpp)
target_link_libraries(tarn-editor PRIVATE tarn_editor_options tarn_editor_camera tarn_editor_commands
  tarn_editor_state tarn_editor_launcher tarn_editor_model tarn_level_export tarn_render
  tarn_reflect tarn_imgui_layer tarn_warnings)

add_test(NAME editor.cli_interface
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/editor_cli.sh $<TARGET_FILE_DIR:tarn-editor>
          ${PROJECT_SOURCE_DIR})
