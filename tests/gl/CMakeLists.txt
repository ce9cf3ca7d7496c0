# Tests that need an OpenGL 4.5 context: headless through EGL (llvmpipe works).
add_executable(tarn_gl_tests
  gl_error_log_test.cpp
  gpu_wave_sim_test.cpp
  occlusion_test.cpp
  pool_level.cpp
  reflection_march_test.cpp
  reflection_sharing_test.cpp
  terrain_cracks_test.cpp
  underwater_render_test.cpp
  water_effects_test.cpp
  water_heights_test.cpp
  water_lod_render_test.cpp
  water_probes_test.cpp
  water_render_test.cpp)
target_link_libraries(tarn_gl_tests PRIVATE tarn_render tarn_warnings GTest::gtest_main)
target_include_directories(tarn_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(tarn_gl_tests PRIVATE TARN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(tarn_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The level the water shader's golden images render (tests/golden/levels/pool is its output).
add_executable(tarn-test-levels make_test_levels.cpp pool_level.cpp)
target_link_libraries(tarn-test-levels PRIVATE tarn_level tarn_warnings)
add_test(NAME test_levels.pool_is_reproducible
  COMMAND bash -c "out=$(mktemp -d) && trap 'rm -rf $out' EXIT && \"$1\" \"$out\" >/dev/null && \
for f in level.json terrain.png water.png; do cmp \"$out/pool/$f\" \"$2/tests/golden/levels/pool/$f\" || exit 1; done"
  _ $<TARGET_FILE:tarn-test-levels> ${PROJECT_SOURCE_DIR})
