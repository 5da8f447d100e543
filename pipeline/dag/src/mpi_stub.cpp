// The build without MPI (SLOSH_MPI off): the session cannot start; nothing else is reachable.
#include <stdexcept>

#include "slosh/pipeline/mpi.hpp"

namespace slosh::pipeline {

namespace {
[[noreturn]] void no_mpi() {
  throw std::runtime_error(
      "this slosh was built without MPI (SLOSH_MPI=OFF or MPI not found): install libopenmpi-dev and "
      "rebuild, or run the study as job-array shards (slosh study --shard K/N)");
}
}  // namespace

bool mpi_built() { return false; }
MpiSession::MpiSession() { no_mpi(); }
MpiSession::~MpiSession() = default;
void MpiSession::stop_workers() {}

struct MpiExecutor::State {};
MpiExecutor::MpiExecutor(MpiSession&, MpiOptions) { no_mpi(); }
MpiExecutor::~MpiExecutor() = default;
std::vector<RankInfo> MpiExecutor::handshake(const TaskGraph&) { no_mpi(); }
void MpiExecutor::execute(const TaskGraph&, const std::function<void(std::size_t, int)>&) { no_mpi(); }
std::optional<json> MpiExecutor::run_elsewhere(const TaskGraph&, const TaskCall&) { no_mpi(); }
int mpi_worker(MpiSession&, const TaskGraph&, const RunOptions&, const MpiOptions&) { no_mpi(); }
void mpi_worker_failed(MpiSession&, const std::string&) {}

}  // namespace slosh::pipeline
