# The bad-input catalogue and the kill/resume scenarios of docs/reliability.md, run through the slosh
# executable as a user would. unit: the catalogue (every probe well under a second). validation (end to
# end, like the smoke study): the scenarios, tiny 2D SPH cases and studies interrupted, rerun and damaged
# (about a minute in all).
add_library(slosh_reliability_catalogue STATIC catalogue.cpp)
target_link_libraries(slosh_reliability_catalogue PUBLIC slosh::common PRIVATE slosh::warnings)
target_include_directories(slosh_reliability_catalogue PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
foreach(t catalogue scenarios)
  if(t STREQUAL catalogue)
    set(label unit)
  else()
    set(label validation)
  endif()
  slosh_add_test(test_reliability_${t} SOURCES test_${t}.cpp
                 LIBS slosh_reliability_catalogue nlohmann_json::nlohmann_json LABEL ${label})
  target_compile_definitions(test_reliability_${t} PRIVATE SLOSH_BIN="$<TARGET_FILE:slosh>")
  add_dependencies(test_reliability_${t} slosh)
endforeach()
