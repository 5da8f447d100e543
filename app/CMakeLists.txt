# The thin `slosh` executable: CLI11 subcommands, one file per component (cmd_*.cpp).
file(GLOB SLOSH_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(slosh ${SLOSH_APP_SOURCES})
target_link_libraries(slosh PRIVATE slosh::spectra slosh::analytic slosh::solver slosh::pipeline_study
                                    slosh::pipeline_verify CLI11::CLI11
                                    slosh::warnings)
