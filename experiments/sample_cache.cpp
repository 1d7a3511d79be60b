#include "experiments/sample_cache.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <future>
#include <map>
#include <mutex>

#include "experiments/job_slots.hpp"
#include "store/case_layout.hpp"
#include "store/state_io.hpp"

namespace pendular {

std::filesystem::path sample_file(const Manifest& manifest, double water_content, const std::filesystem::path& out) {
  return out / "samples" / fmt::format("sample-{:016x}.h5", run::fnv1a(run::sample_identity(manifest, water_content)));
}

namespace run {
namespace {

// Samples being prepared in this process, by file: a manifest that needs a sample another manifest
// beside it is preparing (reproduce runs them side by side) waits for it and reuses it, rather than
// preparing it twice.
class SampleClaims {
 public:
  // None: the caller prepares the sample and calls done() after. Otherwise the preparation to await.
  std::optional<std::shared_future<void>> claim(const std::filesystem::path& file) {
    std::lock_guard lock(mutex_);
    if (const auto it = running_.find(file); it != running_.end()) return it->second.future;
    Entry& entry = running_[file];
    entry.future = entry.promise.get_future().share();
    return std::nullopt;
  }
  void done(const std::filesystem::path& file) {
    std::lock_guard lock(mutex_);
    const auto it = running_.find(file);
    it->second.promise.set_value();
    running_.erase(it);
  }

