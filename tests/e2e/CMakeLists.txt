# The viewer (and later the editor) in a real window under Xvfb, driven with xdotool.
add_test(NAME e2e.viewer_controls
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_controls.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.viewer_controls PROPERTIES TIMEOUT 120)
