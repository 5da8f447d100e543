# slosh::pipeline_dag — the generic task runner (TaskGraph, Executor, LocalExecutor on a oneTBB flow graph,
# hashing, stamps, manifest). Stage-agnostic: `slosh study` and `slosh verify` both build on it.
# With SLOSH_MPI the MpiExecutor (mpi_executor.cpp, mpi_worker.cpp) on MPI::MPI_CXX, else mpi_stub.cpp.
file(GLOB SLOSH_DAG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/dag/*.cpp)
if(SLOSH_WITH_MPI)
  list(FILTER SLOSH_DAG_SOURCES EXCLUDE REGEX "mpi_stub\\.cpp$")
else()
  list(FILTER SLOSH_DAG_SOURCES EXCLUDE REGEX "mpi_(executor|worker)\\.cpp$")
endif()
slosh_add_library(pipeline_dag ${SLOSH_DAG_SOURCES})
target_link_libraries(slosh_pipeline_dag PUBLIC nlohmann_json::nlohmann_json TBB::tbb)
if(SLOSH_WITH_MPI)
  target_link_libraries(slosh_pipeline_dag PRIVATE MPI::MPI_CXX)
endif()

# slosh::pipeline — study files, the stages over tank x fill x motion, comparisons, tables, plots, report.
file(GLOB SLOSH_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/verify/*.cpp)
slosh_add_library(pipeline ${SLOSH_PIPELINE_SOURCES})
target_link_libraries(slosh_pipeline PUBLIC slosh::pipeline_dag slosh::spectra slosh::analytic slosh::solver
                                            tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
# Where the bundled study lives in the source tree (`slosh study` with no FILE).
target_compile_definitions(slosh_pipeline PRIVATE SLOSH_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
