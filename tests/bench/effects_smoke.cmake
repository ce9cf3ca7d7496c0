# Runs `tarn-bench effects --quick --json FILE` from the source tree and checks the JSON holds
# its four rows (tone_balance and underwater, Twin Lakes and the pool) with every reported
# field (timings are not checked).
# Usage: cmake -DTARN_BENCH=... -DSOURCE_DIR=... -DOUT_DIR=... -P effects_smoke.cmake
include(${CMAKE_CURRENT_LIST_DIR}/bench_smoke.cmake)
bench_run(effects-quick.json effects --quick --root "${SOURCE_DIR}")
if(NOT bench_table MATCHES "\\| twin-lakes \\| dive \\| 2.5 \\| underwater \\|")
  message(FATAL_ERROR "no Markdown row for the dive camera:\n${bench_table}")
endif()
bench_require_fields("${bench_json}" rows 4
  level camera t_s effect frame_on_ms frame_off_ms water_on_ms water_off_ms)
message(STATUS "tarn-bench effects --quick wrote ${bench_count} rows")
