#include "experiments/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>

#include <fmt/core.h>

#include "experiments/case_runner.hpp"
#include "experiments/orchestrator.hpp"
#include "store/case_layout.hpp"
#include "store/experiment_layouts.hpp"
#include "store/hdf5_file.hpp"

namespace pendular {

namespace {

class PlanBuilder {
 public:
  explicit PlanBuilder(const std::filesystem::path& out) : out_(out) {}

  void add(const Manifest& m) {
    switch (m.kind) {
      case ManifestKind::capillary_law:
      case ManifestKind::analysis:
        return;  // no simulation of their own
      case ManifestKind::speed_accuracy:
        for (const StudySetting& setting : expand_study(m)) add(study_setting_manifest(m, setting));
        return;
      case ManifestKind::bond_attribution: {
        open_phase(m);
        sample(m, 0.0, 0);  // the attribution on the dry sample costs little beside its preparation
        return;
      }
      case ManifestKind::stability: {
        open_phase(m);
        const double water = m.water_contents.front();
        const std::ptrdiff_t needs = sample(m, water, 0);
        const double grains = estimated_grains(m);
        PlannedJob map{m.experiment,
                       "stability map",
                       out_ / m.experiment / store::StabilityMap::file,
                       false,
                       grains * estimated_stability_steps(m, false),
                       grains,
                       m.shear.time_step,
                       needs,
                       phase_,
                       0};
        plan_.jobs.push_back(map);  // rank 0 runs the map's scenes one after another
        return;
      }
      case ManifestKind::shear: {
        open_phase(m);
        std::map<double, std::ptrdiff_t> samples;
        for (std::size_t k = 0; k < m.water_contents.size(); ++k)
          samples[m.water_contents[k]] = sample(m, m.water_contents[k], k);
        const double grains = estimated_grains(m), work = grains * estimated_shear_steps(m.shear, false);
        const std::vector<ShearCase> cases = expand_cases(m);
        const auto inputs = std::make_shared<const Manifest>(m);  // one copy for its cases' checks
        for (std::size_t k = 0; k < cases.size(); ++k) {
          const auto file = case_file(m, cases[k], out_);
          if (known(file) >= 0) continue;  // stored by an earlier manifest: it serves this one
          PlannedJob job{m.experiment,
                         cases[k].id,
                         file,
                         false,
                         work,
                         grains,
                         m.shear.time_step,
                         samples.at(cases[k].water_content),
                         phase_,
                         k};
          job.made_from_inputs = [inputs, c = cases[k]](const store::File& h5) {
            return run::made_from_same_inputs(h5, *inputs, c);
          };
          remember(file, std::move(job));
        }
        return;
      }
    }
  }

  WorkPlan take() { return std::move(plan_); }

 private:
  void open_phase(const Manifest& m) {
    phase_ = plan_.phases.size();
    plan_.phases.push_back(m.experiment);
  }

  std::ptrdiff_t sample(const Manifest& m, double water, std::size_t deal) {
    const auto file = sample_file(m, water, out_);
    if (const std::ptrdiff_t earlier = known(file); earlier >= 0) return earlier;
    const double grains = estimated_grains(m);
    return remember(
        file, PlannedJob{m.experiment, fmt::format("sample w = {:g}", water), file, true,
                         grains * estimated_preparation_steps(m), grains, m.preparation.time_step, -1, phase_, deal});
  }

  std::ptrdiff_t known(const std::filesystem::path& file) const {
    const auto found = index_.find(job_key(file));
    return found == index_.end() ? -1 : found->second;
  }

  std::ptrdiff_t remember(const std::filesystem::path& file, PlannedJob job) {
    const auto index = static_cast<std::ptrdiff_t>(plan_.jobs.size());
    plan_.jobs.push_back(std::move(job));
    index_[job_key(file)] = index;
    return index;
  }

