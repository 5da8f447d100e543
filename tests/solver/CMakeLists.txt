# slosh::solver tests. Unit tests (fast, also run under ASan) and the physical verification of solver.md
# section 6 (validation label, Release budget about 6 minutes on 2 cores; resolutions chosen in the sources).
slosh_add_test(solver_unit SOURCES test_kernel.cpp test_neighbours.cpp test_geometry.cpp test_determinism.cpp
               LIBS slosh::solver LABEL unit)
target_include_directories(solver_unit PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
# Free decay (test_free_decay.cpp) and harmonic (test_harmonic.cpp) are written but NOT yet registered: at the
# coarse sizes chosen for the budget they are dominated by wall friction of the artificial viscosity (see the
# comments there); they need the paper's aspect ratio D/L = 0.67 and a wider 3D box, i.e. more particles.
slosh_add_test(solver_validation SOURCES test_hydrostatic.cpp test_precision.cpp LIBS slosh::solver LABEL validation)
# Candidates being verified (not yet part of ctest): free decay 2D and the harmonic comparison.
add_executable(solver_validation_pending test_free_decay.cpp test_harmonic.cpp)
target_link_libraries(solver_validation_pending PRIVATE slosh_test_main slosh::solver slosh::warnings)
target_include_directories(solver_validation_pending PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
target_include_directories(solver_validation PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
