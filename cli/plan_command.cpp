// `pendular plan`: what a reproduction (or a list of manifests) asks of the machine, its critical path,
// and the wall time it predicts on N cores, one process or --mpi ranks (experiments/plan.hpp).
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/project_root.hpp"
#include "experiments/plan.hpp"

namespace pendular::cli {

namespace {
struct PlanOptions {
  std::vector<std::string> manifests;  // default: experiments/*.yaml, as reproduce runs them
  std::string profile = "paper";
  std::string out = "results";
  std::vector<int> cores = {1, 2, 8, 32, 128};
  std::string rates_from;             // another run's directory: its rates for the jobs not stored in `out`
  double grain_steps_per_second = 0;  // for jobs of a kind none of which is stored yet
  bool list = false;
};

std::string hours(double seconds) { return fmt::format("{:.0f} s ({:.2f} h)", seconds, seconds / 3600.0); }

int run_plan(const PlanOptions& o) {
  std::vector<std::filesystem::path> files(o.manifests.begin(), o.manifests.end());
  if (files.empty()) {
    for (const auto& entry : std::filesystem::directory_iterator(project_root() / "experiments"))
      if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // reproduce's order
  }
  std::vector<Manifest> manifests;
  for (const auto& file : files) {
    manifests.push_back(load_manifest(file, o.profile));
    if (!manifests.back().defines_profiles)
      fmt::print(stderr, "{}: names no profiles: its own values run under --profile {}\n", file.string(), o.profile);
  }
  WorkPlan plan = plan_work(manifests, o.out);
  PlanRates fallback;
  if (!o.rates_from.empty()) fallback = measured_rates(o.rates_from);
  const double given = o.grain_steps_per_second > 0 ? 1.0 / o.grain_steps_per_second : 0.0;
  if (fallback.samples_measured == 0) fallback.sample_seconds_per_work = given;
  if (fallback.cases_measured == 0) fallback.case_seconds_per_work = given;
  const PlanRates rates = calibrate_plan(plan, fallback);
  const auto samples = std::count_if(plan.jobs.begin(), plan.jobs.end(), [](const PlannedJob& j) { return j.sample; });
  fmt::print("plan: {} manifest(s) at profile {}: {} jobs in {} phase(s), {} sample(s) and {} case(s) or map(s)\n",
             manifests.size(), o.profile, plan.jobs.size(), plan.phases.size(), samples,
             plan.jobs.size() - std::size_t(samples));
  const auto rate_line = [&](const char* what, double seconds_per_work, std::size_t measured, std::size_t elsewhere) {
    if (measured > 0)
      fmt::print("  {}: {:.3g} grain-steps/s, from the wall times of {} stored in {}\n", what, 1.0 / seconds_per_work,
                 measured, o.out);
    else if (elsewhere > 0)
      fmt::print("  {}: {:.3g} grain-steps/s, from the wall times of {} stored in {} (--rates-from)\n", what,
                 1.0 / seconds_per_work, elsewhere, o.rates_from);
    else if (seconds_per_work > 0)
      fmt::print("  {}: {:.3g} grain-steps/s (--grain-steps-per-second)\n", what, 1.0 / seconds_per_work);
    else
      fmt::print("  {}: no rate (none stored, no --rates-from or --grain-steps-per-second): their seconds count as 0\n",
                 what);
  };
  rate_line("preparation", rates.sample_seconds_per_work, rates.samples_measured, fallback.samples_measured);
  rate_line("shear", rates.case_seconds_per_work, rates.cases_measured, fallback.cases_measured);
  if (o.list) {
    fmt::print("\n| phase | job | estimated grain-steps | seconds | from |\n| --- | --- | --- | --- | --- |\n");
    for (const PlannedJob& job : plan.jobs)
      fmt::print("| {} | {}{} | {:.3g} | {:.0f} | {} |\n", job.experiment, job.label,
                 job.needs >= 0 ? " (after " + plan.jobs[std::size_t(job.needs)].label + ")" : std::string(), job.work,
                 job.seconds, job.measured ? "stored" : "estimated");
  }
  const CriticalPath path = critical_path(plan);
  const double total = total_seconds(plan);
  fmt::print("\nwork: {} on one core\n", hours(total));
  if (path.job >= 0) {
    const PlannedJob& last = plan.jobs[std::size_t(path.job)];
    fmt::print("critical path: {} ({} / {}{}); no number of cores runs the plan faster\n", hours(path.seconds),
               last.experiment, last.label,
               last.needs >= 0 ? " after " + plan.jobs[std::size_t(last.needs)].label : std::string());
  }
  std::vector<double> weights;  // the deal reproduce --mpi makes from scratch (it weighs a stored job 0)
  for (const PlannedJob& job : plan.jobs) weights.push_back(job.work);
  fmt::print(
      "\n| cores | one process, s | reproduce --mpi (one core a rank), s | one run --mpi a manifest after another, s "
      "| bound max(work / cores, critical path), s |\n| --- | --- | --- | --- | --- |\n");
  for (const int cores : o.cores)
    fmt::print("| {} | {:.0f} | {:.0f} | {:.0f} | {:.0f} |\n", cores, one_process_seconds(plan, cores),
               mpi_queue_seconds(plan, assign_ranks(plan, weights, cores), cores), mpi_seconds(plan, cores),
               std::max(total / cores, path.seconds));
  return 0;
}
}  // namespace

void register_plan(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "The jobs a reproduction asks for, its critical path and its predicted wall time on N cores");
  cmd->footer(
      "Examples:\n  build/pendular plan --profile paper --cores 2,8,32,128\n"
      "  build/pendular plan experiments/yield-loci.yaml --out /tmp/samples --grain-steps-per-second 8e6 --list");
  cmd->add_option("manifests", o->manifests, "Manifests (default: experiments/*.yaml, as reproduce runs them)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--profile", o->profile, "Profile of the manifests")
      ->check(CLI::IsMember({"quick", "paper", "test"}));
  cmd->add_option("--out", o->out,
                  "Run directory whose stored samples and cases give measured wall times (and the rates for the rest)");
  cmd->add_option("--cores", o->cores, "Core counts to predict for")->delimiter(',')->check(CLI::Range(1, 1 << 20));
  cmd->add_option(
         "--rates-from", o->rates_from,
         "Another run's directory: the rates of its stored samples and cases, for the jobs not stored in --out")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--grain-steps-per-second", o->grain_steps_per_second,
                  "Rate for jobs of a kind (preparation, shear) none of which is stored")
      ->check(CLI::Range(1.0, 1e12));  // grain-steps/s: one core does about 1e7; below 1 a plan means nothing
  cmd->add_flag("--list", o->list, "Also list every job with its estimate");
  cmd->callback([&run, o] { run = [o] { return run_plan(*o); }; });
}

}  // namespace pendular::cli
