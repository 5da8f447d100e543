# Fuzz targets for every parser of user input (docs/reliability.md). With SLOSH_FUZZ=ON (clang): libFuzzer
# executables fuzz_NAME (-fsanitize=fuzzer,address,undefined; run them with fuzz/run.sh). In an ordinary
# build with tests: fuzz_replay_NAME runs the same targets over the generated seed corpora and the
# committed crash regressions (fuzz/regressions/NAME/) as unit tests.
set(SLOSH_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_command(
  OUTPUT ${SLOSH_FUZZ_SEEDS}/.stamp
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.sh ${SLOSH_FUZZ_SEEDS} ${PROJECT_SOURCE_DIR}
          ${SLOSH_SHARED_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${SLOSH_FUZZ_SEEDS}/.stamp
  DEPENDS make_seeds.sh ${PROJECT_SOURCE_DIR}/data/studies/paper.toml
  COMMENT "fuzz: writing the seed corpora")
add_custom_target(fuzz_seeds ALL DEPENDS ${SLOSH_FUZZ_SEEDS}/.stamp)

# slosh_fuzz_target(NAME SOURCE [LIBS ...] [SOURCES ...] [DEFINE X]): SOURCES are library sources compiled
# into the target itself, so that a fuzz build compiles only the parsers (not the solver and the stages).
function(slosh_fuzz_target name source)
  cmake_parse_arguments(F "" "DEFINE" "LIBS;SOURCES" ${ARGN})
  if(SLOSH_FUZZ)
    set(exe fuzz_${name})
    add_executable(${exe} ${source} ${F_SOURCES})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe fuzz_replay_${name})
    add_executable(${exe} ${source} ${F_SOURCES} replay_main.cpp)
    add_test(NAME fuzz_replay:${name}
             COMMAND ${exe} ${SLOSH_FUZZ_SEEDS}/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(fuzz_replay:${name} PROPERTIES LABELS unit)
    if(TARGET unit_tests)
      add_dependencies(unit_tests ${exe})
    endif()
  endif()
  target_link_libraries(${exe} PRIVATE ${F_LIBS} slosh::common slosh::warnings)
  if(F_DEFINE)
    target_compile_definitions(${exe} PRIVATE ${F_DEFINE})
  endif()
  add_dependencies(${exe} fuzz_seeds)
  set_property(GLOBAL APPEND PROPERTY SLOSH_FUZZ_EXES ${exe})
endfunction()

slosh_fuzz_target(record_at2 fuzz_record.cpp LIBS slosh::spectra DEFINE SLOSH_FUZZ_FORMAT=PeerAt2)
slosh_fuzz_target(record_smc fuzz_record.cpp LIBS slosh::spectra DEFINE SLOSH_FUZZ_FORMAT=Smc)
slosh_fuzz_target(record_esm fuzz_record.cpp LIBS slosh::spectra DEFINE SLOSH_FUZZ_FORMAT=Esm)
slosh_fuzz_target(record_text fuzz_record.cpp LIBS slosh::spectra DEFINE SLOSH_FUZZ_FORMAT=TwoColumn)
slosh_fuzz_target(tank fuzz_tank.cpp)
slosh_fuzz_target(periods fuzz_periods.cpp LIBS slosh::spectra)
# The excitation and study parsers, from their sources: solver/src/config*.cpp (Excitation::parse,
# SimulationConfig::validate and its field table, which the study's solver keys also come from, and the
# named formulations) and the study-file sources of slosh::pipeline_study.
set(config_sources config.cpp config_fields.cpp config_fields_physics.cpp formulation.cpp)
list(TRANSFORM config_sources PREPEND ${PROJECT_SOURCE_DIR}/solver/src/)
slosh_fuzz_target(excitation fuzz_excitation.cpp SOURCES ${config_sources}
                  LIBS nlohmann_json::nlohmann_json Eigen3::Eigen)
set(study_sources study.cpp settings.cpp study_model.cpp presets.cpp)
list(TRANSFORM study_sources PREPEND ${PROJECT_SOURCE_DIR}/pipeline/study/src/)
slosh_fuzz_target(study fuzz_study.cpp SOURCES ${study_sources} ${config_sources}
                  LIBS slosh::spectra tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)

get_property(exes GLOBAL PROPERTY SLOSH_FUZZ_EXES)
foreach(exe ${exes})
  if(exe MATCHES "excitation$")
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/solver/include)
  elseif(exe MATCHES "study$")
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/study/include
                                               ${PROJECT_SOURCE_DIR}/pipeline/study/src
                                               ${PROJECT_SOURCE_DIR}/solver/include)
  endif()
endforeach()
add_custom_target(fuzz_all DEPENDS ${exes})
