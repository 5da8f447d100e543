# slosh::spectra — ground-motion records, processing, response and Fourier spectra, synthetic motions.
file(GLOB SLOSH_SPECTRA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slosh_add_library(spectra ${SLOSH_SPECTRA_SOURCES})
target_link_libraries(slosh_spectra PUBLIC PkgConfig::FFTW3 GSL::gsl nlohmann_json::nlohmann_json)
