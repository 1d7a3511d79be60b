// `pendular reproduce`: every manifest, then the analysis, the verdicts and the report.
#include <fmt/core.h>
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <thread>

#include "cli/commands.hpp"
#include "cli/mpi_session.hpp"
#include "cli/project_root.hpp"
#include "config/config.hpp"
#include "experiments/job_slots.hpp"
#include "experiments/orchestrator.hpp"
#include "experiments/plan.hpp"
#include "report/report.hpp"
#include "store/hdf5_file.hpp"
#include "store/output_lock.hpp"
#include "store/safe_files.hpp"

namespace pendular::cli {

namespace {
struct ReproduceOptions {
  std::string profile = "quick";
  std::string out = "results";
  int jobs = 0;
  bool resume = true;
  double checkpoint_every = 60.0;
  bool mpi = false;
  bool report_only = false;
  bool profile_given = false;
};

// The profile the results in `out` were run with (any stored result file records it), if any.
std::optional<std::string> stored_profile(const std::filesystem::path& out) {
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(out, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it->path().extension() != ".h5" || it->path().parent_path().filename() == "samples") continue;
    try {
      const store::File file = store::File::open(it->path());
      if (file.has_attribute("profile")) return file.string_attribute("profile");
    } catch (const store::Hdf5Error&) {  // a damaged file says nothing about the profile
    }
  }
  return std::nullopt;
}

// User and system time of every thread of this process so far, s.
double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

std::atomic<bool> stop_reproduce{false};
extern "C" void request_reproduce_stop(int signal_number) {
  stop_reproduce = true;
  std::signal(signal_number, SIG_DFL);
}

int run_reproduce(const ReproduceOptions& o) {
  const std::filesystem::path source = project_root();
  std::vector<std::filesystem::path> manifests;
  for (const auto& entry : std::filesystem::directory_iterator(source / "experiments"))
    if (entry.path().extension() == ".yaml") manifests.push_back(entry.path());
  std::sort(manifests.begin(), manifests.end());
  const MpiSession mpi(o.mpi);
  std::optional<store::OutputLock> lock;  // rank 0 holds the directory for every rank
  if (mpi.rank() == 0) lock.emplace(o.out, "reproduce --profile " + o.profile + " --out " + o.out);
  mpi.barrier();
  std::signal(SIGINT, request_reproduce_stop);
  std::signal(SIGTERM, request_reproduce_stop);
  ReportInputs inputs;
  inputs.results = o.out;
  // The reference values and the cards the report judges by, read once, now: copied into
  // DIR/report/inputs/ (a record of what was used), so that editing them during a long run changes
  // nothing of it, and a bad edit is refused before any work.
  inputs.references = source / "validation" / "references.yaml";
  inputs.cards = source / "materials" / "cards";
  if (mpi.rank() == 0) {
    const std::filesystem::path used = std::filesystem::path(o.out) / "report" / "inputs";
    config::Section::load_string(config::read_input(inputs.references),
                                 inputs.references.string());  // refused now, not at the end
    store::write_file_atomically(used / "references.yaml", config::read_input(inputs.references));
    std::filesystem::remove_all(used / "cards");  // a card since removed from the repository must not linger
    for (const auto& entry : std::filesystem::directory_iterator(inputs.cards))
      if (entry.path().extension() == ".yaml")
        store::write_file_atomically(used / "cards" / entry.path().filename(), config::read_input(entry.path()));
    inputs.references = used / "references.yaml";
    inputs.cards = used / "cards";
  }
  inputs.profile = o.profile;
  if (o.report_only && !o.profile_given)  // the report names the profile the results were run with
    if (const auto stored = stored_profile(o.out)) inputs.profile = *stored;
  inputs.threads = omp_get_max_threads();
  inputs.analyses = load_analysis_manifests(source / "experiments", inputs.profile);
  const int jobs = o.jobs > 0 ? o.jobs : omp_get_max_threads();
  const auto start = std::chrono::steady_clock::now();
  const double cpu_at_start = process_cpu_seconds();
  std::size_t failed = 0;
  // Every manifest loaded first (a bad one stops the run before any work), with the work it asks
  // for: the whole run's ETA is the work left at the rate measured on the work done so far.
  const auto case_count = [](const Manifest& m) {  // a study's scenes expand their own cases
    std::size_t count = expand_cases(m).size();
    if (m.kind == ManifestKind::speed_accuracy)
      for (const StudySetting& setting : expand_study(m))
        count += expand_cases(study_setting_manifest(m, setting)).size();
    return count;
  };
  std::vector<Manifest> loaded;
  std::vector<double> work;
  std::vector<std::size_t> cases_of;
  for (std::size_t k = 0; k < manifests.size() && !o.report_only; ++k) {
    loaded.push_back(load_manifest(manifests[k], o.profile));
    work.push_back(estimated_work(loaded.back()));
    cases_of.push_back(case_count(loaded.back()));
  }
  const std::size_t total_cases = std::accumulate(cases_of.begin(), cases_of.end(), std::size_t{0});
  const double total_work = std::accumulate(work.begin(), work.end(), 0.0);
  const auto options_for = [&](std::size_t k) {
    RunOptions options;
    options.out = o.out;
    options.jobs = jobs;
    options.resume = o.resume;
    options.checkpoint_interval = o.checkpoint_every;
    options.stop = &stop_reproduce;
    options.priority = work[k];  // longest first
    return options;
  };
  std::vector<RunSummary> summaries(loaded.size());
  JobSlots slots(jobs);
  // Every manifest at once, sharing `jobs` slots: a sample or case holds one while it runs, the
  // manifest with the most work first, so no core idles while any manifest has work ready. `adjust`
  // sets each manifest's options (the MPI deal); `stage` names the pass in the progress lines.
  const auto side_by_side = [&](const std::function<void(RunOptions&)>& adjust, const std::string& stage,
                                std::vector<RunSummary>& results) {
    std::string order;
    std::vector<std::size_t> by_work(loaded.size());
    std::iota(by_work.begin(), by_work.end(), std::size_t{0});
    std::stable_sort(by_work.begin(), by_work.end(), [&](std::size_t a, std::size_t b) { return work[a] > work[b]; });
    for (const std::size_t k : by_work) order += (order.empty() ? "" : ", ") + loaded[k].experiment;
    fmt::print(stderr, "reproduce{}: {} manifests side by side on {} slot(s), the most work first: {}\n", stage,
               loaded.size(), slots.count(), order);
    std::mutex progress;
    double work_done = 0.0;
    std::size_t cases_finished = 0, manifests_done = 0;
    std::vector<std::exception_ptr> errors(loaded.size());
    std::vector<std::thread> runners;
    for (std::size_t k = 0; k < loaded.size(); ++k)
      runners.emplace_back([&, k] {
        try {
          RunOptions options = options_for(k);
          options.slots = &slots;
          adjust(options);
          results[k] = run_manifest(loaded[k], options);
        } catch (...) {
          errors[k] = std::current_exception();
          stop_reproduce = true;  // the others checkpoint and stop; the error is reported below
        }
        std::lock_guard hold_progress(progress);
        work_done += work[k];
        cases_finished += cases_of[k];
        ++manifests_done;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        // The rate once some work has taken measurable time (reused results take none and count as done).
        const std::string eta = work_done > 0.0 && elapsed > 1.0 && work_done < total_work
                                    ? fmt::format("about {:.0f} s left", elapsed * (total_work - work_done) / work_done)
                                    : std::string("no ETA yet");
        fmt::print(stderr,
                   "reproduce{} [{}/{} done]: {} ({}) in {:.0f} s; whole run: {} of {} shear cases done (or reused), "
                   "{:.0f} % of the work, {:.0f} s, {}\n",
                   stage, manifests_done, loaded.size(), loaded[k].experiment, loaded[k].paper, results[k].wall_seconds,
                   cases_finished, total_cases, total_work > 0 ? 100.0 * work_done / total_work : 100.0, elapsed,
                   manifests_done == loaded.size() ? std::string("done") : eta);
      });
    for (auto& runner : runners) runner.join();
    for (const auto& e : errors)
      if (e) std::rethrow_exception(e);
  };
  if (mpi.size() > 1) {
    // Under MPI one deal over every manifest (experiments/plan.hpp, assign_ranks): each rank makes its
    // share of all the samples, side by side; the ranks wait for each other once; then each runs its
    // share of all the cases. A job already stored weighs nothing (it is reused).
    const WorkPlan plan = plan_work(loaded, o.out);
    std::vector<double> weights;
    std::error_code ec;
    for (const PlannedJob& job : plan.jobs) weights.push_back(std::filesystem::exists(job.file, ec) ? 0.0 : job.work);
    const std::vector<int> rank_of = assign_ranks(plan, weights, mpi.size());
    auto owners = std::make_shared<std::map<std::string, int>>();
    for (std::size_t j = 0; j < plan.jobs.size(); ++j) (*owners)[job_key(plan.jobs[j].file)] = rank_of[j];
    if (mpi.rank() == 0)
      fmt::print(stderr, "reproduce: {} jobs of {} manifests dealt over {} MPI ranks: the samples, then the cases\n",
                 plan.jobs.size(), loaded.size(), mpi.size());
    const auto dealt = [&](RunOptions& options) {
      mpi.split(options);
      options.barrier = [] {};  // the one wait is below, between the passes; no rank waits inside a manifest
      options.owners = owners;
    };
    std::vector<RunSummary> prepared(loaded.size());
    side_by_side(
        [&](RunOptions& options) {
          dealt(options);
          options.prepare_only = true;
        },
        " (samples)", prepared);
    mpi.barrier();  // every sample is stored
    if (!stop_reproduce) side_by_side(dealt, "", summaries);
    for (std::size_t k = 0; k < loaded.size(); ++k) {  // in one order on every rank: each combine is collective
      RunSummary mine = summaries[k];
      mine.samples_prepared = prepared[k].samples_prepared;  // the second pass finds them stored
      mine.samples_reused = prepared[k].samples_reused;
      mine.samples_failed = prepared[k].samples_failed;
      mine.interrupted += prepared[k].interrupted;
      mine.wall_seconds += prepared[k].wall_seconds;
      summaries[k] = mpi.combine(mine);
    }
  } else {
    side_by_side([](RunOptions&) {}, "", summaries);
  }
  const double run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!loaded.empty() && mpi.size() <= 1) {
    // Two measures: the slots held (work the queue had ready) and the CPU time the system gave us.
    inputs.busy_cores = (process_cpu_seconds() - cpu_at_start) / std::max(run_seconds, 1e-9);
    inputs.busy_slots = slots.busy_seconds() / std::max(run_seconds, 1e-9);
    inputs.cores_available = slots.count();
    fmt::print(stderr,
               "reproduce: the manifests took {:.0f} s; on average {:.2f} of {} slot(s) held, {:.2f} cores busy (CPU "
               "time over wall time)\n",
               run_seconds, inputs.busy_slots, slots.count(), inputs.busy_cores);
  }
  for (std::size_t k = 0; k < loaded.size(); ++k) {
    const RunSummary& s = summaries[k];
    inputs.timings.push_back({loaded[k].experiment, s.wall_seconds, s.cases, s.failed});
    failed += s.failed;
    if (s.interrupted > 0 || stop_reproduce) {
      fmt::print(stderr, "reproduce: interrupted; run the same command again to continue from the checkpoints\n");
      return 4;
    }
  }
  mpi.barrier();  // every rank's case files are in place
  if (mpi.rank() != 0) return 0;
  const ReportSummary report = write_report(inputs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(
      stderr,
      "reproduce: {:.0f} s; checks {} passed, {} failed, {} unresolved, {} not run, {} conflict with the paper; {} "
      "figures ({} missing)\n  "
      "report: {}\n          {}\n",
      wall, report.passed, report.failed, report.unresolved, report.not_run, report.conflicts, report.figures,
      report.missing_figures, report.markdown.string(), report.html.string());
  // A case stopped by the engine's fault checks is a result too: the report names it and the
  // checks that needed it are "not run". The reproduction itself succeeded.
  if (failed > 0)
    fmt::print(stderr, "reproduce: {} case(s) stopped on a fault (lines marked FAILED above; listed in the report)\n",
               failed);
  return 0;
}
}  // namespace

