// How this process was launched (environment of mpirun / srun), in every build, MPI or not.
#include <cstdlib>
#include <cstring>
#include <string>

#include "slosh/pipeline/mpi.hpp"

namespace slosh::pipeline {

namespace {
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return (*end == '\0' && n >= 0) ? static_cast<int>(n) : fallback;
}
}  // namespace

MpiLaunch mpi_launch_from_environment() {
  MpiLaunch l;
  // Open MPI's mpirun, then PMI (MPICH's hydra, srun --mpi=pmi2), then PMIx (srun --mpi=pmix).
  if (std::getenv("OMPI_COMM_WORLD_SIZE")) {
    l.launched = true;
    l.size = env_int("OMPI_COMM_WORLD_SIZE", 1);
    l.rank = env_int("OMPI_COMM_WORLD_RANK", 0);
  } else if (std::getenv("PMI_SIZE")) {
    l.launched = true;
    l.size = env_int("PMI_SIZE", 1);
    l.rank = env_int("PMI_RANK", 0);
  } else if (std::getenv("PMIX_RANK")) {
    l.launched = true;
    l.rank = env_int("PMIX_RANK", 0);
    l.size = env_int("SLURM_NTASKS", 0);  // 0: unknown until MPI_Init
  }
  const char* rec = std::getenv("OMPI_MCA_orte_enable_recovery");
  l.recovery = rec && (std::strcmp(rec, "1") == 0 || std::strcmp(rec, "true") == 0);
  return l;
}

}  // namespace slosh::pipeline
