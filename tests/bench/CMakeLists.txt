# tarn-bench: the benchmark suites, one file per suite (bench_<suite>.cpp), dispatched by
# tarn_bench_main.cpp. Timings are reported (docs/benchmarks.md), never asserted.
add_executable(tarn-bench
  bench_effects.cpp
  bench_paint.cpp
  bench_reflections.cpp
  bench_scale.cpp
  tarn_bench_main.cpp)
target_link_libraries(tarn-bench PRIVATE tarn_big_level tarn_editor_model tarn_render tarn_tool_cli tarn_warnings
  nlohmann_json::nlohmann_json)

# Smoke runs of the suites (timings not checked): each SCRIPT runs its suite in quick mode and
# checks the JSON it writes, with the helpers of bench_smoke.cmake.
function(add_bench_smoke name script timeout_s)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DTARN_BENCH=$<TARGET_FILE:tarn-bench>
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout_s})
endfunction()

# The effects suite: a row per effect and level with every reported field.
add_bench_smoke(bench.effects_quick_writes_json effects_smoke.cmake 300)
# The paint suite writes well-formed JSON with its dab and stroke rows.
add_bench_smoke(bench.paint_quick_writes_json paint_smoke.cmake 120)
# The reflections suite: five policy rows with every reported field, and a sweep over surface
# counts with both reflection lookups.
add_bench_smoke(bench.reflections_quick_writes_json reflections_smoke.cmake 300)
# The scale suite: a row per terrain size and LOD setting and per surface count, each with
# every reported field.
add_bench_smoke(bench.scale_quick_writes_json scale_smoke.cmake 300)
