# slosh::pipeline_study — `slosh study`: study files and presets, the stages over tank x fill x motion,
# comparisons, tables, plots, report, job-array shares.
file(GLOB SLOSH_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slosh_add_library(pipeline_study ${SLOSH_STUDY_SOURCES})
target_link_libraries(slosh_pipeline_study
                      PUBLIC slosh::pipeline_dag slosh::spectra slosh::analytic slosh::solver
                             tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                      PRIVATE slosh::pipeline_analysis)
# Where the bundled study lives in the source tree (`slosh study` with no FILE).
target_compile_definitions(slosh_pipeline_study PRIVATE SLOSH_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
