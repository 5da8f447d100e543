# slosh::solver tests. Unit tests (fast, also run under ASan) and the physical checks of docs/solver.md section
# 6 that `slosh verify` does not run (validation label; a few seconds to 40 s each). The verification cases
# (sph.box2d.decay, sph.box2d.harmonic, sph.box3d.hydrostatic, ...) run in ctest's verify_quick. Known
# failures (2D free decay at D/L = 0.67, 3D free decay, 3D hydrostatic) are doctest may_fail + skip: ctest
# lists them as Skipped; run one with `solver_validation --no-skip -tc='NAME'`.
slosh_add_test(solver_unit SOURCES test_kernel.cpp test_neighbours.cpp test_geometry.cpp test_determinism.cpp
               test_options.cpp test_placement.cpp test_wall_forces.cpp test_accurate.cpp
               test_bad_config.cpp test_half_stencil.cpp test_packing.cpp
               LIBS slosh::solver slosh::pipeline_analysis LABEL unit)
target_include_directories(solver_unit PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
slosh_add_test(solver_validation SOURCES test_hydrostatic.cpp test_precision.cpp test_relaxed.cpp test_occupancy.cpp
               test_free_decay.cpp test_force_window.cpp LIBS slosh::solver slosh::pipeline_analysis
               LABEL validation)
target_include_directories(solver_validation PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
