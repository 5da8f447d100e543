# slosh::solver — weakly-compressible SPH for rigid tanks under base shaking (knows nothing of the others).
file(GLOB SLOSH_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slosh_add_library(solver ${SLOSH_SOLVER_SOURCES})
target_link_libraries(slosh_solver PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen)
# The pair loop: no errno or trap semantics for sqrt/division (lets the compiler vectorise the lane loops;
# IEEE results are unchanged), and `#pragma omp simd` without OpenMP's runtime.
target_compile_options(slosh_solver PRIVATE -fno-math-errno -fno-trapping-math -fopenmp-simd)
target_compile_definitions(slosh_solver PRIVATE SLOSH_OMP_SIMD)
# Portable builds compile the pair loops for AVX-512, AVX2 and the baseline and pick one at load time
# (SLOSH_CLONES in src/sph.hpp); SLOSH_NATIVE builds everything for the build machine instead.
if(NOT SLOSH_NATIVE)
  target_compile_definitions(slosh_solver PRIVATE SLOSH_DISPATCH)
endif()
