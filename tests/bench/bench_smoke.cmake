# What every tarn-bench smoke script shares (include()d by *_smoke.cmake, which run with
# -DTARN_BENCH=... -DOUT_DIR=... [-DSOURCE_DIR=...] -P).

# Runs `tarn-bench ARGS... --json OUT_DIR/JSON_NAME`; fails the test on a non-zero exit, else
# sets bench_table (stdout) and bench_json (the file's text) in the caller.
function(bench_run json_name)
  set(json_file "${OUT_DIR}/${json_name}")
  file(REMOVE "${json_file}")
  execute_process(COMMAND "${TARN_BENCH}" ${ARGN} --json "${json_file}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE table ERROR_VARIABLE errors)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tarn-bench ${ARGN} failed (${rc}): ${errors}")
  endif()
  file(READ "${json_file}" json)
  string(JSON suite ERROR_VARIABLE json_error GET "${json}" suite)
  if(json_error)
    message(FATAL_ERROR "malformed JSON in ${json_file}: ${json_error}")
  endif()
  set(bench_table "${table}" PARENT_SCOPE)
  set(bench_json "${json}" PARENT_SCOPE)
endfunction()

# Fails unless JSON's array KEY has EXPECTED entries (or at least 1 when EXPECTED is "any")
# and each entry has every field in FIELDS...; sets bench_count in the caller.
function(bench_require_fields json key expected)
  string(JSON count ERROR_VARIABLE json_error LENGTH "${json}" ${key})
  if(json_error OR count LESS 1 OR (NOT expected STREQUAL "any" AND NOT count EQUAL expected))
    message(FATAL_ERROR "expected ${expected} entries in \"${key}\", got ${count}: ${json_error}")
  endif()
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    foreach(field ${ARGN})
      string(JSON value ERROR_VARIABLE json_error GET "${json}" ${key} ${i} ${field})
      if(json_error)
        message(FATAL_ERROR "${key}[${i}] has no ${field}: ${json_error}")
      endif()
    endforeach()
  endforeach()
  set(bench_count ${count} PARENT_SCOPE)
endfunction()
