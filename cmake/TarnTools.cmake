# The tools: every executable target named tarn-* defined under runtime/ or editor/, found by
# walking those folders' targets, so a new tool (runtime/apps/NAME/) is installed and has its
# --version checked without being listed anywhere. Test helpers live under tests/ and are
# not tools (tarn-bench, built from tests/bench, is checked for --version but not installed).
function(tarn_collect_tools out_var)
  set(tools "")
  set(pending ${ARGN})
  while(pending)
    list(POP_FRONT pending dir)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "EXECUTABLE" AND target MATCHES "^tarn-")
        list(APPEND tools ${target})
      endif()
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    list(APPEND pending ${subdirs})
  endwhile()
  list(SORT tools)
  set(${out_var} ${tools} PARENT_SCOPE)
endfunction()
