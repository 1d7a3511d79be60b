// Kind speed-accuracy (the workbench's study): each distinct scene of the study's knobs run as a
// shear manifest of its own, then an index of which scene stands for which knob value.
#include <omp.h>

#include <fmt/core.h>

#include <exception>
#include <thread>
#include <vector>

#include "experiments/kinds/kinds.hpp"
#include "experiments/run_context.hpp"
#include "store/experiment_layouts.hpp"

namespace pendular {

// The speed/accuracy study: each distinct scene run as a shear manifest of its own under
// <study>/<slug>/ (so finished scenes are kept, stale ones rerun, interrupted ones resumed like any
// case), then an index of which scene stands for which knob value.
namespace {
std::string split_last(const std::string& dotted) { return dotted.substr(dotted.rfind('.') + 1); }

}  // namespace

RunSummary run_speed_accuracy_experiment(const Manifest& m, const RunOptions& options) {
  const auto start = run::Clock::now();
  const std::vector<StudySetting> settings = expand_study(m);
  // Scenes are independent shears: with the run's shared slots (reproduce) they run side by side,
  // so the study is not a chain of scenes each ending on one busy core; otherwise one at a time.
  std::vector<RunSummary> scene_summaries(settings.size());
  std::vector<std::exception_ptr> errors(settings.size());
  const auto run_scene = [&](std::size_t k) {
    const StudySetting& setting = settings[k];
    if (options.stop && options.stop->load()) {
      scene_summaries[k].interrupted = 1;
      return;
    }
    const std::string what = setting.slug == "base" ? "the base scene"
                             : setting.knobs.empty()
                                 ? "every knob at its chosen value (the quick profile's scene)"
                                 : m.study.knobs[setting.knobs.front()].key + " = " +
                                       m.study.knobs[setting.knobs.front()].values[setting.values.front()];
    if (options.rank == 0)
      fmt::print(stderr, "{}: scene {}/{} ({}): {}\n", m.experiment, k + 1, settings.size(), setting.slug, what);
    try {
      scene_summaries[k] = run_manifest(study_setting_manifest(m, setting), options);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  if (options.slots && (options.ranks <= 1 || options.owners)) {  // with a deal, no rank waits inside a scene
    std::vector<std::thread> scenes;
    for (std::size_t k = 0; k < settings.size(); ++k) scenes.emplace_back(run_scene, k);
    for (auto& scene : scenes) scene.join();
  } else {
    for (std::size_t k = 0; k < settings.size(); ++k) run_scene(k);
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  RunSummary total;
  for (std::size_t k = 0; k < settings.size(); ++k) {
    const RunSummary& s = scene_summaries[k];
    total.cases += s.cases;
    total.ran += s.ran;
    total.reused += s.reused;
    total.resumed += s.resumed;
    total.samples_prepared += s.samples_prepared;
    total.samples_reused += s.samples_reused;
    total.samples_failed += s.samples_failed;
    total.failed += s.failed;
    total.interrupted += s.interrupted;
    for (const auto& f : s.failures) total.failures.push_back(settings[k].slug + "/" + f);
  }
  if (options.rank == 0 && !options.prepare_only && total.interrupted == 0) {
    const auto target = options.out / m.experiment / store::study_index_file;
    run::write_atomically(target, [&](store::File& file) {
      run::write_provenance(file, m, omp_get_max_threads());
      file.attribute("scenes", static_cast<std::int64_t>(settings.size()));
      std::vector<store::StudyEntry> entries;
      for (const StudySetting& setting : settings)
        for (std::size_t p = 0; p < setting.knobs.size(); ++p) {
          const StudyKnob& knob = m.study.knobs[setting.knobs[p]];
          const std::size_t v = setting.values[p];
          entries.push_back({setting.knobs[p], v, knob.name, knob.key, knob.values[v], setting.slug, v == 0,
                             !knob.chosen.empty() && knob.values[v] == knob.chosen});
        }
      // The chosen combination as one more knob, with the base scene as its reference.
      for (const StudySetting& setting : settings) {
        if (!setting.combined) continue;
        std::string values;
        for (const auto& knob : m.study.knobs)
          if (!knob.chosen.empty()) values += (values.empty() ? "" : ", ") + split_last(knob.key) + " " + knob.chosen;
        for (const bool reference : {true, false})
          entries.push_back({m.study.knobs.size(), reference ? 0u : 1u, "chosen combination", "(every chosen value)",
                             reference ? std::string("the base scene") : values,
                             reference ? std::string("base") : setting.slug, reference, !reference});
      }
      store::write_study_entries(file, entries);
    });
    fmt::print(stderr, "{}: {} scenes, index -> {}\n", m.experiment, settings.size(), target.string());
  }
  total.wall_seconds = run::seconds_since(start);
  return total;
}

}  // namespace pendular
