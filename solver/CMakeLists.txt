# slosh::solver — weakly-compressible SPH for rigid tanks under base shaking (knows nothing of the others).
file(GLOB SLOSH_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slosh_add_library(solver ${SLOSH_SOLVER_SOURCES})
target_link_libraries(slosh_solver PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen)
