# doctest unit and validation tests, one ctest per TEST_CASE (doctest_discover_tests).
# Labels: unit | validation (external data or published values) | verification (slosh verify).
# Tests needing ../shared exit 77 when it is absent, which ctest reports as skipped (never passed).
include(${doctest_DIR}/doctest.cmake)

add_library(slosh_test_main STATIC support/doctest_main.cpp)
target_link_libraries(slosh_test_main PUBLIC doctest::doctest slosh::common)
target_include_directories(slosh_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(slosh_test_main PUBLIC SLOSH_DEFAULT_SHARED_DIR="${SLOSH_SHARED_DIR}"
                                                  SLOSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# unit_tests builds what `ctest -L unit` runs and nothing else (CI's sanitizer build skips the validation
# executables).
add_custom_target(unit_tests)

# slosh_add_test(NAME SOURCES a.cpp b.cpp LIBS slosh::x LABEL unit|validation [PROPERTIES ctest props...])
function(slosh_add_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE slosh_test_main ${T_LIBS} slosh::warnings)
  doctest_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES LABELS ${T_LABEL} SKIP_RETURN_CODE 77
                         ${T_PROPERTIES} ADD_LABELS 0)
  if(T_LABEL STREQUAL unit)
    add_dependencies(unit_tests ${name})
  endif()
endfunction()

# The test main itself: a skipped case does not run, and the exit codes ctest reads.
add_executable(test_main_selftest support/selftest.cpp)
target_link_libraries(test_main_selftest PRIVATE slosh_test_main)
add_dependencies(unit_tests test_main_selftest)
add_test(NAME test_main_exit_codes COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:test_main_selftest> -P
                                           ${CMAKE_CURRENT_SOURCE_DIR}/support/check_test_main.cmake)
set_tests_properties(test_main_exit_codes PROPERTIES LABELS unit)

# The dependency rule between the folders (ARCHITECTURE.md), checked on every #include line.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                               ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering PROPERTIES LABELS unit)

add_subdirectory(common)
foreach(component spectra analytic solver pipeline verify reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
