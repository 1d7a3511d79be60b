#include "cli/mpi_session.hpp"

#include <exception>
#include <stdexcept>

#ifdef PENDULAR_MPI
#include <mpi.h>
#endif

namespace pendular::cli {

bool MpiSession::built() {
#ifdef PENDULAR_MPI
  return true;
#else
  return false;
#endif
}

MpiSession::MpiSession(bool wanted) {
  if (!wanted) return;
#ifdef PENDULAR_MPI
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  active_ = true;
#else
  throw std::runtime_error(
      "--mpi: this pendular was built without MPI (apt-get install libopenmpi-dev openmpi-bin, then rebuild)");
#endif
}

MpiSession::~MpiSession() {
#ifdef PENDULAR_MPI
  if (!active_) return;
  // Leaving on an error: the other ranks may wait in a barrier forever, so end them all.
  if (std::uncaught_exceptions() > 0) MPI_Abort(MPI_COMM_WORLD, 1);
  MPI_Finalize();
#endif
}

void MpiSession::barrier() const {
#ifdef PENDULAR_MPI
  if (active_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

RunSummary MpiSession::combine(const RunSummary& mine) const {
  RunSummary all = mine;
#ifdef PENDULAR_MPI
  if (!active_) return all;
  long counts[8] = {long(mine.ran),
                    long(mine.reused),
                    long(mine.resumed),
                    long(mine.samples_prepared),
                    long(mine.samples_reused),
                    long(mine.failed),
                    long(mine.interrupted),
                    long(mine.samples_failed)};
  long sums[8] = {};
  MPI_Allreduce(counts, sums, 8, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  double wall = 0;
  MPI_Allreduce(&mine.wall_seconds, &wall, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  all.ran = std::size_t(sums[0]);
  all.reused = std::size_t(sums[1]);
  all.resumed = std::size_t(sums[2]);
  all.samples_prepared = std::size_t(sums[3]);
  all.samples_reused = std::size_t(sums[4]);
  all.failed = std::size_t(sums[5]);
  all.interrupted = std::size_t(sums[6]);
  all.samples_failed = std::size_t(sums[7]);
  all.wall_seconds = wall;
#endif
  return all;
}

void MpiSession::split(RunOptions& options) const {
  if (!active_) return;
  options.rank = rank_;
  options.ranks = size_;
  options.barrier = [this] { barrier(); };
}

}  // namespace pendular::cli