  std::filesystem::path out_;
  WorkPlan plan_;
  std::size_t phase_ = 0;
  std::map<std::string, std::ptrdiff_t> index_;
};

// What a finished result file records of its own making: wall time and grain-steps.
struct Recorded {
  double seconds = 0, work = 0;
};

std::optional<Recorded> recorded(const PlannedJob& job, const store::File& file) {
  const auto number = [&](const char* name) { return file.has_attribute(name) ? file.double_attribute(name) : NAN; };
  Recorded r;
  double steps = NAN, grains = job.grains;
  if (job.sample) {
    r.seconds = number(store::preparation_wall_time_attribute);
    steps = (number("deposition_time_s") + number("consolidation_time_s")) / job.time_step;
  } else {
    r.seconds = number("wall_time_s");
    steps = number("steps") + number("relaxation_time_s") / number("shear_time_step_s");
    if (file.has_attribute("grains")) grains = number("grains");
  }
  if (!std::isfinite(r.seconds)) return std::nullopt;
  r.work = std::isfinite(steps) && grains > 0 ? grains * steps : job.work;  // an older file: the estimate
  return r;
}

std::optional<Recorded> recorded(const PlannedJob& job) {
  std::error_code ec;
  if (job.file.empty() || !std::filesystem::is_regular_file(job.file, ec)) return std::nullopt;
  try {
    const store::File file = store::File::open(job.file);
    if (job.made_from_inputs && !job.made_from_inputs(file)) return std::nullopt;  // stale: run again
    return recorded(job, file);
  } catch (const std::exception&) {
    // Not a readable result (a foreign or damaged file): it tells nothing of the cost.
  }
  return std::nullopt;
}

// Measured seconds and grain-steps, samples apart from cases: the rates they make.
struct RateSums {
  double seconds[2] = {0, 0}, work[2] = {0, 0};
  PlanRates rates;
  void add(bool sample, const Recorded& r) {
    seconds[sample] += r.seconds, work[sample] += r.work;
    ++(sample ? rates.samples_measured : rates.cases_measured);
  }
  // Where none of a kind was measured, `fallback`'s rate.
  PlanRates result(const PlanRates& fallback) const {
    PlanRates out = rates;
    out.sample_seconds_per_work = work[1] > 0 ? seconds[1] / work[1] : fallback.sample_seconds_per_work;
    out.case_seconds_per_work = work[0] > 0 ? seconds[0] / work[0] : fallback.case_seconds_per_work;
    return out;
  }
};

// The cores or ranks a schedule needs of `asked`: at least one, and no more than `useful` (beyond one
// a job, or one a deal, they get nothing: a million cores cost nothing to simulate).
std::size_t used_units(int asked, std::size_t useful) {
  return std::min(static_cast<std::size_t>(std::max(asked, 1)), std::max<std::size_t>(useful, 1));
}

// Each job's seconds plus the longest chain of jobs waiting on it (a case waits only for its sample).
std::vector<double> remaining_chain(const WorkPlan& plan) {
  std::vector<double> chain(plan.jobs.size());
  for (std::size_t j = 0; j < plan.jobs.size(); ++j) chain[j] = plan.jobs[j].seconds;
  for (const PlannedJob& job : plan.jobs)
    if (job.needs >= 0) {
      double& head = chain[static_cast<std::size_t>(job.needs)];
      head = std::max(head, plan.jobs[static_cast<std::size_t>(job.needs)].seconds + job.seconds);
    }
  return chain;
}

}  // namespace

WorkPlan plan_work(const std::vector<Manifest>& manifests, const std::filesystem::path& out) {
  PlanBuilder builder(out);
  for (const Manifest& m : manifests) builder.add(m);
  return builder.take();
}

PlanRates calibrate_plan(WorkPlan& plan, const PlanRates& fallback) {
  RateSums sums;
  for (PlannedJob& job : plan.jobs) {
    const auto stored = recorded(job);
    job.measured = stored.has_value();
    if (!stored) continue;
    job.seconds = stored->seconds;
    job.work = stored->work;
    sums.add(job.sample, *stored);
  }
  const PlanRates rates = sums.result(fallback);
  for (PlannedJob& job : plan.jobs)
    if (!job.measured)
      job.seconds = job.work * (job.sample ? rates.sample_seconds_per_work : rates.case_seconds_per_work);
  return rates;
}

PlanRates measured_rates(const std::filesystem::path& directory) {
  RateSums sums;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(directory, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it->path().extension() != ".h5") continue;
    try {
      PlannedJob job;
      job.file = it->path();
      job.sample = it->path().parent_path().filename() == "samples";
      const store::File file = store::File::open(job.file);
      if (job.sample) {  // its grains from its radii, its step from its provenance (samples before 2026-12-21 lack it)
        if (!file.has_attribute("preparation_time_step_s")) continue;
        job.time_step = file.double_attribute("preparation_time_step_s");
        job.grains = double(file.read_doubles("radius").size());
      } else if (!file.has_attribute("steps") || !file.has_attribute("grains")) {
        continue;  // not a finished case
      }
      const auto stored = recorded(job, file);
      if (stored && stored->work > 0) sums.add(job.sample, *stored);
    } catch (const std::exception&) {
      // Not a readable result: it says nothing of the rates.
    }
  }
  return sums.result(PlanRates{});
}

