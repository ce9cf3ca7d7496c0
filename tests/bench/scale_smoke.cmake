# Runs `tarn-bench scale --quick --json FILE` and checks the JSON holds the seven rows of the
# quick run (two terrain sizes with the LOD on and off, two surface counts with the water LOD,
# the larger once more with full water grids) with every reported field, and that the LODs
# draw fewer main-view triangles than the full meshes (timings are not checked).
# Usage: cmake -DTARN_BENCH=... -DOUT_DIR=... -P scale_smoke.cmake
include(${CMAKE_CURRENT_LIST_DIR}/bench_smoke.cmake)
bench_run(scale-quick.json scale --quick)
if(NOT bench_table MATCHES "\\| 513² \\| 8 \\| off \\|")
  message(FATAL_ERROR "no Markdown row for 513² samples, LOD off:\n${bench_table}")
endif()
bench_require_fields("${bench_json}" rows 7
  terrain_samples surfaces lod frame_ms main_ms capture_ms sim_ms triangles rss_mb water_lod
  water_triangles)
# Rows 2 and 3: 513² with the LOD on, then off.
string(JSON lod_triangles GET "${bench_json}" rows 2 triangles)
string(JSON full_triangles GET "${bench_json}" rows 3 triangles)
if(NOT lod_triangles LESS full_triangles)
  message(FATAL_ERROR "the LOD drew ${lod_triangles} triangles, the full mesh ${full_triangles}")
endif()
# Rows 5 and 6: 16 surfaces with the water LOD, then with a vertex per cell.
string(JSON lod_water GET "${bench_json}" rows 5 water_triangles)
string(JSON full_water GET "${bench_json}" rows 6 water_triangles)
if(NOT lod_water LESS full_water)
  message(FATAL_ERROR "the water LOD drew ${lod_water} triangles, full grids ${full_water}")
endif()
message(STATUS "tarn-bench scale --quick wrote ${bench_count} rows")
