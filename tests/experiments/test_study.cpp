#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "config/config.hpp"
#include "config/manifest.hpp"
#include "validation/speed_accuracy.hpp"

using namespace pendular;

namespace {
const std::filesystem::path root(PENDULAR_SOURCE_DIR);
// The study's mechanics are tested on the full quick-cell study (seven knobs, every kind of value);
// experiments/speed-accuracy.yaml is the reproduction's own, whose choices the manifests must follow.
const std::filesystem::path study_file = root / "tests/bench/speed-accuracy-quick-cell.yaml";
const std::filesystem::path reproduction_study = root / "experiments/speed-accuracy.yaml";

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The study's text as it reads from a temporary experiments/ directory (one level below the card's).
std::string study_text() {
  std::string text = read(study_file);
  const std::string card = "../../materials/";
  REQUIRE(text.find(card) != std::string::npos);
  text.replace(text.find(card), card.size(), "../materials/");
  return text;
}

// A temporary experiments/ directory with the card at the manifests' relative path.
std::filesystem::path experiments_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / name / "experiments";
  std::filesystem::create_directories(dir);
  std::filesystem::create_directories(dir.parent_path() / "materials" / "cards");
  std::filesystem::copy_file(root / "materials/cards/simulation-mix.yaml",
                             dir.parent_path() / "materials/cards/simulation-mix.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  return dir;
}

// The study manifest with one piece of text replaced, written beside the real one's card path.
std::string study_error(const std::string& from, const std::string& to) {
  std::string text = study_text();
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), to);
  const auto dir = experiments_dir("pendular-study");
  std::ofstream(dir / "speed-accuracy.yaml") << text;
  try {
    load_manifest(dir / "speed-accuracy.yaml", "paper");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// What each knob the study knows of sets in a loaded manifest.
const std::map<std::string, std::function<double(const Manifest&)>>& knob_fields() {
  static const std::map<std::string, std::function<double(const Manifest&)>> fields{
      {"shear.time_step", [](const Manifest& m) { return m.shear.time_step; }},
      {"preparation.time_step", [](const Manifest& m) { return m.preparation.time_step; }},
      {"shear.velocity", [](const Manifest& m) { return m.shear.velocity; }},
      {"shear.distance", [](const Manifest& m) { return m.shear.distance; }},
      {"contact.normal_stiffness", [](const Manifest& m) { return m.preparation.material.grain_law.normal_stiffness; }},
      {"geometry.diameter", [](const Manifest& m) { return m.preparation.geometry.diameter; }},
      {"preparation.skin", [](const Manifest& m) { return m.preparation.skin_fraction; }},
      {"record.interval", [](const Manifest& m) { return m.shear.record_interval; }},
  };
  return fields;
}
}  // namespace

TEST_CASE("the speed/accuracy study expands to one scene per distinct knob value", "[lab][study]") {
  const Manifest study = load_manifest(study_file, "paper");
  REQUIRE(study.kind == ManifestKind::speed_accuracy);
  REQUIRE(study.study.knobs.size() == 7);
  const auto settings = expand_study(study);
  // Every value of every knob once, the base's own values folded into one base scene.
  std::size_t values = 0, at_base = 0;
  const Manifest base = study_setting_manifest(study, settings.front());
  for (const auto& k : study.study.knobs) {
    values += k.values.size();
    for (std::size_t v = 0; v < k.values.size(); ++v) {
      StudySetting one{"probe", {static_cast<std::size_t>(&k - &study.study.knobs[0])}, {v}};
      const Manifest m = study_setting_manifest(study, one);
      if (knob_fields().at(k.key)(m) == knob_fields().at(k.key)(base)) ++at_base;
    }
  }
  CHECK(at_base == study.study.knobs.size());  // each knob lists the base's value exactly once
  const bool combined_alone = settings.back().combined && settings.back().knobs.empty();  // the chosen values together
  CHECK(settings.size() == 1 + values - at_base + (combined_alone ? 1 : 0));
  CHECK(settings.front().slug == "base");
  CHECK(settings.front().knobs.size() == study.study.knobs.size());
  CHECK(base.kind == ManifestKind::shear);
  CHECK(base.experiment == "speed-accuracy-quick-cell/base");
  CHECK(base.water_contents == std::vector<double>{0.0, 0.01});

  // A scene changes its knob and only it; the stiffness carries its time steps along.
  for (const auto& s : settings) {
    if (s.slug == "time_step-0.5us") {
      const Manifest m = study_setting_manifest(study, s);
      CHECK(m.shear.time_step == Approx(0.5e-6));
      CHECK(m.preparation.time_step == base.preparation.time_step);
      CHECK(m.shear.velocity == base.shear.velocity);
    }
    if (s.slug == "normal_stiffness-4000N_m") {
      const Manifest m = study_setting_manifest(study, s);
      CHECK(m.preparation.material.grain_law.normal_stiffness == Approx(4000));
      // dt keeps its fraction of the guide, dt_c ~ 1 / sqrt(k_n): 2 us at 1000 N/m is 1 us at 4000.
      CHECK(m.shear.time_step == Approx(1e-6));
      CHECK(m.preparation.time_step == Approx(1e-6));
      CHECK(m.shear.time_step / m.time_step_guide == Approx(base.shear.time_step / base.time_step_guide).epsilon(1e-3));
    }
  }
  // Scene manifests differ in their resolved text, which is what stored cases are compared with.
  CHECK(study_setting_manifest(study, settings[1]).resolved_yaml != base.resolved_yaml);
}

