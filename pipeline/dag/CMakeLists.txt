# slosh::pipeline_dag — the generic task runner (TaskGraph, Executor, LocalExecutor on a oneTBB flow graph,
# hashing, stamps, manifest). Stage-agnostic: `slosh study` and `slosh verify` both build on it.
# With SLOSH_MPI the MpiExecutor (mpi_executor.cpp, mpi_worker.cpp) on MPI::MPI_CXX, else mpi_stub.cpp.
file(GLOB SLOSH_DAG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(SLOSH_WITH_MPI)
  list(FILTER SLOSH_DAG_SOURCES EXCLUDE REGEX "mpi_stub\\.cpp$")
else()
  list(FILTER SLOSH_DAG_SOURCES EXCLUDE REGEX "mpi_(executor|worker)\\.cpp$")
endif()
slosh_add_library(pipeline_dag ${SLOSH_DAG_SOURCES})
target_link_libraries(slosh_pipeline_dag PUBLIC nlohmann_json::nlohmann_json TBB::tbb
                                         PRIVATE slosh::pipeline_analysis)
if(SLOSH_WITH_MPI)
  target_link_libraries(slosh_pipeline_dag PRIVATE MPI::MPI_CXX)
endif()
