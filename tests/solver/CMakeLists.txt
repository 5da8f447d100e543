# slosh::solver tests. Unit tests (fast, also run under ASan) and the physical verification of docs/solver.md
# section 6 (validation label; each case runs single-threaded in about 10-100 s, see the sources). Known
# failures (2D free decay at D/L = 0.67, 3D free decay, 3D hydrostatic) are doctest may_fail + skip: ctest
# lists them as Skipped; run one with `solver_validation --no-skip -tc='NAME'`.
slosh_add_test(solver_unit SOURCES test_kernel.cpp test_neighbours.cpp test_geometry.cpp test_determinism.cpp
               test_options.cpp test_placement.cpp test_wall_forces.cpp
               test_bad_config.cpp
               LIBS slosh::solver slosh::pipeline_analysis LABEL unit)
target_include_directories(solver_unit PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
slosh_add_test(solver_validation SOURCES test_hydrostatic.cpp test_precision.cpp test_harmonic.cpp
               test_free_decay.cpp test_force_window.cpp LIBS slosh::solver slosh::pipeline_analysis
               LABEL validation)
target_include_directories(solver_validation PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
