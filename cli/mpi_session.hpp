#pragma once
// `--mpi`: the cases of a sweep spread over MPI ranks (built when Debian's OpenMPI is present).
// Each rank runs its share and writes its own case files into the shared output directory; rank 0
// holds the directory's lock, sums the counts and writes the analysis and the report.
#include <array>
#include <cstddef>

#include "experiments/orchestrator.hpp"

namespace pendular::cli {

class MpiSession {
 public:
  // Starts MPI when `wanted`; throws std::runtime_error when this build has no MPI.
  explicit MpiSession(bool wanted);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  static bool built();
  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  // The counts of every rank's summary added up (cases: the sweep's size), on every rank.
  RunSummary combine(const RunSummary& mine) const;
  // Sets the rank split and the barrier of a run.
  void split(RunOptions& options) const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace pendular::cli
