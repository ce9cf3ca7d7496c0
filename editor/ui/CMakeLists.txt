# tarn-editor: the Dear ImGui level editor.

# The command line, parsed without GL so the unit tests can cover it.
add_library(tarn_editor_options STATIC editor_options.cpp)
target_include_directories(tarn_editor_options PUBLIC ${PROJECT_SOURCE_DIR}/editor)
target_link_libraries(tarn_editor_options PUBLIC tarn_tool_cli PRIVATE tarn_warnings)

# The shortcut table (the Help window's list; a test holds the README's copy to it).
add_library(tarn_editor_shortcuts STATIC shortcuts.cpp)
target_include_directories(tarn_editor_shortcuts PUBLIC ${PROJECT_SOURCE_DIR}/editor)
target_link_libraries(tarn_editor_shortcuts PRIVATE tarn_warnings)

# Starting tarn-viewer for Play and its scratch folders (processes and files, no GL).
add_library(tarn_editor_launcher STATIC viewer_launcher.cpp)
target_include_directories(tarn_editor_launcher PUBLIC ${PROJECT_SOURCE_DIR}/editor)
target_link_libraries(tarn_editor_launcher PUBLIC tarn_core PRIVATE tarn_warnings)

add_executable(tarn_editor_ui_tests ${PROJECT_SOURCE_DIR}/tests/unit/editor_options_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/unit/editor_shortcuts_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/unit/play_scratch_test.cpp)
target_link_libraries(tarn_editor_ui_tests PRIVATE tarn_editor_options tarn_editor_shortcuts
  tarn_editor_launcher tarn_warnings GTest::gtest_main)
target_compile_definitions(tarn_editor_ui_tests PRIVATE TARN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(tarn_editor_ui_tests TEST_PREFIX "editor_ui." DISCOVERY_TIMEOUT 60)

# The application.
add_executable(tarn-editor
  editor_app.cpp
  editor_panels.cpp
  editor_session.cpp
  mask_overlay.cpp
  tarn_editor_main.cpp
  viewport_camera.cpp)
target_link_libraries(tarn-editor PRIVATE tarn_editor_options tarn_editor_shortcuts
  tarn_editor_launcher tarn_editor_model tarn_render
  tarn_reflect imgui_backends tarn_warnings)

add_test(NAME editor.cli_interface
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/editor_cli.sh $<TARGET_FILE_DIR:tarn-editor>
          ${PROJECT_SOURCE_DIR})
