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
