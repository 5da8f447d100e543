# slosh::pipeline_analysis — CSV columns by name (probes.csv, health.csv), interpolation, correlation,
# line / power-law / free-decay fits, glob matching, the HTML text helpers. Used by the study, the
# verification catalogue and the tests; depends on common and GSL only.
file(GLOB SLOSH_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slosh_add_library(pipeline_analysis ${SLOSH_ANALYSIS_SOURCES})
target_link_libraries(slosh_pipeline_analysis PUBLIC GSL::gsl nlohmann_json::nlohmann_json)
