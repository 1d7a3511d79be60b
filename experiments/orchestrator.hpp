#pragma once
// Turns a manifest into finished, stored shear tests: prepares each distinct sample once (reused by
// every case that shares material, seed, geometry, water content and profile), runs the cases in
// parallel, and writes one HDF5 file per case (layout: experiments/README.md).
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "config/manifest.hpp"

namespace pendular {

class JobSlots;  // experiments/job_slots.hpp

struct RunOptions {
  std::filesystem::path out = "results";
  int jobs = 1;
  bool prepare_only = false;
  bool resume = false;                      // continue cases from their checkpoints
  double checkpoint_interval = 60.0;        // s of wall time between checkpoints of a running case
  const std::atomic<bool>* stop = nullptr;  // set by SIGINT/SIGTERM: checkpoint and stop
  // Cases split over processes (MPI ranks): this process prepares the samples and runs the cases
  // whose index modulo `ranks` is `rank`; `barrier` (needed when ranks > 1) waits for all of them
  // between the samples and the cases, since a case may need a sample another rank prepared.
  int rank = 0, ranks = 1;
  std::function<void()> barrier;
  // reproduce --mpi's one deal over every manifest (experiments/plan.hpp, assign_ranks): each sample's,
  // case's and map's file (job_key) -> the rank that makes it. A file it does not list goes by
  // index modulo ranks.
  std::shared_ptr<const std::map<std::string, int>> owners;
  // Cores shared with other manifests run side by side (reproduce): each sample and case holds one
  // of them while it runs, asked for with this priority (higher first). None: `jobs` alone.
  JobSlots* slots = nullptr;
  double priority = 0;
};

struct RunSummary {
  std::size_t cases = 0, ran = 0, reused = 0, resumed = 0, samples_prepared = 0, samples_reused = 0, failed = 0,
              interrupted = 0, samples_failed = 0;
  double wall_seconds = 0;
  std::vector<std::string> failures;  // "case: why it stopped", one per failed case
};

// Writes progress to stderr; returns what was done. A case that fails (SimulationFault) is reported
// and counted, the others go on.
RunSummary run_manifest(const Manifest& manifest, const RunOptions& options);

// Where a case's results live, and where the sample for a water content lives.
std::filesystem::path case_file(const Manifest& manifest, const ShearCase& shear_case,
                                const std::filesystem::path& out);
std::filesystem::path sample_file(const Manifest& manifest, double water_content, const std::filesystem::path& out);
std::filesystem::path checkpoint_file(const std::filesystem::path& case_path);
// A job's stored file as a key (RunOptions::owners, experiments/plan.cpp): its lexically normal path.
inline std::string job_key(const std::filesystem::path& file) { return file.lexically_normal().string(); }

}  // namespace pendular
