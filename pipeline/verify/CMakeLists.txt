# slosh::pipeline_verify — `slosh verify`: the catalogue of verification cases, run on the task runner.
file(GLOB SLOSH_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slosh_add_library(pipeline_verify ${SLOSH_VERIFY_SOURCES})
target_link_libraries(slosh_pipeline_verify PUBLIC slosh::pipeline_dag slosh::pipeline_analysis slosh::spectra
                                                   slosh::analytic slosh::solver nlohmann_json::nlohmann_json)
# Where the shared folder is looked for beside the source tree (default_shared_dir()).
target_compile_definitions(slosh_pipeline_verify PRIVATE SLOSH_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
