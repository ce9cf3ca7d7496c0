# Runs `tarn-bench scale --quick --json FILE` and checks the JSON holds the six rows of the quick
# run (two terrain sizes with the LOD on and off, two surface counts) with every reported field,
# and that the LOD draws fewer main-view triangles than the full mesh (timings are not checked).
# Usage: cmake -DTARN_BENCH=... -DOUT_DIR=... -P scale_smoke.cmake
include(${CMAKE_CURRENT_LIST_DIR}/bench_smoke.cmake)
bench_run(scale-quick.json scale --quick)
if(NOT bench_table MATCHES "\\| 513² \\| 8 \\| off \\|")
  message(FATAL_ERROR "no Markdown row for 513² samples, LOD off:\n${bench_table}")
endif()
bench_require_fields("${bench_json}" rows 6
  terrain_samples surfaces lod frame_ms main_ms capture_ms sim_ms triangles rss_mb)
# Rows 2 and 3: 513² with the LOD on, then off.
string(JSON lod_triangles GET "${bench_json}" rows 2 triangles)
string(JSON full_triangles GET "${bench_json}" rows 3 triangles)
if(NOT lod_triangles LESS full_triangles)
  message(FATAL_ERROR "the LOD drew ${lod_triangles} triangles, the full mesh ${full_triangles}")
endif()
message(STATUS "tarn-bench scale --quick wrote ${bench_count} rows")
