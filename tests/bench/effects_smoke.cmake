# Runs `tarn-bench effects --quick` on the pool for two effects and checks the JSON holds one
# row per effect with every reported field (timings are not checked).
# Usage: cmake -DTARN_BENCH=... -DSOURCE_DIR=... -DOUT_DIR=... -P effects_smoke.cmake
include(${CMAKE_CURRENT_LIST_DIR}/bench_smoke.cmake)
bench_run(effects-quick.json effects --quick --level ${SOURCE_DIR}/tests/golden/levels/pool
  --effect terrain_materials --effect shoreline)
if(NOT bench_table MATCHES "\\| shoreline \\|")
  message(FATAL_ERROR "no Markdown row for shoreline:\n${bench_table}")
endif()
bench_require_fields("${bench_json}" rows 2
  effect frame_ms_on frame_ms_off main_ms_on main_ms_off water_ms_on water_ms_off)
message(STATUS "tarn-bench effects --quick wrote ${bench_count} rows")
