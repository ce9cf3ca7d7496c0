# Runs `tarn-bench reflections --quick --json FILE` and checks the JSON holds a row per policy
# with the fields docs/benchmarks.md reports (timings are not checked, only their presence),
# and that wasted captures are counted among the captures.
# Usage: cmake -DTARN_BENCH=... -DSOURCE_DIR=... -DOUT_DIR=... -P reflections_smoke.cmake
include(${CMAKE_CURRENT_LIST_DIR}/bench_smoke.cmake)
bench_run(reflections-quick.json reflections --quick --level "${SOURCE_DIR}/levels/terraces")
set(table "${bench_table}")
set(json "${bench_json}")
if(NOT table MATCHES "\\| graded \\| yes \\|")
  message(FATAL_ERROR "no Markdown row for graded with interpolation:\n${table}")
endif()
bench_require_fields("${json}" rows 6 policy interpolate captures_per_frame frame_ms psnr_db
  pop_p99 lookup surfaces capture_ms wasted captures_counted water_ms water_px)
set(count ${bench_count})
math(EXPR last "${count} - 1")
# The budget holds: every scored policy captured at most 2 groups per frame.
foreach(i RANGE 1 ${last})
  string(JSON captures GET "${json}" rows ${i} captures_per_frame)
  if(captures GREATER 2)
    message(FATAL_ERROR "row ${i} captured ${captures} per frame, over the budget of 2")
  endif()
endforeach()
foreach(i RANGE ${last})
  string(JSON wasted GET "${json}" rows ${i} wasted)
  string(JSON counted GET "${json}" rows ${i} captures_counted)
  if(wasted GREATER counted)
    message(FATAL_ERROR "row ${i}: ${wasted} wasted of only ${counted} captures")
  endif()
endforeach()
message(STATUS "tarn-bench reflections --quick wrote ${count} rows")

# --sweep with both lookups on terraces (24 surfaces): cuts of 16 and 24, each six policies (graded twice: sharing on and off)
# per lookup, in one run.
bench_run(reflections-quick-sweep.json reflections --quick --sweep --lookup both
  --level "${SOURCE_DIR}/levels/terraces")
set(json "${bench_json}")
bench_require_fields("${json}" rows 24 surfaces lookup)
set(count ${bench_count})
set(expected "16 plain;16 march;24 plain;24 march")
set(seen "")
foreach(i RANGE 0 23 6)
  string(JSON surfaces GET "${json}" rows ${i} surfaces)
  string(JSON lookup GET "${json}" rows ${i} lookup)
  list(APPEND seen "${surfaces} ${lookup}")
endforeach()
if(NOT seen STREQUAL expected)
  message(FATAL_ERROR "sweep rows are (${seen}), expected (${expected})")
endif()
message(STATUS "tarn-bench reflections --quick --sweep --lookup both wrote ${count} rows")
