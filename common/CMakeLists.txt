# Header-only value types shared by every component (tank geometry, time series, units, errors,
# atomic file writes) and the one parallel-loop helper that calls oneTBB.
add_library(slosh_common INTERFACE)
add_library(slosh::common ALIAS slosh_common)
target_include_directories(slosh_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slosh_common INTERFACE TBB::tbb fmt::fmt slosh::codegen slosh::sanitizers)
target_compile_definitions(slosh_common INTERFACE SLOSH_VERSION="${PROJECT_VERSION}")
