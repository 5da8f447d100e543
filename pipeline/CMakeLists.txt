# pipeline/: four libraries, one per folder (ARCHITECTURE.md, "Targets and folders", has the rule of who
# may include whom; tests/layering checks it):
#   dag/      slosh::pipeline_dag       the stage-agnostic task runner
#   analysis/ slosh::pipeline_analysis  CSV columns, interpolation, correlation, fits, glob, HTML helpers
#   study/    slosh::pipeline_study     `slosh study`: study files, presets, stages, tables, plots, report
#   verify/   slosh::pipeline_verify    `slosh verify`: the verification catalogue
add_subdirectory(dag)
add_subdirectory(analysis)
add_subdirectory(study)
add_subdirectory(verify)
