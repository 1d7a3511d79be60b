#include "experiments/orchestrator.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <future>
#include <mutex>
#include <numeric>
#include <optional>
#include <sstream>
#include <thread>

#include "engine/simulation.hpp"
#include "store/case_layout.hpp"
#include "store/hdf5_file.hpp"
#include "store/safe_files.hpp"
#include "store/state_io.hpp"

#ifndef PENDULAR_GIT_REVISION
#define PENDULAR_GIT_REVISION "unknown"
#endif
#ifndef PENDULAR_BUILD_FLAGS
#define PENDULAR_BUILD_FLAGS "unknown"
#endif

namespace pendular {

namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

// Exactly the inputs that shape a prepared sample.
std::string sample_identity(const Manifest& m, double water_content) {
  const PreparationSpec& p = m.preparation;
  std::ostringstream id;
  id.precision(17);
  // v2: the contact law's every parameter (its description, engine/contact/parameters.hpp) and the free lid.
  id << "v2|" << m.material.text << "|" << m.profile << "|" << p.seed << "|" << p.geometry.diameter << "|"
     << p.geometry.lower_height << "|" << p.geometry.upper_sample_height << "|" << p.geometry.upper_ring_height << "|"
     << water_content << "|" << p.consolidation_stress << "|" << p.target_solid_fraction << "|" << p.time_step << "|"
     << p.grains << "|" << p.max_consolidation_time << "|" << p.lid_mass << "|" << p.material.wall_friction << "|"
     << p.skin_fraction;
  for_each_contact_value(p.material.grain_law,
                         [&](std::string_view key, double value) { id << "|" << key << "=" << value; });
  return id.str();
}

void write_provenance(const store::Group& root, const Manifest& m, int threads) {
  root.attribute("pendular_git_revision", std::string(PENDULAR_GIT_REVISION));
  root.attribute("compiler", std::string(__VERSION__));
  root.attribute("build_flags", std::string(PENDULAR_BUILD_FLAGS));
  root.attribute("threads", static_cast<std::int64_t>(threads));
  root.attribute("seed", static_cast<std::int64_t>(m.preparation.seed));
  root.attribute("experiment", m.experiment);
  root.attribute("profile", m.profile);
  root.attribute("manifest_file", m.file);
  root.attribute("manifest_resolved", m.resolved_yaml);
  root.attribute("material_card_file", m.material.file);
  root.attribute("material_card", m.material.text);
  // The contact law as run, from its one description (engine/contact/parameters.hpp).
  const ContactLawParameters& law = m.preparation.material.grain_law;
  root.attribute("tangential_law", std::string(keyword_of(law.tangential)));
  for (const auto& field : contact_parameter_fields)
    root.attribute("contact_" + std::string(field.key), law.*field.member);
}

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

// wall_seconds: every segment's; earlier_seconds: those before a resume (0 for one segment).
void save_sample(const std::filesystem::path& path, const Manifest& m, double water_content, const PreparedSample& s,
                 double wall_seconds, double earlier_seconds, int threads) {
  write_atomically(path, [&](store::File& file) {
    write_provenance(file, m, threads);
    file.attribute("sample_identity", sample_identity(m, water_content));
    file.attribute("water_content", water_content);
    file.attribute("water_volume_m3", s.water_volume);
    file.attribute("lid_height_m", s.lid_height);
    file.attribute("solid_fraction", s.solid_fraction);
    file.attribute("reached_target_solid_fraction", static_cast<std::int64_t>(s.reached_target));
    file.attribute("wet_coordination", s.coordination);
    file.attribute("attribution_bonds", static_cast<std::int64_t>(s.attribution.bonds));
    file.attribute("attribution_coordination", s.attribution.coordination);
    file.attribute("deposition_time_s", s.deposition_time);
    file.attribute("consolidation_time_s", s.consolidation_time);
    file.attribute("preparation_wall_time_s", wall_seconds);
    file.attribute("preparation_earlier_wall_time_s", earlier_seconds);
    const auto& p = s.particles;
    std::vector<double> position, radius(p.radius), free(p.free_liquid);
    for (const auto& x : p.position) position.insert(position.end(), {x.x(), x.y(), x.z()});
    file.write("position", position, 3, "m");
    file.write("radius", radius, 1, "m");
    file.write("free_liquid", free, 1, "m^3");
    store::write_bonds(file, s.bonds);
  });
}

// A preparation checkpoint: the phase, the simulation, and what the finished phases reported.
void write_preparation_checkpoint(const store::Group& g, const PreparationProgress& p) {
  store::write_state(g.create_group("state"), p.simulation);
  store::write_preparation_progress(g, p);
}

PreparationProgress read_preparation_checkpoint(const store::Group& g, double density) {
  PreparationProgress p;
  p.simulation = store::read_state(g.open_group("state"), density);
  store::read_preparation_progress(g, p);
  return p;
}

std::optional<PreparedSample> load_sample(const store::File& file, const Manifest& m, double water_content) {
  if (file.string_attribute("sample_identity") != sample_identity(m, water_content)) return std::nullopt;
  PreparedSample s;
  s.water_volume = file.double_attribute("water_volume_m3");
  s.lid_height = file.double_attribute("lid_height_m");
  s.solid_fraction = file.double_attribute("solid_fraction");
  s.coordination = file.double_attribute("wet_coordination");
  const auto position = file.read_doubles("position");
  const auto radius = file.read_doubles("radius");
  const auto free = file.read_doubles("free_liquid");
  for (std::size_t i = 0; i < radius.size(); ++i) {
    s.particles.add(Vec3(position[3 * i], position[3 * i + 1], position[3 * i + 2]), radius[i],
                    m.material.grain_density);
    s.particles.free_liquid[i] = free[i];
  }
  s.bonds = store::read_bonds(file);
  return s;
}

// Progress lines from several workers, one at a time, at most every few seconds per case.
class Board {
 public:
  void line(const std::string& text) {
    std::lock_guard lock(mutex_);
    fmt::print(stderr, "{}\n", text);
  }

