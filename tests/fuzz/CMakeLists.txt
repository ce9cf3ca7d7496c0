# libFuzzer harnesses (clang, -fsanitize=fuzzer,address,undefined), built only in the `fuzz`
# preset (build-fuzz/, TARN_FUZZ=ON), which builds nothing but these and the libraries they
# need. See docs/reliability.md.
#   make fuzz FUZZ_SECONDS=N    runs each harness for N seconds over a copy of its corpus
#   ctest --preset fuzz         runs each for a fixed number of runs from its corpus (make test)
set(TARN_FUZZ_RUNS 2000 CACHE STRING "Runs of each harness in its ctest entry")
set(fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

add_custom_target(tarn_fuzzers)
function(tarn_fuzzer name)
  add_executable(${name} ${ARGN})
  add_dependencies(tarn_fuzzers ${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
  # Deterministic: a fixed seed and a fixed number of runs from the committed corpus, which is
  # read but not written (libFuzzer writes new inputs into the first folder, a scratch one in
  # the build tree); a time limit per input makes a hang a failure, the RSS limit a memory blow-up.
  set(new_inputs ${CMAKE_CURRENT_BINARY_DIR}/new-inputs/${name})
  add_test(NAME fuzz.${name}
    COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && exec \"$2\" -seed=1 -runs=$3 -timeout=60 -rss_limit_mb=2048 \"$1\" \"$4\""
            sh ${new_inputs} $<TARGET_FILE:${name}> ${TARN_FUZZ_RUNS} ${fuzz_corpus}/${name})
  # The unit tests' leak suppressions (a leak inside OpenImageIO's PNG reader, not in tarn).
  set_tests_properties(fuzz.${name} PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/unit/lsan.supp:print_suppressions=0")
endfunction()

tarn_fuzzer(level_json fuzz_level_json.cpp ${PROJECT_SOURCE_DIR}/tests/unit/level_fixture.cpp)
target_link_libraries(level_json PRIVATE tarn_level)

tarn_fuzzer(level_images fuzz_level_images.cpp)
target_link_libraries(level_images PRIVATE tarn_level PkgConfig::OIIO)

tarn_fuzzer(gltf_asset fuzz_gltf_asset.cpp)
target_link_libraries(gltf_asset PRIVATE tarn_assets)
target_compile_definitions(gltf_asset PRIVATE TARN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

tarn_fuzzer(tool_options fuzz_tool_options.cpp)
target_link_libraries(tool_options PRIVATE tarn_viewer_options tarn_simtool_options
  tarn_schedule_tool tarn_editor_options)
