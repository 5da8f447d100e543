# Tests of the verification harness (pipeline/verify).
# unit: the harness itself (rows, judgement, json schema, failure detection, --only), seconds.
slosh_add_test(verify_unit SOURCES test_harness.cpp LIBS slosh::pipeline_verify LABEL unit)
target_include_directories(verify_unit PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/verify/src)

# verification: `slosh verify --level quick` must exit 0 (every case passed; skipped cases, when the shared
# data is absent, make ctest report SKIPPED through exit code 77). Budget: <= 10 min on 2 cores (aim 6).
add_test(NAME verify_quick
         COMMAND slosh verify --level quick --out ${CMAKE_CURRENT_BINARY_DIR}/verify-quick --quiet --force
                 --skipped-exit-code 77)
set_tests_properties(verify_quick PROPERTIES LABELS verification SKIP_RETURN_CODE 77 TIMEOUT 1200)
