# Pipeline tests. Unit: the task runner on dummy graphs, the shared analysis, the study-file parser.
# Validation: the smoke study.
slosh_add_test(test_pipeline_dag SOURCES test_dag.cpp test_dag_degraded.cpp LIBS slosh::pipeline_dag LABEL unit)
slosh_add_test(test_pipeline_dag_shared SOURCES test_dag_shared.cpp LIBS slosh::pipeline_dag LABEL unit)
slosh_add_test(test_pipeline_analysis SOURCES test_analysis.cpp test_damped_fit.cpp LIBS slosh::pipeline_analysis
               LABEL unit)
slosh_add_test(test_pipeline_study SOURCES test_study.cpp test_study_errors.cpp LIBS slosh::pipeline_study slosh::pipeline_analysis
               LABEL unit)
target_include_directories(test_pipeline_study PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/study/src
                                                       ${PROJECT_SOURCE_DIR}/pipeline/dag/src)
# SimulationConfig's field table against to_json, the simulate options (through the executable) and the
# study keys.
slosh_add_test(test_config_fields SOURCES test_config_fields.cpp LIBS slosh::pipeline_study LABEL unit)
target_compile_definitions(test_config_fields PRIVATE SLOSH_BIN="$<TARGET_FILE:slosh>")
add_dependencies(test_config_fields slosh)
# Internals of the distributed runs: the MpiExecutor's scheduler, the ETA over ranks, --shard parsing.
slosh_add_test(test_pipeline_distribute SOURCES test_distribute.cpp LIBS slosh::pipeline_study LABEL unit)
target_include_directories(test_pipeline_distribute PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/study/src
                                                            ${PROJECT_SOURCE_DIR}/pipeline/dag/src)
# End-to-end `slosh study --preset smoke` (budget: a few minutes on 2 cores).
slosh_add_test(test_pipeline_study_run SOURCES test_study_run.cpp LIBS nlohmann_json::nlohmann_json LABEL validation)
target_compile_definitions(test_pipeline_study_run PRIVATE SLOSH_BIN="$<TARGET_FILE:slosh>"
                                                       SLOSH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(test_pipeline_study_run slosh)

# `slosh study` under mpirun and as job-array shards, against a local run of the same study (loopback; a few
# minutes on 2 cores). The fixture writes the local reference tables once per ctest run.
set(SLOSH_DIST_REF ${CMAKE_CURRENT_BINARY_DIR}/distributed-reference)
set(SLOSH_DIST_THREE ${CMAKE_CURRENT_SOURCE_DIR}/data/three-cases.toml)
add_test(NAME distributed_reference
         COMMAND sh -c "rm -rf '${SLOSH_DIST_REF}' && '$<TARGET_FILE:slosh>' study --preset smoke --quiet --threads 2 --out '${SLOSH_DIST_REF}/smoke' && '$<TARGET_FILE:slosh>' study '${SLOSH_DIST_THREE}' --preset tests --quiet --threads 2 --out '${SLOSH_DIST_REF}/three'")
set_tests_properties(distributed_reference PROPERTIES FIXTURES_SETUP distributed_reference LABELS validation
                                                       TIMEOUT 1200)
if(SLOSH_WITH_MPI)
  set(SLOSH_DIST_MPI 1)
else()
  set(SLOSH_DIST_MPI 0)
endif()
slosh_add_test(test_pipeline_distributed SOURCES test_distributed.cpp LIBS nlohmann_json::nlohmann_json
               LABEL validation PROPERTIES FIXTURES_REQUIRED distributed_reference TIMEOUT 1200)
target_compile_definitions(
  test_pipeline_distributed PRIVATE SLOSH_BIN="$<TARGET_FILE:slosh>" SLOSH_TEST_REF="${SLOSH_DIST_REF}"
                                    SLOSH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                    SLOSH_TEST_WITH_MPI=${SLOSH_DIST_MPI} SLOSH_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_pipeline_distributed slosh)
