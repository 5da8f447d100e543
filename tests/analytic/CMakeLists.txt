# analytic/ tests. Unit: fast (< 1 s each in Release, they also run under ASan). Validation: real records
# from ../shared (skipped when absent), budget < 5 s.
slosh_add_test(test_analytic SOURCES test_modes.cpp test_modal.cpp test_models.cpp test_design.cpp
               LIBS slosh::analytic LABEL unit)
slosh_add_test(test_analytic_validation SOURCES test_validation.cpp LIBS slosh::analytic slosh::spectra
               LABEL validation)
