// `pendular run` and `pendular prepare`: a manifest's cases, stored as HDF5.
#include <fmt/core.h>
#include <omp.h>
#include <atomic>

#include <csignal>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/mpi_session.hpp"
#include "experiments/orchestrator.hpp"
#include "store/output_lock.hpp"

namespace pendular::cli {

namespace {
struct RunCommandOptions {
  std::string manifest;
  std::string profile = "quick";
  std::string out = "results";
  int jobs = 1;
  bool resume = false;
  double checkpoint_every = 60.0;
  bool mpi = false;
};

// SIGINT/SIGTERM ask the running cases to write a checkpoint and stop; a second signal kills at once.
std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int signal_number) {
  stop_requested = true;
  std::signal(signal_number, SIG_DFL);
}

int run_command(const RunCommandOptions& o, bool prepare_only) {
  const MpiSession mpi(o.mpi);
  const Manifest manifest = load_manifest(o.manifest, o.profile);
  if (!manifest.defines_profiles)
    fmt::print(stderr, "{}: names no profiles: its own values run under --profile {}\n", o.manifest, o.profile);
  const auto cases = expand_cases(manifest);
  // Rank 0 holds the directory for all ranks; the others start once it does.
  std::optional<store::OutputLock> lock;
  if (mpi.rank() == 0) lock.emplace(o.out, std::string(prepare_only ? "prepare " : "run ") + o.manifest);
  mpi.barrier();
  if (mpi.active() && mpi.rank() == 0)
    fmt::print(stderr, "{}: {} MPI ranks, cases dealt round-robin\n", manifest.experiment, mpi.size());
  if (manifest.kind == ManifestKind::shear)
    fmt::print(stderr, "{}: {} ({}), profile {}, {} case(s), {} water content(s), {} job(s) x {} thread(s)\n",
               manifest.experiment, manifest.paper, manifest.file, manifest.profile, cases.size(),
               manifest.water_contents.size(), o.jobs, std::max(1, omp_get_max_threads() / o.jobs));
  else
    fmt::print(stderr, "{}: {} ({}), profile {}\n", manifest.experiment, manifest.paper, manifest.file,
               manifest.profile);
  RunOptions options;
  options.out = o.out;
  options.jobs = o.jobs;
  options.prepare_only = prepare_only;
  options.resume = o.resume;
  options.checkpoint_interval = o.checkpoint_every;
  options.stop = &stop_requested;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  mpi.split(options);
  const RunSummary s = mpi.combine(run_manifest(manifest, options));
  // Exit codes (README, "Exit codes"): 4 interrupted, 3 a case or a sample failed, 0 all done.
  const bool failed = s.failed > 0 || s.samples_failed > 0;
  if (mpi.rank() != 0) return s.interrupted > 0 ? 4 : failed ? 3 : 0;
  fmt::print(stderr,
             "{}: {} sample(s) prepared, {} reused, {} failed; {} case(s) run ({} resumed), {} reused, {} failed, {} "
             "interrupted; {:.0f} s; results in {}\n",
             manifest.experiment, s.samples_prepared, s.samples_reused, s.samples_failed, s.ran, s.resumed, s.reused,
             s.failed, s.interrupted, s.wall_seconds, o.out);
  if (s.interrupted > 0) {
    fmt::print(stderr, "{}: interrupted; continue with: pendular {} {} --profile {} --out {} --resume\n",
               manifest.experiment, prepare_only ? "prepare" : "run", shell_quoted(o.manifest), o.profile,
               shell_quoted(o.out));
    return 4;
  }
  return failed ? 3 : 0;
}

void add_common(CLI::App* cmd, const std::shared_ptr<RunCommandOptions>& o) {
  // No existence check here: the loader names a missing file, a device, a FIFO or a link loop.
  cmd->add_option("manifest", o->manifest, "Experiment manifest (experiments/*.yaml)")->required();
  cmd->add_option("--profile", o->profile,
                  "quick, paper (the paper's 46 mm cell, 16,730 grains), or test (a tiny cell, for the tests)")
      ->check(CLI::IsMember({"quick", "paper", "test"}));
  cmd->add_option("--out", o->out, "Results directory");
  cmd->add_option("--jobs", o->jobs, "Cases run at once; threads are split among them")->check(CLI::Range(1, 256));
  cmd->add_flag("--resume", o->resume, "Continue interrupted cases and sample preparations from their checkpoints");
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "Seconds of wall time between checkpoints")
      ->check(positive_number);
  cmd->add_flag("--mpi", o->mpi,
                "Spread the cases over MPI ranks (run under mpirun; each rank writes its own case files)");
}
}  // namespace

void register_run(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd =
      app.add_subcommand("run", "Run every case of a manifest (prepared samples and finished cases are reused)");
  add_common(cmd, o);
  cmd->footer(
      "Examples:\n  build/pendular run experiments/yield-loci.yaml --profile quick --out results --jobs 2\n"
      "  build/pendular run experiments/stress-strain.yaml --out results --resume");
  cmd->callback([&run, o] { run = [o] { return run_command(*o, false); }; });
  auto p = std::make_shared<RunCommandOptions>();
  CLI::App* prep = app.add_subcommand("prepare", "Only prepare the samples of a manifest");
  add_common(prep, p);
  prep->footer(
      "Example (the samples of the tiny test cell, in seconds):\n"
      "  build/pendular prepare experiments/stress-strain.yaml --profile test --out /tmp/samples");
  prep->callback([&run, p] { run = [p] { return run_command(*p, true); }; });
}

}  // namespace pendular::cli