 private:
  struct Entry {
    std::promise<void> promise;
    std::shared_future<void> future;
  };
  std::mutex mutex_;
  std::map<std::filesystem::path, Entry> running_;
};
SampleClaims& sample_claims() {
  static SampleClaims claims;
  return claims;
}

// wall_seconds: every segment's; earlier_seconds: those before a resume (0 for one segment).
void save_sample(const std::filesystem::path& path, const Manifest& m, double water_content, const PreparedSample& s,
                 double wall_seconds, double earlier_seconds, int threads) {
  write_atomically(path, [&](store::File& file) {
    write_sample_provenance(file, m, threads);
    file.attribute(store::sample_identity_attribute, sample_identity(m, water_content));
    store::write_prepared_sample(file, s, water_content, wall_seconds, earlier_seconds);
  });
}

// A preparation checkpoint: the phase, the simulation, and what the finished phases reported.
void write_preparation_checkpoint(const store::Group& g, const PreparationProgress& p) {
  store::write_state(g.create_group("state"), p.simulation);
  store::write_preparation_progress(g, p);
}

PreparationProgress read_preparation_checkpoint(const store::Group& g, double density) {
  PreparationProgress p;
  // A sample's grains share one law (InteractionTable::uniform): material 0 only.
  p.simulation = store::read_state(g.open_group("state"), density, 1);
  store::read_preparation_progress(g, p);
  return p;
}

std::optional<PreparedSample> load_sample(const store::File& file, const Manifest& m, double water_content) {
  if (file.string_attribute(store::sample_identity_attribute) != sample_identity(m, water_content)) return std::nullopt;
  return store::read_prepared_sample(file, m.material.grain_density);
}

}  // namespace

std::size_t SampleSet::index_of(double water_content) const {
  return static_cast<std::size_t>(std::find(waters.begin(), waters.end(), water_content) - waters.begin());
}

bool any_case_needs(const RunContext& context, const std::vector<ShearCase>& cases, double water_content) {
  for (std::size_t c = 0; c < cases.size(); ++c)
    if (cases[c].water_content == water_content &&
        context.pool.owns(case_file(context.manifest, cases[c], context.options.out), c))
      return true;
  return false;
}

SampleSet prepare_samples_for_cases(RunContext& context, const std::vector<ShearCase>& cases) {
  context.tally([&](RunContext::Tally& t) { t.summary.cases = cases.size(); });
  const std::vector<double>& waters = context.manifest.water_contents;
  return prepare_samples(context, waters, [&](std::size_t k) { return any_case_needs(context, cases, waters[k]); });
}

std::optional<RunSummary> failed_sample(RunContext& context, const SampleSet& samples, bool runs_here) {
  if (!runs_here || samples.samples[0] || samples.failures[0].empty()) return std::nullopt;
  context.tally([&](RunContext::Tally& t) {
    t.summary.failed = 1;
    t.summary.failures.push_back("sample: " + samples.failures[0]);
  });
  return context.summary();
}

SampleSet prepare_samples(RunContext& context, std::vector<double> water_contents,
                          const std::function<bool(std::size_t)>& needed_here) {
  const Manifest& manifest = context.manifest;
  const RunOptions& options = context.options;
  const int threads_per_job = context.pool.threads_per_job();
  auto& board = context.board;
  // A stored sample, or nothing (not there, set aside, or made for another sample).
  const auto stored_sample = [&](const std::filesystem::path& file, double water) {
    std::optional<PreparedSample> sample;
    context.read_whole(file, [&](const store::File& stored) { sample = load_sample(stored, manifest, water); });
    return sample;
  };
  SampleSet set;
  set.waters = std::move(water_contents);
  const auto mine = [&](std::size_t k) {
    return context.pool.owns(sample_file(manifest, set.waters[k], options.out), k);
  };
  set.samples.resize(set.waters.size());
  set.failures.resize(set.waters.size());
  const std::vector<double>& waters = set.waters;
  auto& samples = set.samples;
  auto& sample_failures = set.failures;
  std::mutex deposition_mutex;
  std::optional<std::shared_future<std::optional<DepositedBed>>> shared_deposition;
  std::string deposited_by;
  context.pool.for_each(waters.size(), [&](std::size_t k) {
    if (options.stop && options.stop->load()) return;
    if (!mine(k)) return;  // another rank prepares it
    const auto path = sample_file(manifest, waters[k], options.out);
    while (const auto other = sample_claims().claim(path)) {  // then it is reused below
      const JobSlots::Lend lend(options.slots, options.priority);
      other->wait();
    }
    struct Unclaim {
      const std::filesystem::path& file;
      ~Unclaim() { sample_claims().done(file); }
    } unclaim{path};
    if (auto cached = stored_sample(path, waters[k])) {  // the stored file closes before any rewrite
      samples[k] = std::move(cached);
      context.tally([](RunContext::Tally& t) { ++t.summary.samples_reused; });
      board.line(fmt::format("sample w = {:g}: reused {}", waters[k], path.string()));
      return;
    }
    PreparationSpec spec = manifest.preparation;
    spec.water_content = waters[k];
    const auto t0 = Clock::now();
    auto last = t0;
    auto last_checkpoint = t0;
    // A preparation checkpoint counts only if made for this very sample (same identity).
    const std::filesystem::path checkpoint_path = checkpoint_file(path);
    std::optional<PreparationProgress> resume_from;
    double earlier_wall = 0.0;  // the earlier segments' cost, each up to its last checkpoint
    const auto read_checkpoint = [&](const store::File& file) {
      if (!file.has_attribute(store::sample_identity_attribute) ||
          file.string_attribute(store::sample_identity_attribute) != sample_identity(manifest, waters[k]))
        return;
      auto progress = read_preparation_checkpoint(file, manifest.material.grain_density);
      earlier_wall = file.has_attribute("wall_time_s") ? file.double_attribute("wall_time_s") : 0.0;
      resume_from = std::move(progress);
    };
    if (options.resume && context.read_whole(checkpoint_path, read_checkpoint)) {
      if (resume_from)
        board.line(fmt::format("sample w = {:g}: resuming the {} from {}", waters[k],
                               resume_from->phase == 1 ? "deposition" : "consolidation", checkpoint_path.string()));
      else
        board.line(fmt::format("sample w = {:g}: the checkpoint {} was made for another sample; preparing afresh",
                               waters[k], checkpoint_path.string()));
    }
    PreparationHooks hooks;
    hooks.progress = [&](const char* phase, double t, double measure) {
      if (Clock::now() - last < std::chrono::seconds(5)) return;
      last = Clock::now();
      board.line(fmt::format("sample w = {:g}: {} at {:.3f} s simulated ({} {:.4g})", waters[k], phase, t,
                             std::string(phase) == "consolidation" ? "phi" : "kinetic energy ratio", measure));
    };
    hooks.checkpoint_due = [&] {  // asked at every check: also where the preparation takes or gives back idle cores
      context.pool.share_idle_cores();
      return std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= options.checkpoint_interval;
    };
    hooks.checkpoint = [&](const PreparationProgress& progress) {
      write_atomically(checkpoint_path, [&](store::File& file) {
        write_sample_provenance(file, manifest, threads_per_job);
        file.attribute(store::sample_identity_attribute, sample_identity(manifest, waters[k]));
        file.attribute("wall_time_s", earlier_wall + std::chrono::duration<double>(Clock::now() - t0).count());
        write_preparation_checkpoint(file, progress);
      });
      last_checkpoint = Clock::now();
    };
    if (options.stop) hooks.stop_requested = [&] { return options.stop->load(); };
    std::optional<DepositedBed> bed;
    std::optional<std::promise<std::optional<DepositedBed>>> depositing;  // set: this sample deposits for all
    if (!resume_from || resume_from->phase == 1) {
      std::unique_lock lock(deposition_mutex);
      if (shared_deposition) {
        const auto future = *shared_deposition;
        const std::string by = deposited_by;
        lock.unlock();
        {
          const JobSlots::Lend lend(options.slots, options.priority);
          future.wait();
        }
        bed = future.get();
        if (bed) board.line(fmt::format("sample w = {:g}: deposition shared with sample w = {}", waters[k], by));
      } else {
        depositing.emplace();
        shared_deposition = depositing->get_future().share();
        deposited_by = fmt::format("{:g}", waters[k]);
        hooks.deposited = [&](const DepositedBed& deposited) {
          depositing->set_value(deposited);
          depositing.reset();
        };
      }
    }
    // Whatever ends this preparation, a waiting sample must not wait for ever.
    struct ReleaseWaiting {
      std::optional<std::promise<std::optional<DepositedBed>>>& promise;
      ~ReleaseWaiting() {
        if (promise) promise->set_value(std::nullopt);
      }
    } release_waiting{depositing};
    PreparedSample s;
    try {
      // With a shared bed the sample's own deposition checkpoint, if any, is not needed.
      s = prepare_sample(spec, hooks, bed || !resume_from ? nullptr : &*resume_from, bed ? &*bed : nullptr);
    } catch (const PreparationInterrupted& stop) {
      board.line(fmt::format("sample w = {:g}: {}; checkpoint {}", waters[k], stop.what(), checkpoint_path.string()));
      context.tally([](RunContext::Tally& t) { ++t.summary.interrupted; });
      return;
    } catch (const SimulationFault& fault) {
      // Its cases are marked FAILED below; the other samples and cases go on.
      sample_failures[k] = fault.what();
      board.line(fmt::format("sample w = {:g}: FAILED: {}", waters[k], fault.what()));
      context.tally([](RunContext::Tally& t) { ++t.summary.samples_failed; });
      return;
    }
    const double wall = earlier_wall + std::chrono::duration<double>(Clock::now() - t0).count();
    save_sample(path, manifest, waters[k], s, wall, earlier_wall, threads_per_job);
    std::filesystem::remove(checkpoint_path);
    board.line(fmt::format("sample w = {:g}: {} grains, phi = {:.4f}{}, wet z = {:.2f}, {:.0f} s -> {}", waters[k],
                           s.particles.size(), s.solid_fraction,
                           s.reached_target ? "" : " (target not reached: limited by the walls)", s.coordination, wall,
                           path.string()));
    samples[k] = std::move(s);
    context.tally([](RunContext::Tally& t) { ++t.summary.samples_prepared; });
  });
  if (options.ranks > 1) {
    // Every rank waits for every sample, then loads those its cases need from the store.
    options.barrier();
    for (std::size_t k = 0; k < waters.size(); ++k) {
      if (samples[k] || options.prepare_only || !sample_failures[k].empty()) continue;
      if (!needed_here(k)) continue;
      const auto path = sample_file(manifest, waters[k], options.out);
      samples[k] = stored_sample(path, waters[k]);
      if (!samples[k] &&
          !(options.stop && options.stop->load()))  // its preparation failed there: that rank's log says why
        sample_failures[k] =
            "the sample another rank was to prepare is missing (" + path.string() + "); see that rank's log";
    }
  }
  return set;
}

}  // namespace run
}  // namespace pendular
