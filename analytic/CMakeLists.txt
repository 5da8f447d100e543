# slosh::analytic — Veletsos modal time history, sloshing periods, Housner / EN 1998-4 / ACI quantities.
file(GLOB SLOSH_ANALYTIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
slosh_add_library(analytic ${SLOSH_ANALYTIC_SOURCES})
target_link_libraries(slosh_analytic PUBLIC slosh::spectra GSL::gsl nlohmann_json::nlohmann_json)
