add_executable(tarn_unit_tests
  camera_path_test.cpp
  level_fixture.cpp
  level_io_test.cpp
  level_validation_test.cpp
  viewer_options_test.cpp)
target_link_libraries(tarn_unit_tests PRIVATE tarn_level tarn_viewer_options tarn_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json PkgConfig::OIIO z)
include(GoogleTest)
gtest_discover_tests(tarn_unit_tests DISCOVERY_TIMEOUT 60)
