# Golden images of the sample levels, rendered headless through EGL.
set(GOLDEN_OUT ${CMAKE_BINARY_DIR}/golden-out)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/images.list golden_cases REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/images.list)
foreach(line IN LISTS golden_cases)
  separate_arguments(words UNIX_COMMAND "${line}")
  list(POP_FRONT words name)
  add_test(NAME golden.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden_image.sh check $<TARGET_FILE_DIR:tarn-viewer>
            ${PROJECT_SOURCE_DIR} ${GOLDEN_OUT} ${name} ${words})
  set_tests_properties(golden.${name} PROPERTIES TIMEOUT 300)
endforeach()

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

# Golden scheduling traces of the sample levels (tarn-schedule, no GPU).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/traces.list trace_cases REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/traces.list)
foreach(line IN LISTS trace_cases)
  separate_arguments(words UNIX_COMMAND "${line}")
  list(POP_FRONT words name)
  add_test(NAME golden.trace.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden_trace.sh check $<TARGET_FILE_DIR:tarn-schedule>
            ${PROJECT_SOURCE_DIR} ${GOLDEN_OUT} ${name} ${words})
endforeach()

# HDR rendering with a tone-mapping exposure.
add_test(NAME viewer.exposure_scales_the_hdr_scene
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/exposure.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})

# tarn-viewer --trace: the same JSON lines as tarn-schedule for the same camera path.
add_test(NAME viewer.trace_matches_tarn_schedule
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_trace.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.trace_matches_tarn_schedule PROPERTIES TIMEOUT 300)
