# tarn-bench: the benchmark suites, one file per suite (bench_<suite>.cpp), dispatched by
# tarn_bench_main.cpp. Timings are reported (docs/benchmarks.md), never asserted.
add_executable(tarn-bench
  bench_paint.cpp
  bench_reflections.cpp
  bench_scale.cpp
  tarn_bench_main.cpp)
target_link_libraries(tarn-bench PRIVATE tarn_big_level tarn_editor_model tarn_render tarn_tool_cli tarn_warnings
  nlohmann_json::nlohmann_json)

# A smoke run: the paint suite in quick mode writes well-formed JSON (timings not checked).
add_test(NAME bench.paint_quick_writes_json
  COMMAND ${CMAKE_COMMAND} -DTARN_BENCH=$<TARGET_FILE:tarn-bench>
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/paint_smoke.cmake)
set_tests_properties(bench.paint_quick_writes_json PROPERTIES TIMEOUT 120)

# Smoke runs of the reflections suite: five policy rows with every reported field, and a
# sweep over surface counts with both reflection lookups.
add_test(NAME bench.reflections_quick_writes_json
  COMMAND ${CMAKE_COMMAND} -DTARN_BENCH=$<TARGET_FILE:tarn-bench>
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/reflections_smoke.cmake)
set_tests_properties(bench.reflections_quick_writes_json PROPERTIES TIMEOUT 300)

# A smoke run of the scale suite: a row per terrain size and LOD setting and per surface count,
# each with every reported field.
add_test(NAME bench.scale_quick_writes_json
  COMMAND ${CMAKE_COMMAND} -DTARN_BENCH=$<TARGET_FILE:tarn-bench>
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/scale_smoke.cmake)
set_tests_properties(bench.scale_quick_writes_json PROPERTIES TIMEOUT 300)
