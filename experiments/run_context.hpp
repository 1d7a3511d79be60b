#pragma once
// What every experiment kind's runner shares (internal to experiments/): the work pool, the
// progress board, the tally of what was done, stored files opened whole, provenance, and writing a
// result file whole or not at all.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "experiments/orchestrator.hpp"
#include "store/hdf5_file.hpp"
#include "store/safe_files.hpp"

namespace pendular::run {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::uint64_t fnv1a(const std::string& text);

// Exactly the inputs that shape a prepared sample (its file's name is their digest).
std::string sample_identity(const Manifest& m, double water_content);

// The root attributes every result file carries: revision, build, threads, the manifest and card.
void write_provenance(const store::Group& root, const Manifest& m, int threads);
// A sample's (and its preparation checkpoint's): the same without the manifest, which is whichever
// of the manifests sharing the sample came first (several run side by side); the sample's identity
// attribute holds every input that shapes it.
void write_sample_provenance(const store::Group& root, const Manifest& m, int threads);
// The git revision this program was configured from (`git describe --always --dirty`), or "unknown".
std::string pendular_revision();

// Written under a temporary name and renamed when complete: a file with the final name is whole.
template <class Write>
void write_atomically(const std::filesystem::path& target, Write&& write) {
  std::error_code ec;
  std::filesystem::create_directories(target.parent_path(), ec);
  if (ec) throw store::Hdf5Error("cannot create the directory " + target.parent_path().string() + ": " + ec.message());
  store::refuse_linked_directories(target.parent_path());
  const std::filesystem::path temporary = target.string() + ".partial";
  store::clear_temporary(temporary);  // a stale one, or a link planted there: never written through
  try {
    store::File file = store::File::create(temporary);
    write(file);
    file.flush();
    file.close();
  } catch (...) {  // nothing half-written stays behind; what was there before is untouched
    std::filesystem::remove(temporary, ec);
    throw;
  }
  std::filesystem::rename(temporary, target, ec);
  if (ec)
    throw store::Hdf5Error("cannot rename " + temporary.string() + " to " + target.string() + ": " + ec.message());
}

// Progress lines from several workers, one at a time.
// Each line names the experiment, since several may run side by side (reproduce).
class Board {
 public:
  explicit Board(std::string experiment) : prefix_(std::move(experiment) + ": ") {}
  void line(const std::string& text);

 private:
  std::string prefix_;
  std::mutex mutex_;
};

// `jobs` worker threads, each running OpenMP with its share of the cores; with MPI, this rank's
// share of the indices (index modulo ranks). With shared slots (RunOptions::slots) a worker holds
// one while it runs a body, so the manifests in flight share the cores.
class WorkPool {
 public:
  explicit WorkPool(const RunOptions& options);
  int jobs() const { return jobs_; }
  int threads_per_job() const { return threads_per_job_; }
  bool mine(std::size_t index) const { return static_cast<int>(index % std::size_t(ranks_)) == rank_; }
  // Whether this rank makes the job stored in `file`, the index-th of its kind in its manifest: by
  // the run's deal (RunOptions::owners) when it lists the file, else by mine(index).
  bool owns(const std::filesystem::path& file, std::size_t index) const;
  // body(k) for k < count, taken in order by the workers; the first exception is rethrown here once
  // every worker has stopped.
  void for_each(std::size_t count, const std::function<void(std::size_t)>& body) const;
  // For a body between its steps: at most every 0.2 s, takes the run's idle slots or gives them back
  // (JobSlots::Hold::share_idle) and sets this thread's OpenMP team to threads_per_job a slot held.
  // The engine's results do not depend on the team, so a case may grow and shrink as it runs.
  void share_idle_cores() const;

 private:
  int jobs_, threads_per_job_, rank_, ranks_;
  std::shared_ptr<const std::map<std::string, int>> owners_;
  JobSlots* slots_;
  double priority_;
};

// One manifest's run: its inputs, pool and board, and the tally of what was done (under a lock).
class RunContext {
 public:
  RunContext(const Manifest& manifest, const RunOptions& options);
  const Manifest& manifest;
  const RunOptions& options;
  const WorkPool pool;
  Board board{manifest.experiment};
  const Clock::time_point start = Clock::now();

  struct Tally {
    RunSummary summary;
    double case_seconds = 0;  // wall time of the cases run in this call, for the experiment's ETA
  };
  template <class Change>
  void tally(Change&& change) {
    std::lock_guard lock(mutex_);
    change(tally_);
  }
  RunSummary summary();  // the tally's summary with the wall time so far

  bool stop_requested() const { return options.stop && options.stop->load(); }
  // After the samples: the summary when the run ends there (interrupted, or --prepare-only).
  std::optional<RunSummary> ended_before_the_cases();
  // A stored file (sample, case, checkpoint), opened once and its digest and layout verified; one that
  // does not open whole is moved to NAME.rejected (kept for a look, replacing an older one) and its work
  // is done again; the other cases go on. Nothing when the file is not (or no longer) there.
  std::optional<store::File> whole(const std::filesystem::path& file);
  // The same, and then `read` from it: a file whose contents fail a reader's checks (a shape, a length,
  // an index out of range) is set aside and its work done again as one that fails its digest. False
  // when the file is not there or was set aside.
  template <class Read>
  bool read_whole(const std::filesystem::path& file, Read&& read) {
    std::optional<store::File> stored = whole(file);
    if (!stored) return false;
    try {
      read(*stored);
      return true;
    } catch (const store::Hdf5Error& e) {
      stored.reset();  // closed before it is moved
      set_aside(file, e.what());
      return false;
    }
  }
  // Moves `file` to NAME.rejected, saying why on the board.
  void set_aside(const std::filesystem::path& file, const std::string& why);

 private:
  std::mutex mutex_;
  Tally tally_;
};

}  // namespace pendular::run
