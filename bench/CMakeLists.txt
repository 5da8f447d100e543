# Benchmarks print `key: value` lines; tests never assert wall-clock times.
file(GLOB SLOSH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${SLOSH_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  set_target_properties(bench_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(bench_${name} PRIVATE slosh::spectra slosh::analytic slosh::solver slosh::warnings)
endforeach()