CriticalPath critical_path(const WorkPlan& plan) {
  CriticalPath path;
  for (std::size_t j = 0; j < plan.jobs.size(); ++j) {
    const PlannedJob& job = plan.jobs[j];
    const double chain = job.seconds + (job.needs >= 0 ? plan.jobs[static_cast<std::size_t>(job.needs)].seconds : 0.0);
    if (chain > path.seconds) path = {chain, static_cast<std::ptrdiff_t>(j)};
  }
  return path;
}

double total_seconds(const WorkPlan& plan) {
  return std::accumulate(plan.jobs.begin(), plan.jobs.end(), 0.0,
                         [](double sum, const PlannedJob& job) { return sum + job.seconds; });
}

double one_process_seconds(const WorkPlan& plan, int cores) {
  const std::size_t n = plan.jobs.size();
  const std::vector<double> chain = remaining_chain(plan);
  constexpr double unscheduled = std::numeric_limits<double>::infinity();
  const std::size_t used = used_units(cores, n);
  std::vector<double> finish(n, unscheduled), core_free(used, 0.0);
  double end = 0.0;
  for (std::size_t placed = 0; placed < n;) {
    double& core = *std::min_element(core_free.begin(), core_free.end());
    // Of the jobs whose sample is done by then, the one heading the longest chain; if none is ready, the core
    // waits for the earliest sample to finish.
    std::ptrdiff_t best = -1;
    double ready_at = unscheduled;
    for (std::size_t j = 0; j < n; ++j) {
      if (finish[j] != unscheduled) continue;
      const std::ptrdiff_t needs = plan.jobs[j].needs;
      const double ready = needs < 0 ? 0.0 : finish[static_cast<std::size_t>(needs)];
      ready_at = std::min(ready_at, ready);
      if (ready <= core && (best < 0 || chain[j] > chain[static_cast<std::size_t>(best)]))
        best = static_cast<std::ptrdiff_t>(j);
    }
    if (best < 0) {
      if (ready_at == unscheduled) throw std::logic_error("one_process_seconds: a job waits for a job never placed");
      core = ready_at;
      continue;
    }
    const auto j = static_cast<std::size_t>(best);
    finish[j] = core + plan.jobs[j].seconds;
    core = finish[j];
    end = std::max(end, finish[j]);
    ++placed;
  }
  return end;
}

double mpi_seconds(const WorkPlan& plan, int ranks) {
  // Ranks beyond the largest deal index get nothing: deal % ranks is the deal itself there.
  std::size_t deals = 1;
  for (const PlannedJob& job : plan.jobs) deals = std::max(deals, job.deal + 1);
  const std::size_t r = used_units(ranks, deals);
  double wall = 0.0;
  for (std::size_t phase = 0; phase < plan.phases.size(); ++phase) {
    for (const bool samples : {true, false}) {  // the samples, a barrier, then the cases
      std::vector<double> busy(r, 0.0);
      for (const PlannedJob& job : plan.jobs)
        if (job.phase == phase && job.sample == samples) busy[job.deal % r] += job.seconds;
      wall += *std::max_element(busy.begin(), busy.end());
    }
  }
  return wall;
}

std::vector<int> assign_ranks(const WorkPlan& plan, const std::vector<double>& weights, int ranks) {
  // Ranks beyond one a job get none (the lightest is always among the first): the deal is the same.
  const std::size_t r = used_units(ranks, plan.jobs.size());
  std::vector<int> rank_of(plan.jobs.size(), 0);
  for (const bool samples : {true, false}) {  // two deals: all samples are ready before any case starts
    std::vector<std::size_t> order;
    for (std::size_t j = 0; j < plan.jobs.size(); ++j)
      if (plan.jobs[j].sample == samples) order.push_back(j);
    // Heaviest first; ties in plan order, so every rank computes the same deal.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return weights[a] > weights[b]; });
    std::vector<double> load(r, 0.0);
    for (const std::size_t j : order) {
      const auto lightest = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
      rank_of[j] = static_cast<int>(lightest);
      load[lightest] += weights[j];
    }
  }
  return rank_of;
}

double mpi_queue_seconds(const WorkPlan& plan, const std::vector<int>& rank_of, int ranks) {
  const std::size_t r = used_units(ranks, plan.jobs.size());
  double wall = 0.0;
  for (const bool samples : {true, false}) {
    std::vector<double> busy(r, 0.0);
    for (std::size_t j = 0; j < plan.jobs.size(); ++j)
      if (plan.jobs[j].sample == samples) busy[static_cast<std::size_t>(rank_of[j]) % r] += plan.jobs[j].seconds;
    wall += *std::max_element(busy.begin(), busy.end());
  }
  return wall;
}

}  // namespace pendular
