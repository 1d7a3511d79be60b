// Kind stability (the workbench's stability map): one short wet shear at several time steps of the
// guide and both redistribution methods, each run classed stable, inaccurate or failed.
#include <cmath>
#include <numeric>

#include <fmt/core.h>

#include "experiments/kinds/kinds.hpp"
#include "experiments/run_context.hpp"
#include "experiments/sample_cache.hpp"
#include "store/experiment_layouts.hpp"

namespace pendular {

// The stability map: the manifest's shear repeated at each time-step factor of the guide and each
// redistribution method, from one prepared sample; each run classed against the smallest factor's.
namespace {
RunSummary run_stability_map(const Manifest& m, const PreparedSample& sample, const RunOptions& options, int threads,
                             run::Clock::time_point start) {
  const StabilitySpec& st = m.stability;
  std::vector<double> factor, method, verdict, tau_mean, energy_mean, steps, wall;
  std::vector<std::string> messages;
  for (const Redistribution r : m.methods) {
    double reference_tau = 0, reference_energy = 0;
    for (std::size_t k = 0; k < st.time_step_factors.size(); ++k) {
      if (options.stop && options.stop->load()) break;
      ShearSpec spec = m.shear;
      spec.confining_stress = m.confining_stresses.front();
      spec.method = r;
      spec.time_step = st.time_step_factors[k] * m.time_step_guide;
      std::vector<double> tau, energy;
      ShearHooks hooks;
      hooks.record = [&](const ShearRecord& rec) {
        tau.push_back(rec.tau);
        energy.push_back(rec.kinetic_energy);
      };
      const auto t0 = run::Clock::now();
      int cls = 0;
      std::string why;
      std::size_t run_steps = 0;
      double tau_avg = NAN, energy_avg = NAN;
      try {
        run_steps = run_shear(sample, m.preparation, spec, hooks).steps;
        // Means over the second half of the records: past the first rise.
        const std::size_t from = tau.size() / 2;
        tau_avg = std::accumulate(tau.begin() + long(from), tau.end(), 0.0) / double(tau.size() - from);
        energy_avg = std::accumulate(energy.begin() + long(from), energy.end(), 0.0) / double(energy.size() - from);
        if (k == 0) reference_tau = tau_avg, reference_energy = energy_avg;
        if (std::abs(tau_avg - reference_tau) > st.tau_bound * std::abs(reference_tau))
          cls = 1, why = "tau off the reference";
        if (energy_avg > st.energy_bound * reference_energy) cls = 1, why = "kinetic energy above the reference";
      } catch (const SimulationFault& fault) {
        cls = 2;
        why = fault.what();
      }
      const double seconds = run::seconds_since(t0);
      static const char* names[3] = {"stable", "inaccurate", "failed"};
      fmt::print(stderr, "{}: method {}, dt = {:g} x guide ({:.3g} s): {}{}{} ({:.0f} s)\n", m.experiment,
                 r == Redistribution::global ? 1 : 2, st.time_step_factors[k], spec.time_step, names[cls],
                 why.empty() ? "" : ": ", why.substr(0, 160), seconds);
      factor.push_back(st.time_step_factors[k]);
      method.push_back(r == Redistribution::global ? 1 : 2);
      verdict.push_back(cls);
      tau_mean.push_back(tau_avg);
      energy_mean.push_back(energy_avg);
      steps.push_back(double(run_steps));
      wall.push_back(seconds);
    }
  }
  const auto target = options.out / m.experiment / store::StabilityMap::file;
  run::write_atomically(target, [&](store::File& file) {
    run::write_provenance(file, m, threads);
    file.attribute("time_step_guide_s", m.time_step_guide);
    file.attribute("tau_bound", st.tau_bound);
    file.attribute("energy_bound", st.energy_bound);
    file.attribute("confining_stress_Pa", m.confining_stresses.front());
    file.attribute("water_content", m.water_contents.front());
    store::StabilityMap{factor, method, verdict, tau_mean, energy_mean, steps, wall}.write(file);
  });
  fmt::print(stderr, "{}: {} runs -> {}\n", m.experiment, factor.size(), target.string());
  RunSummary summary;
  summary.cases = summary.ran = factor.size();
  summary.wall_seconds = run::seconds_since(start);
  return summary;
}

}  // namespace

RunSummary run_stability_experiment(const Manifest& manifest, const RunOptions& options) {
  run::RunContext context(manifest, options);
  const auto cases = expand_cases(manifest);
  // One job, the map (its scenes one after another), where its sample is loaded.
  const bool here = context.pool.owns(options.out / manifest.experiment / store::StabilityMap::file, 0);
  context.tally([&](run::RunContext::Tally& t) { t.summary.cases = cases.size(); });
  // (The map runs on the first water content's sample.)
  const run::SampleSet samples =
      run::prepare_samples(context, manifest.water_contents, [&](std::size_t k) { return here && k == 0; });
  if (const auto ended = context.ended_before_the_cases()) return *ended;
  if (const auto failed = run::failed_sample(context, samples, here)) return *failed;
  if (!here) return context.summary();
  RunSummary map =
      run_stability_map(manifest, *samples.samples[0], options, context.pool.threads_per_job(), context.start);
  const RunSummary prepared = context.summary();
  map.samples_prepared = prepared.samples_prepared;
  map.samples_reused = prepared.samples_reused;
  map.samples_failed = prepared.samples_failed;
  return map;
}

}  // namespace pendular
