add_test(NAME viewer.bad_input_is_refused_with_one_line
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_bad_input.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.bad_input_is_refused_with_one_line PROPERTIES TIMEOUT 300)

add_test(NAME viewer.check_asset
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_check_asset.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})

# The Khronos validator over every asset the loader accepts; skipped unless installed.
add_test(NAME viewer.accepted_gltf_is_valid
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.accepted_gltf_is_valid PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# tarn-level through the real binary; its exports read back by tarn-viewer --check-asset.
add_test(NAME level_tool.cli_interface
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/level_tool_cli.sh $<TARGET_FILE_DIR:tarn-level>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(level_tool.cli_interface PROPERTIES TIMEOUT 300)

# The Khronos validator over the export of every sample level; skipped unless installed.
add_test(NAME level_tool.export_is_valid_gltf
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/level_export_validator.sh $<TARGET_FILE_DIR:tarn-level>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(level_tool.export_is_valid_gltf PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

add_test(NAME viewer.help_and_headless_smoke
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_smoke.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})

if(TARGET tarn-levelgen)
  add_test(NAME levelgen.reproduces_committed_levels
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/levelgen_reproducible.sh
            $<TARGET_FILE_DIR:tarn-levelgen> ${PROJECT_SOURCE_DIR})
endif()

add_test(NAME sim.cli_interface
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim_cli.sh $<TARGET_FILE_DIR:tarn-sim>)
set_tests_properties(sim.cli_interface PROPERTIES TIMEOUT 300)

add_test(NAME schedule.cli_interface
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/schedule_cli.sh $<TARGET_FILE_DIR:tarn-schedule>
          ${PROJECT_SOURCE_DIR})

add_test(NAME dependency_rule.pure_libraries_have_no_gl
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pure_libraries_have_no_gl.sh ${PROJECT_SOURCE_DIR})

add_test(NAME bench.cli_interface
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli.sh $<TARGET_FILE_DIR:tarn-bench>)

# Every tool's --version prints the project's one version (TARN_TOOL_TARGETS: the tools found
# under runtime/ and editor/, cmake/TarnTools.cmake; tarn-bench is built from tests/bench).
add_test(NAME tools.version_is_the_project_version
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/version_cli.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_VERSION} ${TARN_TOOL_TARGETS} tarn-bench)