 private:
  std::mutex mutex_;
};

}  // namespace

std::filesystem::path sample_file(const Manifest& manifest, double water_content, const std::filesystem::path& out) {
  return out / "samples" / fmt::format("sample-{:016x}.h5", fnv1a(sample_identity(manifest, water_content)));
}

std::filesystem::path checkpoint_file(const std::filesystem::path& case_path) {
  return case_path.string() + ".checkpoint";
}

std::filesystem::path case_file(const Manifest& manifest, const ShearCase& shear_case,
                                const std::filesystem::path& out) {
  return out / manifest.experiment / (shear_case.id + ".h5");
}

namespace {

// Fig. 8: f_c(gap) for each bridge volume, with rupture distance, f_0 and kappa = f_0 / sqrt(R1 R2).
RunSummary run_capillary_law(const Manifest& m, const RunOptions& options) {
  const auto start = Clock::now();
  const CapillaryCurves& c = m.capillary;
  std::vector<double> gaps, forces, ruptures, f0, kappa;
  for (std::size_t k = 0; k < c.gap_count; ++k)
    gaps.push_back(c.gap_from +
                   (c.gap_to - c.gap_from) * static_cast<double>(k) / static_cast<double>(c.gap_count - 1));
  for (const double volume : c.volumes) {
    const CapillaryBridge bridge = make_capillary_bridge(c.radius_1, c.radius_2, volume, m.material.liquid);
    for (const double gap : gaps) forces.push_back(bridge.force(gap));
    ruptures.push_back(bridge.rupture_gap);
    f0.push_back(-bridge.contact_force);
    kappa.push_back(-bridge.contact_force / std::sqrt(c.radius_1 * c.radius_2));
  }
  const auto target = options.out / m.experiment / "curves.h5";
  write_atomically(target, [&](store::File& file) {
    write_provenance(file, m, 1);
    file.attribute("radius_1_m", c.radius_1);
    file.attribute("radius_2_m", c.radius_2);
    file.write("gap", gaps, 1, "m");
    file.write("volume", c.volumes, 1, "m^3");
    file.write("force", forces, gaps.size(), "N (rows: volumes, columns: gaps; negative = attractive)");
    file.write("rupture_gap", ruptures, 1, "m");
    file.write("f0", f0, 1, "N");
    file.write("kappa", kappa, 1, "N/m");
  });
  fmt::print(stderr, "{}: {} curves of {} gaps -> {}\n", m.experiment, c.volumes.size(), gaps.size(), target.string());
  RunSummary summary;
  summary.cases = summary.ran = 1;
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace

// The stability map: the manifest's shear repeated at each time-step factor of the guide and each
// redistribution method, from one prepared sample; each run classed against the smallest factor's.
RunSummary run_stability(const Manifest& m, const PreparedSample& sample, const RunOptions& options, int threads,
                         Clock::time_point start) {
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
      const auto t0 = Clock::now();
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
      const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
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
  const auto target = options.out / m.experiment / "map.h5";
  write_atomically(target, [&](store::File& file) {
    write_provenance(file, m, threads);
    file.attribute("time_step_guide_s", m.time_step_guide);
    file.attribute("tau_bound", st.tau_bound);
    file.attribute("energy_bound", st.energy_bound);
    file.attribute("confining_stress_Pa", m.confining_stresses.front());
    file.attribute("water_content", m.water_contents.front());
    file.write("time_step_factor", factor, 1, "1 (of the guide)");
    file.write("method", method, 1, "1 or 2");
    file.write("class", verdict, 1, "0 stable, 1 inaccurate, 2 failed");
    file.write("tau_mean", tau_mean, 1, "Pa (second half of the run; NaN when failed)");
    file.write("kinetic_energy_mean", energy_mean, 1, "J");
    file.write("steps", steps, 1, "1");
    file.write("wall_time", wall, 1, "s");
  });
  fmt::print(stderr, "{}: {} runs -> {}\n", m.experiment, factor.size(), target.string());
  RunSummary summary;
  summary.cases = summary.ran = factor.size();
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

// The speed/accuracy study: each distinct scene run as a shear manifest of its own under
// <study>/<slug>/ (so finished scenes are kept, stale ones rerun, interrupted ones resumed like any
// case), then an index of which scene stands for which knob value.
static std::string split_last(const std::string& dotted) { return dotted.substr(dotted.rfind('.') + 1); }

static RunSummary run_study(const Manifest& m, const RunOptions& options) {
  const auto start = Clock::now();
  const std::vector<StudySetting> settings = expand_study(m);
  RunSummary total;
  for (std::size_t k = 0; k < settings.size(); ++k) {
    if (options.stop && options.stop->load()) {
      ++total.interrupted;
      break;
    }
    const StudySetting& setting = settings[k];
    const std::string what = setting.slug == "base" ? "the base scene"
                             : setting.knobs.empty()
                                 ? "every knob at its chosen value (the quick profile's scene)"
                                 : m.study.knobs[setting.knobs.front()].key + " = " +
                                       m.study.knobs[setting.knobs.front()].values[setting.values.front()];
    if (options.rank == 0)
      fmt::print(stderr, "{}: scene {}/{} ({}): {}\n", m.experiment, k + 1, settings.size(), setting.slug, what);
    const RunSummary s = run_manifest(study_setting_manifest(m, setting), options);
    total.cases += s.cases;
    total.ran += s.ran;
    total.reused += s.reused;
    total.resumed += s.resumed;
    total.samples_prepared += s.samples_prepared;
    total.samples_reused += s.samples_reused;
    total.samples_failed += s.samples_failed;
    total.failed += s.failed;
    total.interrupted += s.interrupted;
    for (const auto& f : s.failures) total.failures.push_back(setting.slug + "/" + f);
  }
  if (options.rank == 0 && !options.prepare_only && total.interrupted == 0) {
    const auto target = options.out / m.experiment / "study.h5";
    write_atomically(target, [&](store::File& file) {
      write_provenance(file, m, omp_get_max_threads());
      file.attribute("scenes", static_cast<std::int64_t>(settings.size()));
      const store::Group entries = file.create_group("entries");
      std::size_t n = 0;
      for (const StudySetting& setting : settings)
        for (std::size_t p = 0; p < setting.knobs.size(); ++p) {
          const StudyKnob& knob = m.study.knobs[setting.knobs[p]];
          const std::size_t v = setting.values[p];
          const store::Group e = entries.create_group(fmt::format("{:03d}", n++));
          e.attribute("knob_index", static_cast<std::int64_t>(setting.knobs[p]));
          e.attribute("knob", knob.name);
          e.attribute("key", knob.key);
          e.attribute("value", knob.values[v]);
          e.attribute("value_index", static_cast<std::int64_t>(v));
          e.attribute("scene", setting.slug);
          e.attribute("reference", static_cast<std::int64_t>(v == 0));
          e.attribute("chosen", static_cast<std::int64_t>(!knob.chosen.empty() && knob.values[v] == knob.chosen));
        }
      // The chosen combination as one more knob, with the base scene as its reference.
      for (const StudySetting& setting : settings) {
        if (!setting.combined) continue;
        std::string values;
        for (const auto& knob : m.study.knobs)
          if (!knob.chosen.empty()) values += (values.empty() ? "" : ", ") + split_last(knob.key) + " " + knob.chosen;
        for (int reference = 1; reference >= 0; --reference) {
          const store::Group e = entries.create_group(fmt::format("{:03d}", n++));
          e.attribute("knob_index", static_cast<std::int64_t>(m.study.knobs.size()));
          e.attribute("knob", std::string("chosen combination"));
          e.attribute("key", std::string("(every chosen value)"));
          e.attribute("value", reference ? std::string("the base scene") : values);
          e.attribute("value_index", static_cast<std::int64_t>(reference ? 0 : 1));
          e.attribute("scene", reference ? std::string("base") : setting.slug);
          e.attribute("reference", static_cast<std::int64_t>(reference));
          e.attribute("chosen", static_cast<std::int64_t>(!reference));
        }
      }
    });
    fmt::print(stderr, "{}: {} scenes, index -> {}\n", m.experiment, settings.size(), target.string());
  }
  total.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return total;
}

RunSummary run_manifest(const Manifest& manifest, const RunOptions& options) {
  if (options.ranks > 1 && !options.barrier) throw std::invalid_argument("run_manifest: several ranks need a barrier");
  if (manifest.kind == ManifestKind::speed_accuracy) return run_study(manifest, options);
  const auto mine = [&](std::size_t index) {
    return static_cast<int>(index % static_cast<std::size_t>(options.ranks)) == options.rank;
  };
  if (manifest.kind == ManifestKind::capillary_law)
    return mine(0) ? run_capillary_law(manifest, options) : RunSummary{};
  if (manifest.kind == ManifestKind::analysis) {  // nothing to run: the report reads the runs it names
    if (mine(0))
      fmt::print(stderr, "{}: an analysis of {}'s runs ({}), drawn and checked by the report\n", manifest.experiment,
                 manifest.analysis.of, manifest.paper);
    return RunSummary{};
  }
  const auto start = Clock::now();
  RunSummary summary;
  const auto cases = expand_cases(manifest);
  summary.cases = cases.size();
  const int jobs = std::max(1, options.jobs);
  const int threads_per_job = std::max(1, omp_get_max_threads() / jobs);
  Board board;
  // A stored file (sample, case, checkpoint), opened once and its digest verified; one that does not
  // open whole, or whose content digest no longer matches, is moved to NAME.rejected (kept for a
  // look, replacing an older one) and its work is done again; the other cases go on. Nothing when the
  // file is not (or no longer) there.
  const auto whole = [&](const std::filesystem::path& file) -> std::optional<store::File> {
    if (!std::filesystem::exists(file)) return std::nullopt;
    try {
      return store::File::open(file);
    } catch (const store::Hdf5Error& e) {
      const std::filesystem::path aside = file.string() + ".rejected";
      std::error_code ec;
      std::filesystem::rename(file, aside, ec);
      if (ec) throw store::Hdf5Error(std::string(e.what()) + "; it cannot be set aside: " + ec.message());
      board.line(fmt::format("{}; set aside as {}, its work is done again", e.what(), aside.string()));
      return std::nullopt;
    }
  };
  std::mutex summary_mutex;
  double case_seconds = 0.0;  // wall time of the cases run in this call, for the experiment's ETA (under summary_mutex)

  // Samples first, one per water content, in parallel.
  // Fig. 16 attributes every water content on one dry sample; shear tests need one sample per w.
  const bool attribution = manifest.kind == ManifestKind::bond_attribution;
  std::vector<double> waters = attribution ? std::vector<double>{0.0} : manifest.water_contents;
  std::vector<std::optional<PreparedSample>> samples(waters.size());
  std::vector<std::string> sample_failures(waters.size());  // why a sample could not be prepared
  // Every sample of a manifest deposits the same dry bed (the water comes after, and the rest of the
  // preparation spec is the manifest's): the first sample that needs a deposition makes it, the
  // others wait for its bed. If it fails or is interrupted they deposit for themselves.
  std::mutex deposition_mutex;
  std::optional<std::shared_future<std::optional<DepositedBed>>> shared_deposition;
  std::string deposited_by;
  auto parallel_for = [&](std::size_t count, const std::function<void(std::size_t)>& body) {
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> workers;
    std::vector<std::exception_ptr> errors(jobs);
    for (int w = 0; w < jobs; ++w)
      workers.emplace_back([&, w] {
        omp_set_num_threads(threads_per_job);
        try {
          for (std::size_t k = next++; k < count; k = next++) body(k);
        } catch (...) {
          errors[w] = std::current_exception();  // rethrown on the main thread once all have stopped
          next = count;
        }
      });
    for (auto& t : workers) t.join();
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
  };
  parallel_for(waters.size(), [&](std::size_t k) {
    if (options.stop && options.stop->load()) return;
    if (!mine(k)) return;  // another rank prepares it
    const auto path = sample_file(manifest, waters[k], options.out);
    const auto reuse = [&]() -> std::optional<PreparedSample> {  // the stored file closes before any rewrite
      const auto stored = whole(path);
      return stored ? load_sample(*stored, manifest, waters[k]) : std::nullopt;
    };
    if (auto cached = reuse()) {
      samples[k] = std::move(cached);
      std::lock_guard lock(summary_mutex);
      ++summary.samples_reused;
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
    if (const auto checkpoint = options.resume ? whole(checkpoint_path) : std::nullopt) {
      const store::File& file = *checkpoint;
      if (file.has_attribute("sample_identity") &&
          file.string_attribute("sample_identity") == sample_identity(manifest, waters[k])) {
        resume_from = read_preparation_checkpoint(file, manifest.material.grain_density);
        if (file.has_attribute("wall_time_s")) earlier_wall = file.double_attribute("wall_time_s");
        board.line(fmt::format("sample w = {:g}: resuming the {} from {}", waters[k],
                               resume_from->phase == 1 ? "deposition" : "consolidation", checkpoint_path.string()));
      } else {
        board.line(fmt::format("sample w = {:g}: the checkpoint {} was made for another sample; preparing afresh",
                               waters[k], checkpoint_path.string()));
      }
    }
    PreparationHooks hooks;
    hooks.progress = [&](const char* phase, double t, double measure) {
      if (Clock::now() - last < std::chrono::seconds(5)) return;
      last = Clock::now();
      board.line(fmt::format("sample w = {:g}: {} at {:.3f} s simulated ({} {:.4g})", waters[k], phase, t,
                             std::string(phase) == "consolidation" ? "phi" : "kinetic energy ratio", measure));
    };
    hooks.checkpoint_due = [&] {
      return std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= options.checkpoint_interval;
    };
    hooks.checkpoint = [&](const PreparationProgress& progress) {
      write_atomically(checkpoint_path, [&](store::File& file) {
        write_provenance(file, manifest, threads_per_job);
        file.attribute("sample_identity", sample_identity(manifest, waters[k]));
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
      std::lock_guard lock(summary_mutex);
      ++summary.interrupted;
      return;
    } catch (const SimulationFault& fault) {
      // Its cases are marked FAILED below; the other samples and cases go on.
      sample_failures[k] = fault.what();
      board.line(fmt::format("sample w = {:g}: FAILED: {}", waters[k], fault.what()));
      std::lock_guard lock(summary_mutex);
      ++summary.samples_failed;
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
    std::lock_guard lock(summary_mutex);
    ++summary.samples_prepared;
  });
  if (options.ranks > 1) {
    // Every rank waits for every sample, then loads those its cases need from the store.
    options.barrier();
    for (std::size_t k = 0; k < waters.size(); ++k) {
      if (samples[k] || options.prepare_only || !sample_failures[k].empty()) continue;
      bool needed = attribution && k == 0 && mine(0);
      for (std::size_t c = 0; c < cases.size() && !needed; ++c) needed = mine(c) && cases[c].water_content == waters[k];
      if (!needed) continue;
      const auto path = sample_file(manifest, waters[k], options.out);
      if (const auto stored = whole(path)) samples[k] = load_sample(*stored, manifest, waters[k]);
      if (!samples[k] &&
          !(options.stop && options.stop->load()))  // its preparation failed there: that rank's log says why
        sample_failures[k] =
            "the sample another rank was to prepare is missing (" + path.string() + "); see that rank's log";
    }
  }
  if (options.stop && options.stop->load()) {
    summary.interrupted = std::max<std::size_t>(summary.interrupted, 1);
    summary.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return summary;
  }
  if (options.prepare_only) {
    summary.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return summary;
  }
  if (manifest.kind == ManifestKind::stability || attribution) {
    if (mine(0) && !samples[0] && !sample_failures[0].empty()) {
      summary.failed = 1;
      summary.failures.push_back("sample: " + sample_failures[0]);
      return summary;
    }
  }
  if (manifest.kind == ManifestKind::stability) {
    if (!mine(0)) return summary;
    RunSummary map = run_stability(manifest, *samples[0], options, threads_per_job, start);
    map.samples_prepared = summary.samples_prepared;
    map.samples_reused = summary.samples_reused;
    map.samples_failed = summary.samples_failed;
    return map;
  }
  if (attribution && !mine(0)) return summary;
  if (attribution) {
    // The paper's attribution on the prepared (consolidated, dry) sample, for each water content.
    const PreparedSample& dry = *samples[0];
    SimulationSettings settings;
    settings.skin = manifest.preparation.skin_fraction * manifest.material.sizes.number_mean_diameter();
    std::vector<double> z, bonds, lambda, rupture, passes;
    for (const double w : manifest.water_contents) {
      Simulation sim(dry.particles, InteractionTable::uniform(manifest.preparation.material.grain_law), {}, settings);
      const double water = water_volume_for_content(w, sim.particles().total_mass(), manifest.material.liquid.density);
      const AttributionReport report = sim.wet(water, manifest.material.liquid, Redistribution::global);
      z.push_back(report.coordination);
      bonds.push_back(static_cast<double>(report.bonds));
      lambda.push_back(report.lambda);
      rupture.push_back(report.largest_rupture_gap);
      passes.push_back(static_cast<double>(report.passes));
      board.line(fmt::format("{}: w = {:g}: z = {:.3f} ({} bonds, {} pass(es))", manifest.experiment, w,
                             report.coordination, report.bonds, report.passes));
    }
    const auto target = options.out / manifest.experiment / "attribution.h5";
    write_atomically(target, [&](store::File& file) {
      write_provenance(file, manifest, omp_get_max_threads());
      file.attribute("grains", static_cast<std::int64_t>(dry.particles.size()));
      file.attribute("sample_solid_fraction", dry.solid_fraction);
      file.attribute("sample_file", sample_file(manifest, 0.0, options.out).string());
      file.write("water_content", manifest.water_contents, 1, "1");
      file.write("coordination", z, 1, "bonds per grain");
      file.write("bonds", bonds, 1, "1");
      file.write("lambda", lambda, 1, "1/m (V_b = lambda d_i d_j l_ij)");
      file.write("largest_rupture_gap", rupture, 1, "m");
      file.write("passes", passes, 1, "1");
    });
    board.line(fmt::format("{}: {} water contents -> {}", manifest.experiment, manifest.water_contents.size(),
                           target.string()));
    summary.cases = summary.ran = 1;
    summary.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return summary;
  }

  const std::string card_text = manifest.material.text;  // what stored cases are compared with
  parallel_for(cases.size(), [&](std::size_t k) {
    if (options.stop && options.stop->load()) return;  // interrupted: start nothing new
    if (!mine(k)) return;                              // another rank's case
    const ShearCase& c = cases[k];
    const auto target = case_file(manifest, c, options.out);
    // A stored case (or checkpoint) counts only if it was made from these very inputs: what of the
    // resolved manifest shapes a case (case_inputs: not its wording, checks or sweep lists), the
    // material card's text, and for a finished case its own stress and water content. One made from
    // others is run again, never reused.
    auto same_inputs = [&](const store::File& h5) {
      if (!h5.has_attribute("manifest_resolved") ||
          case_inputs(h5.string_attribute("manifest_resolved")) != manifest.case_inputs_yaml ||
          !h5.has_attribute("material_card") || h5.string_attribute("material_card") != card_text)
        return false;
      for (const auto& [key, value] :
           {std::pair{"confining_stress_Pa", c.confining_stress}, std::pair{"water_content", c.water_content}})
        if (h5.has_attribute(key) && h5.double_attribute(key) != value) return false;
      return true;
    };
    if (const auto stored = whole(target)) {
      if (same_inputs(*stored)) {
        std::lock_guard lock(summary_mutex);
        ++summary.reused;
        board.line(fmt::format("[{}/{}] {}: finished earlier, kept {}", k + 1, cases.size(), c.id, target.string()));
        return;
      }
      board.line(
          fmt::format("[{}/{}] {}: {} was made from other inputs (manifest or card changed since); running it again",
                      k + 1, cases.size(), c.id, target.string()));
    }
    const std::size_t w =
        static_cast<std::size_t>(std::find(waters.begin(), waters.end(), c.water_content) - waters.begin());
    if (!samples[w]) {  // its sample could not be prepared (on this rank or another)
      const std::string why = sample_failures[w].empty() ? "its sample is missing"
                                                         : "its sample could not be prepared: " + sample_failures[w];
      board.line(fmt::format("[{}/{}] {}: FAILED: {}", k + 1, cases.size(), c.id, why));
      std::lock_guard lock(summary_mutex);
      ++summary.failed;
      summary.failures.push_back(c.id + ": " + why);
      return;
    }
    const PreparedSample& sample = *samples[w];
    ShearSpec spec = manifest.shear;
    spec.confining_stress = c.confining_stress;
    spec.method = c.method;
    spec.bond_removal_fraction = c.bond_removal_fraction;
    store::SeriesColumns series;
    std::vector<store::Snapshot> snapshots;
    const auto checkpoint_path = checkpoint_file(target);
    std::optional<ShearProgress> resume_from;
    // The case's cost over all its segments: each earlier one up to its last checkpoint (the work kept).
    double earlier_wall = 0.0;
    std::optional<store::File> checkpoint = options.resume ? whole(checkpoint_path) : std::nullopt;
    if (checkpoint && !same_inputs(*checkpoint)) {
      board.line(fmt::format("[{}/{}] {}: the checkpoint {} was made from other inputs; starting the case afresh",
                             k + 1, cases.size(), c.id, checkpoint_path.string()));
      checkpoint.reset();
      std::filesystem::remove(checkpoint_path);
    }
    if (checkpoint) {
      const store::File& file = *checkpoint;
      ShearProgress progress;
      progress.simulation = store::read_state(file.open_group("state"), manifest.material.grain_density);
      store::read_shear_loop(file, progress);
      progress.summary = store::read_shear_summary(file);
      series.read(file.open_group(store::series_group));
      // The lid-load check's window is the series' last records (the checkpoint holds every record so far).
      const std::size_t window = std::min(series.lid_stress.size(), spec.lid_check_records);
      progress.recent_lid_stress.assign(series.lid_stress.end() - static_cast<std::ptrdiff_t>(window),
                                        series.lid_stress.end());
      snapshots = store::read_snapshots(file);
      resume_from = std::move(progress);
      if (file.has_attribute("wall_time_s")) earlier_wall = file.double_attribute("wall_time_s");
      board.line(fmt::format("[{}/{}] {}: resuming from {} ({} records so far)", k + 1, cases.size(), c.id,
                             checkpoint_path.string(), series.time.size()));
    }
    checkpoint.reset();  // read: closed before the case writes its next checkpoint over it
    const auto t0 = Clock::now();
    auto last = t0;
    auto last_checkpoint = t0;
    double resumed_at_distance = -1.0;  // the shear distance this segment started from, for its ETA
    ShearHooks hooks;
    hooks.record = [&](const ShearRecord& r) { series.add(r); };
    hooks.checkpoint_due = [&] {
      return std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= options.checkpoint_interval;
    };
    hooks.checkpoint = [&](const ShearProgress& progress) {
      write_atomically(checkpoint_path, [&](store::File& file) {
        write_provenance(file, manifest, threads_per_job);
        file.attribute("wall_time_s", earlier_wall + std::chrono::duration<double>(Clock::now() - t0).count());
        store::write_state(file.create_group("state"), progress.simulation);
        store::write_shear_loop(file, progress);
        store::write_shear_summary(file, progress.summary);
        series.write(file.create_group(store::series_group));
        store::write_snapshots(file, snapshots);
      });
      last_checkpoint = Clock::now();
    };
    if (options.stop) hooks.stop_requested = [&] { return options.stop->load(); };
    hooks.progress = [&](double distance, double tau) {
      if (resumed_at_distance < 0.0) resumed_at_distance = distance;
      if (Clock::now() - last < std::chrono::seconds(5)) return;
      last = Clock::now();
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      const double done = distance - resumed_at_distance;  // in this segment
      const double eta = done > 0 ? elapsed * (spec.distance - distance) / done : 0.0;
      board.line(fmt::format("[{}/{}] {}: shear {:.2f} of {:.2f} mm, tau {:.1f} Pa, ETA {:.0f} s", k + 1, cases.size(),
                             c.id, distance * 1e3, spec.distance * 1e3, tau, eta));
    };
    hooks.snapshot = [&](const Simulation& sim, double distance) {
      store::Snapshot snap;
      snap.shear_distance = distance;
      const auto& p = sim.particles();
      for (std::size_t i = 0; i < p.size(); ++i) {
        snap.position.insert(snap.position.end(), {p.position[i].x(), p.position[i].y(), p.position[i].z()});
        snap.velocity.insert(snap.velocity.end(), {p.velocity[i].x(), p.velocity[i].y(), p.velocity[i].z()});
        snap.radius.push_back(p.radius[i]);
      }
      const auto& list = sim.neighbors();
      const LiquidBridges* bonds = sim.liquid();
      for (std::size_t q = 0; q < list.pair_count(); ++q) {
        const Index i = list.owner[q], j = list.partner[q];
        const double gap = list.frame().wrap(p.position[j] - p.position[i]).norm() - p.radius[i] - p.radius[j];
        const double volume = bonds ? bonds->volume[q] : 0.0;
        if (gap >= 0.0 && volume <= 0.0) continue;  // neither touching nor bonded
        snap.pairs.insert(snap.pairs.end(), {i, j});
        snap.pair_bond_volume.push_back(volume);
        snap.pair_gap.push_back(gap);
        snap.pair_normal_force.push_back(sim.pair_normal_force()[q]);
        const Vec3 f = sim.pair_force(q);
        snap.pair_force_on_first.insert(snap.pair_force_on_first.end(), {f.x(), f.y(), f.z()});
      }
      snapshots.push_back(std::move(snap));
    };
    try {
      const ShearSummary result =
          run_shear(sample, manifest.preparation, spec, hooks, resume_from ? &*resume_from : nullptr);
      const double wall = earlier_wall + std::chrono::duration<double>(Clock::now() - t0).count();
      write_atomically(target, [&](store::File& file) {
        write_provenance(file, manifest, threads_per_job);
        file.attribute("case", c.id);
        file.attribute("confining_stress_Pa", c.confining_stress);
        file.attribute("water_content", c.water_content);
        file.attribute("shear_velocity_m_per_s", spec.velocity);
        file.attribute("shear_time_step_s", spec.time_step);
        file.attribute("redistribution_method",
                       static_cast<std::int64_t>(spec.method == Redistribution::global ? 1 : 2));
        file.attribute("inertial_number", result.inertial_number);
        file.attribute("bonds_removed", static_cast<std::int64_t>(result.bonds_removed));
        file.attribute("bond_removal_fraction", spec.bond_removal_fraction);
        file.attribute("rest_sigma_Pa", result.rest_sigma);
        file.attribute("rest_plane_stress_Pa", result.rest_plane_stress);
        file.attribute("rest_lid_stress_Pa", result.rest_lid_stress);
        file.attribute("rest_ring_stress_Pa", result.rest_ring_stress);
        file.attribute("relaxation_time_s", result.relaxation_time);
        file.attribute("came_to_rest", static_cast<std::int64_t>(result.came_to_rest));
        file.attribute("grains", static_cast<std::int64_t>(sample.particles.size()));
        file.attribute("sample_solid_fraction", sample.solid_fraction);
        file.attribute("sample_wet_coordination", sample.coordination);
        file.attribute("sample_file", sample_file(manifest, c.water_content, options.out).string());
        file.attribute("steps", static_cast<std::int64_t>(result.steps));
        file.attribute("wall_time_s", wall);
        file.attribute("earlier_wall_time_s", earlier_wall);  // the part of it before a resume
        file.attribute("mean_diameter_m", manifest.material.sizes.volume_mean_diameter());
        // The cell, for renders and readers that do not parse the manifest.
        file.attribute("cell_diameter_m", manifest.preparation.geometry.diameter);
        file.attribute("cell_lower_height_m", manifest.preparation.geometry.lower_height);
        file.attribute("cell_upper_ring_height_m", manifest.preparation.geometry.upper_ring_height);
        file.attribute("resumed", static_cast<std::int64_t>(resume_from.has_value()));
        series.write(file.create_group(store::series_group));
        store::write_snapshots(file, snapshots);
      });
      std::filesystem::remove(checkpoint_path);
      std::lock_guard lock(summary_mutex);
      ++summary.ran;
      if (resume_from) ++summary.resumed;
      // The experiment's ETA: the cases left, at the mean wall time of those run here, over the jobs.
      case_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      const std::size_t finished = summary.ran + summary.reused + summary.failed + summary.interrupted;
      const std::size_t left = cases.size() - std::min(cases.size(), finished);
      const double parallel = double(std::max<std::size_t>(1, std::min<std::size_t>(left, std::size_t(options.jobs))));
      board.line(fmt::format(
          "[{}/{}] {}: done in {:.0f} s ({} steps, I = {:.2g}) -> {}; {}: {} of {} cases done{}", k + 1, cases.size(),
          c.id, wall, result.steps, result.inertial_number, target.string(), manifest.experiment, finished,
          cases.size(),
          left > 0 ? fmt::format(", about {:.0f} s left", case_seconds / double(summary.ran) * double(left) / parallel)
                   : std::string()));
    } catch (const ShearInterrupted& stop) {
      board.line(fmt::format("[{}/{}] {}: {}; checkpoint {}", k + 1, cases.size(), c.id, stop.what(),
                             checkpoint_path.string()));
      std::lock_guard lock(summary_mutex);
      ++summary.interrupted;
    } catch (const SimulationFault& fault) {
      board.line(fmt::format("[{}/{}] {}: FAILED: {}", k + 1, cases.size(), c.id, fault.what()));
      std::lock_guard lock(summary_mutex);
      ++summary.failed;
      summary.failures.push_back(c.id + ": " + fault.what());
    }
  });
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace pendular
