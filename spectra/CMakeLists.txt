# slosh::spectra — ground-motion records, processing, response and Fourier spectra, synthetic motions.
file(GLOB SLOSH_SPECTRA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slosh_add_library(spectra ${SLOSH_SPECTRA_SOURCES})
target_link_libraries(slosh_spectra PUBLIC PkgConfig::FFTW3 GSL::gsl nlohmann_json::nlohmann_json)
# libfftw3_threads: fftw_make_planner_thread_safe() (pipeline tasks may plan FFTs concurrently).
find_library(SLOSH_FFTW3_THREADS fftw3_threads REQUIRED)
target_link_libraries(slosh_spectra PUBLIC ${SLOSH_FFTW3_THREADS})
target_include_directories(slosh_spectra PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
