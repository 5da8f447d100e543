# spectra tests. unit: fast, no external data (also run under ASan+UBSan in CI).
# validation: external reference data from ../shared (skipped, exit 77, when absent); budget ~10 s Release.
slosh_add_test(spectra_unit
  SOURCES test_readers.cpp test_bad_input.cpp test_spectrum.cpp test_processing.cpp test_synth.cpp test_plot.cpp
  LIBS slosh::spectra LABEL unit)
target_include_directories(spectra_unit PRIVATE ${PROJECT_SOURCE_DIR}/spectra/src)

slosh_add_test(spectra_validation
  SOURCES test_fixtures.cpp test_real_records.cpp
  LIBS slosh::spectra LABEL validation)
