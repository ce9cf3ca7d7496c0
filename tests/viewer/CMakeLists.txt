# What tarn-viewer draws and writes, checked without a golden image: repeatability, the window
# against the headless path, ripples, exposure, --trace against tarn-schedule.
# The same command gives the same image, bit for bit (fixed time step, no clocks).
add_test(NAME viewer.headless_is_repeatable
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/headless_repeatable.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})
# The window path (GLFW under Xvfb) draws what the headless path draws.
add_test(NAME viewer.window_matches_headless
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_matches_headless.sh
          $<TARGET_FILE_DIR:tarn-viewer> ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.headless_is_repeatable viewer.window_matches_headless
  PROPERTIES TIMEOUT 300)

# A --drop shows as a local ripple in the rendered frame.
add_test(NAME viewer.drop_makes_a_visible_ripple
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drop_ripple.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.drop_makes_a_visible_ripple PROPERTIES TIMEOUT 300)

# HDR rendering with a tone-mapping exposure.
add_test(NAME viewer.exposure_scales_the_hdr_scene
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/exposure.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})

# tarn-viewer --trace: the same JSON lines as tarn-schedule for the same camera path.
add_test(NAME viewer.trace_matches_tarn_schedule
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_trace.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.trace_matches_tarn_schedule PROPERTIES TIMEOUT 300)

# Reflections show at the default --frames 1 (a first capture is shown at once, not blended in
# from the sky): the water differs from the same render with no captures.
add_test(NAME viewer.frame_one_shows_reflections
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/frame_one_reflects.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.frame_one_shows_reflections PROPERTIES TIMEOUT 300)