TEST_CASE("the chosen values together are one more scene, unless they are one of the others", "[lab][study]") {
  // The study with only its time step chosen off the base (8 us), then its shear distance too.
  std::string text = study_text();
  auto replace = [&](const std::string& from, const std::string& to) {
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
  };
  replace("values: [0.5 us, 1 us, 2 us, 4 us, 8 us], chosen: 4 us}",
          "values: [0.5 us, 1 us, 2 us, 4 us, 8 us], chosen: 8 us}");
  replace("values: [0.005 mm, 0.02 mm, 0.1 mm, 0.4 mm], chosen: 0.1 mm}",
          "values: [0.005 mm, 0.02 mm, 0.1 mm, 0.4 mm], chosen: 0.02 mm}");
  replace("values: [46 mm, 30 mm, 20 mm, 14 mm], chosen: 20 mm}", "values: [46 mm, 30 mm, 20 mm, 14 mm]}");
  const auto dir = experiments_dir("pendular-study-chosen");
  std::ofstream(dir / "one.yaml") << text;
  const Manifest one = load_manifest(dir / "one.yaml", "paper");
  const auto one_settings = expand_study(one);
  // One chosen value off the base: that value's own scene stands for the combination.
  std::size_t flagged = 0;
  for (const auto& s : one_settings) flagged += s.combined;
  CHECK(flagged == 1);
  for (const auto& s : one_settings)
    if (s.combined) CHECK(s.slug == "time_step-8us");
  replace("values: [8 mm, 6 mm, 4 mm, 3 mm, 2 mm], chosen: 4 mm}",
          "values: [8 mm, 6 mm, 4 mm, 3 mm, 2 mm], chosen: 3 mm}");
  std::ofstream(dir / "two.yaml") << text;
  const Manifest two = load_manifest(dir / "two.yaml", "paper");
  const auto two_settings = expand_study(two);
  REQUIRE(two_settings.back().combined);
  CHECK(two_settings.back().slug == "chosen");
  CHECK(two_settings.size() == one_settings.size() + 1);
  const Manifest chosen = study_setting_manifest(two, two_settings.back());
  CHECK(chosen.shear.time_step == Approx(8e-6));
  CHECK(chosen.shear.distance == Approx(3e-3));
  CHECK(chosen.experiment == "speed-accuracy-quick-cell/chosen");
}

TEST_CASE("a bad study names the knob at fault", "[lab][study]") {
  const std::string typo = study_error("key: shear.velocity", "key: shear.velocty");
  CHECK_THAT(typo, Catch::Contains("study.knobs") && Catch::Contains("velocty"));
  const std::string too_large =
      study_error("values: [0.5 us, 1 us, 2 us, 4 us, 8 us]", "values: [0.5 us, 4 us, 20 us]");
  CHECK_THAT(too_large, Catch::Contains("shear.time_step = 20 us") && Catch::Contains("stability guide"));
  const std::string no_section = study_error("key: shear.velocity", "key: shearing.velocity");
  CHECK_THAT(no_section, Catch::Contains("no such section"));
  const std::string with_count =
      study_error("shear.time_step: [1 us, 1.414 us, 2 us, 2.828 us, 4 us]", "shear.time_step: [1 us]");
  CHECK_THAT(with_count, Catch::Contains("one value per value of the knob"));
  const std::string chosen = study_error("chosen: 20 mm}", "chosen: 25 mm}");
  CHECK_THAT(chosen, Catch::Contains("chosen") && Catch::Contains("one of the knob's values"));
  const std::string sweep = study_error("key: shear.velocity", "key: sweep.confining_stress");
  CHECK_THAT(sweep, Catch::Contains("not the study, its sweep"));
}

