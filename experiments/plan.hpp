#pragma once
// The reproduction's work as jobs a scheduler places (each sample, each shear case, each stability
// map), with what each costs, measured or estimated, and the wall time they take on N cores: in one
// process sharing its cores (what `reproduce` does), or over --mpi ranks (manifest after manifest,
// each one's samples, then its cases, dealt round-robin). README, "Planning a run".
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "config/manifest.hpp"

namespace pendular {
namespace store {
class File;
}

struct PlannedJob {
  std::string experiment;      // the manifest's experiment id (a study's scene: "<study>/<slug>")
  std::string label;           // "sample w = 0.01", a case id, "stability map"
  std::filesystem::path file;  // where its result is stored, under the run directory (empty: none of its own)
  bool sample = false;
  double work = 0;            // grain-steps: estimated (relaxations at relax_time), or as its file records them
  double grains = 0;          // estimated
  double time_step = 0;       // s
  std::ptrdiff_t needs = -1;  // the job (its sample) it waits for; -1: none
  std::size_t phase = 0;      // its manifest (a study: its scene), in the order --mpi runs them
  std::size_t deal = 0;       // its index among its phase's samples, or its cases: --mpi gives it to rank deal % ranks
  double seconds = 0;         // measured (calibrate_plan) or estimated from a rate
  bool measured = false;
  // For a case: whether a stored file was made from its inputs (one made from others is run again, so
  // its recorded cost is not this job's). Unset: any stored file is this job's (samples: by name).
  std::function<bool(const store::File&)> made_from_inputs = nullptr;
};

struct WorkPlan {
  std::vector<PlannedJob> jobs;
  std::vector<std::string> phases;  // experiment id of each phase
};

// The jobs of `manifests`, in the given order (reproduce's: by file name). A sample or case that an
// earlier manifest already stores (the same file) is that job, not another: it runs once.
WorkPlan plan_work(const std::vector<Manifest>& manifests, const std::filesystem::path& out);

struct PlanRates {
  double sample_seconds_per_work = 0;  // s per grain-step of preparation
  double case_seconds_per_work = 0;    // s per grain-step of shear
  std::size_t samples_measured = 0, cases_measured = 0;
};

// Each job's seconds: the wall time its stored file records (a sample's preparation, a case's shear;
// its work then from the steps it records), else its work at the rate of the measured jobs of its kind
// (samples; cases and maps), else at `fallback`'s rate for its kind (0: leave it 0). Returns the rates.
PlanRates calibrate_plan(WorkPlan& plan, const PlanRates& fallback);

// The rates of every finished sample and case stored under `directory` (any run, any manifest): what
// one measured run says of the jobs of another. A sample counts when a case names it (its grains).
PlanRates measured_rates(const std::filesystem::path& directory);

// The longest chain of jobs: a job after the sample it waits for.
struct CriticalPath {
  double seconds = 0;
  std::ptrdiff_t job = -1;  // its last job
};
CriticalPath critical_path(const WorkPlan& plan);
double total_seconds(const WorkPlan& plan);

// Wall time on `cores` cores of one process, one job a core: a free core takes, of the jobs whose
// sample is ready, the one that starts the longest remaining chain (list scheduling).
double one_process_seconds(const WorkPlan& plan, int cores);
// Wall time of manifests run one `run --mpi` after another on `ranks` ranks of one core each: phase
// after phase, each rank prepares its samples (deal % ranks), all wait for all, then each runs its
// cases (and maps) one after another.
double mpi_seconds(const WorkPlan& plan, int ranks);

// `reproduce --mpi`'s deal: every sample of every manifest over the ranks, then every case and map,
// each to the rank with the least weight so far, heaviest first (weights: one per job, e.g. its
// work; 0 for a job already stored). Returns each job's rank.
std::vector<int> assign_ranks(const WorkPlan& plan, const std::vector<double>& weights, int ranks);
// Wall time of that deal on ranks of one core each: the samples, one barrier, then the cases.
double mpi_queue_seconds(const WorkPlan& plan, const std::vector<int>& rank_of, int ranks);

}  // namespace pendular
