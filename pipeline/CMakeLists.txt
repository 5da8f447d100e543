# slosh::pipeline — study files, the oneTBB flow graph over cases, comparisons, tables, plots, report, verify.
file(GLOB SLOSH_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slosh_add_library(pipeline ${SLOSH_PIPELINE_SOURCES})
target_link_libraries(slosh_pipeline PUBLIC slosh::spectra slosh::analytic slosh::solver
                                            tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