TEST_CASE("every manifest uses, at each profile, the values that profile's study chose", "[lab][study]") {
  std::size_t manifests = 0, chosen_knobs = 0;
  for (const std::string profile : {"quick", "paper"}) {
    const Manifest study = load_manifest(reproduction_study, profile);
    const Manifest base = study_setting_manifest(study, expand_study(study).front());
    for (const auto& entry : std::filesystem::directory_iterator(root / "experiments")) {
      if (entry.path().extension() != ".yaml") continue;
      const Manifest m = load_manifest(entry.path(), profile);
      // A bond attribution prepares the samples the shears share: only the sample's knobs bind it.
      const bool preparation_only = m.kind == ManifestKind::bond_attribution;
      if (m.kind != ManifestKind::shear && !preparation_only) continue;
      ++manifests;
      for (std::size_t k = 0; k < study.study.knobs.size(); ++k) {
        const StudyKnob& knob = study.study.knobs[k];
        const auto binds = [&](const std::string& key) {
          return !preparation_only || key.rfind("preparation.", 0) == 0 || key.rfind("geometry.", 0) == 0;
        };
        if (knob.chosen.empty()) {  // measured, not chosen: the manifests keep the study's base value
          if (!binds(knob.key)) continue;
          INFO(entry.path().filename().string()
               << " (" << profile << "): " << knob.key << " is not the study's to choose; it must keep the base's");
          CHECK(knob_fields().at(knob.key)(m) == Approx(knob_fields().at(knob.key)(base)).epsilon(1e-9));
          continue;
        }
        ++chosen_knobs;
        const std::size_t v = static_cast<std::size_t>(std::find(knob.values.begin(), knob.values.end(), knob.chosen) -
                                                       knob.values.begin());
        const Manifest chosen = study_setting_manifest(study, StudySetting{"probe", {k}, {v}});
        std::vector<std::string> keys{knob.key};
        for (const auto& [key, values] : knob.with) keys.push_back(key);  // what the chosen value carries along
        for (const std::string& key : keys) {
          if (!binds(key)) continue;
          INFO(entry.path().filename().string()
               << " (" << profile << "): " << key << " should be " << knob_fields().at(key)(chosen));
          if (key == "record.interval")  // finer records cost little and lose nothing (Fig. 9 needs its rise)
            CHECK(knob_fields().at(key)(m) <= knob_fields().at(key)(chosen) * (1 + 1e-9));
          else
            CHECK(knob_fields().at(key)(m) == Approx(knob_fields().at(key)(chosen)).epsilon(1e-9));
        }
      }
    }
  }
  CHECK(manifests >= 10);     // yield-loci, stress-strain, half-bonds, method-compare, bond-attribution, twice
  CHECK(chosen_knobs >= 35);  // quick chooses five knobs and paper two, for each of the five
}

TEST_CASE("the Pareto front keeps the points nothing beats on both cost and error", "[lab][study]") {
  // (cost, error): (1, 0.5) (2, 0.1) (3, 0.2) (4, 0) (2, 0.1) -> (3, 0.2) is beaten by (2, 0.1);
  // the two equal points both stay (neither is better in one).
  const auto front = pareto_front({1, 2, 3, 4, 2}, {0.5, 0.1, 0.2, 0.0, 0.1});
  CHECK(front == std::vector<bool>{true, true, false, true, true});
  CHECK(pareto_front({5}, {1}) == std::vector<bool>{true});
}

TEST_CASE("the friction-rate study of tests/bench loads", "[lab][study]") {
  const Manifest m = load_manifest(root / "tests/bench/friction-rate.yaml", "paper");
  CHECK(m.kind == ManifestKind::speed_accuracy);
  CHECK(m.preparation.material.grain_law.tangential == TangentialLaw::viscous);
  CHECK(m.preparation.material.grain_law.viscous_fraction == Approx(0.5));
  CHECK(expand_study(m).size() == 8);  // base (20 mm/s, 0.5) + 4 velocities + 3 fractions
}

TEST_CASE("the study reads its tolerances from the references", "[lab][study]") {
  const StudyTolerances t = study_tolerances(root / "validation/references.yaml");
  CHECK(t.cohesion == Approx(0.3));   // fig10.c_m
  CHECK(t.friction == Approx(0.08));  // fig10.mu
}
