# The test main's exit codes (doctest_main.cpp), run as `cmake -DEXE=... -P check_test_main.cmake`:
# a skip-decorated case selected alone exits 77 without running (its body would exit 3), --no-skip runs it,
# a plain case exits 0, a filter matching no case exits 1.
function(expect rc)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE got OUTPUT_QUIET ERROR_QUIET)
  if(NOT got EQUAL ${rc})
    message(FATAL_ERROR "${EXE} ${ARGN}: exit ${got}, expected ${rc}")
  endif()
endfunction()
expect(77 "--test-case=selftest: a skip-decorated case")
expect(3 "--test-case=selftest: a skip-decorated case" --no-skip)
expect(0 "--test-case=selftest: a plain case")
expect(1 "--test-case=selftest: no such case")
