# Pipeline tests. Unit: the task runner on dummy graphs, the study-file parser. Validation: the smoke study.
slosh_add_test(test_pipeline_dag SOURCES test_dag.cpp test_dag_degraded.cpp LIBS slosh::pipeline_dag LABEL unit)
slosh_add_test(test_pipeline_study SOURCES test_study.cpp test_study_errors.cpp LIBS slosh::pipeline LABEL unit)
# End-to-end `slosh study --preset smoke` (budget: a few minutes on 2 cores).
slosh_add_test(test_pipeline_study_run SOURCES test_study_run.cpp LIBS nlohmann_json::nlohmann_json LABEL validation)
target_compile_definitions(test_pipeline_study_run PRIVATE SLOSH_BIN="$<TARGET_FILE:slosh>")
add_dependencies(test_pipeline_study_run slosh)
