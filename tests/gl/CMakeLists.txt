# Tests that need an OpenGL 4.5 context: headless through EGL (llvmpipe works).
add_executable(tarn_gl_tests
  gpu_wave_sim_test.cpp
  water_simulation_test.cpp)
target_link_libraries(tarn_gl_tests PRIVATE tarn_render tarn_warnings GTest::gtest_main)
target_compile_definitions(tarn_gl_tests PRIVATE TARN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(tarn_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
