add_executable(tarn_unit_tests
  atomic_file_test.cpp
  buoyancy_test.cpp
  busy_stages_test.cpp
  camera_path_test.cpp
  capture_sharing_test.cpp
  document_recovery_test.cpp
  editor_big_mask_test.cpp
  editor_commands_test.cpp
  editor_feedback_test.cpp
  editor_edits_save_test.cpp
  editor_model_property_test.cpp
  editor_model_test.cpp
  editor_options_test.cpp
  editor_shortcuts_test.cpp
  editor_state_test.cpp
  fill_to_spill_test.cpp
  flow_advection_test.cpp
  flow_brush_test.cpp
  fuzz_regressions_test.cpp
  gltf_asset_test.cpp
  heightmap_proposal_test.cpp
  level_drag_test.cpp
  level_export_test.cpp
  level_fixture.cpp
  level_format_v2_test.cpp
  level_io_test.cpp
  level_validation_test.cpp
  mirror_test.cpp
  occlusion_test.cpp
  picking_test.cpp
  play_scratch_test.cpp
  reflect_test.cpp
  ridge_schedule_test.cpp
  save_faults_test.cpp
  schedule_options_test.cpp
  sim_options_test.cpp
  sim_test.cpp
  shore_field_test.cpp
  spill_basin_test.cpp
  terrain_lod_test.cpp
  terrain_mesh_test.cpp
  tool_options_test.cpp
  underwater_test.cpp
  viewer_options_test.cpp
  viewport_camera_test.cpp
  water_effects_rules_test.cpp
  water_lod_test.cpp
  water_sleep_test.cpp
  world_test.cpp)
target_link_libraries(tarn_unit_tests PRIVATE tarn_assets tarn_editor_camera tarn_editor_commands tarn_editor_launcher tarn_editor_model tarn_editor_options tarn_editor_state tarn_level tarn_level_export tarn_level_tool tarn_reflect tarn_schedule_tool tarn_sim tarn_simtool_options tarn_tool_cli tarn_viewer_options tarn_world tarn_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json PkgConfig::OIIO z)
target_include_directories(tarn_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(tarn_unit_tests PRIVATE TARN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
set(unit_test_environment "")
if(TARN_SANITIZE)
  set(unit_test_environment "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()
gtest_discover_tests(tarn_unit_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "${unit_test_environment}")
