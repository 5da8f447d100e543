# Tests of the verification harness (pipeline/verify).
# unit: the harness itself (rows, judgement, json schema, failure detection, --only), seconds.
slosh_add_test(verify_unit SOURCES test_harness.cpp LIBS slosh::pipeline_verify LABEL unit)
target_include_directories(verify_unit PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/verify/src)

# verification: `slosh verify --level quick`, split by the data a case reads. verify_quick: the cases that
# need nothing under ../shared must pass (exit 0) in any clone. verify_quick_data: those that read the
# records or the published spectra; when the shared data is absent they are skipped and ctest reports
# SKIPPED through exit code 77. verify_quick is the longest test (800 s alone on an idle AVX2-only 2-core
# EPYC, 694 s of one core the 3D decay): its COST makes a fresh build's ctest start it first, beside the
# rest, instead of last; its TIMEOUT is a hang guard with room for a slower machine, not a speed bound.
add_test(NAME verify_quick
         COMMAND slosh verify --level quick --data none --out ${CMAKE_CURRENT_BINARY_DIR}/verify-quick --quiet
                 --force)
set_tests_properties(verify_quick PROPERTIES LABELS verification TIMEOUT 2700 COST 10000)
add_test(NAME verify_quick_data
         COMMAND slosh verify --level quick --data shared --out ${CMAKE_CURRENT_BINARY_DIR}/verify-quick-data
                 --quiet --force --skipped-exit-code 77)
set_tests_properties(verify_quick_data PROPERTIES LABELS verification SKIP_RETURN_CODE 77 TIMEOUT 1200)