void register_reproduce(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand("reproduce", "Run every manifest, then the analysis, the verdicts and the report");
  cmd->footer(
      "Examples:\n  build/pendular reproduce --profile quick --out results\n  build/pendular reproduce --profile quick "
      "--out results --report-only");
  CLI::Option* profile = cmd->add_option("--profile", o->profile,
                                         "quick, paper (the paper's 46 mm cell; a reproduction takes about 40 min on 2 "
                                         "cores), or test (a tiny cell, for the tests); with --report-only, "
                                         "by default the profile the stored results were run with")
                             ->check(CLI::IsMember({"quick", "paper", "test"}));
  cmd->add_option("--out", o->out, "Results directory");
  cmd->add_option("--jobs", o->jobs, "Cases run at once (default: one per core)")->check(CLI::Range(1, 256));
  cmd->add_option("--checkpoint-every", o->checkpoint_every,
                  "Seconds of wall time between checkpoints of a running case")
      ->check(positive_number);
  cmd->add_flag(
      "--mpi", o->mpi,
      "Deal every manifest's samples, then their cases, over MPI ranks (run under mpirun); rank 0 writes the report");
  cmd->add_flag("--report-only", o->report_only,
                "Run nothing: the analysis, the verdicts and the report of what --out holds");
  cmd->callback([&run, o, profile] {
    o->profile_given = profile->count() > 0;
    run = [o] { return run_reproduce(*o); };
  });
}

}  // namespace pendular::cli
