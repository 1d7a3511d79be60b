// Kind speed-accuracy (the workbench's study): each distinct scene of the study's knobs run as a
// shear manifest of its own, then an index of which scene stands for which knob value.
#include <omp.h>

#include <fmt/core.h>

#include "experiments/kinds/kinds.hpp"
#include "experiments/run_context.hpp"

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
    run::write_atomically(target, [&](store::File& file) {
      run::write_provenance(file, m, omp_get_max_threads());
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
  total.wall_seconds = run::seconds_since(start);
  return total;
}

}  // namespace pendular
