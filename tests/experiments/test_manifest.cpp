#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "config/config.hpp"
#include "config/manifest.hpp"
#include "experiments/orchestrator.hpp"

using namespace pendular;

namespace {
const std::filesystem::path root(PENDULAR_SOURCE_DIR);

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Writes a variant of tests/lab/tiny-shear.yaml beside it (so the card's relative path holds).
std::string manifest_error(const std::string& name, const std::string& from, const std::string& to,
                           const std::string& profile = "quick") {
  std::string text = read(root / "tests/lab/tiny-shear.yaml");
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), to);
  const auto path = std::filesystem::temp_directory_path() / "pendular-manifests" / "tests" / "lab" / name;
  std::filesystem::create_directories(path.parent_path());
  std::filesystem::create_directories(path.parent_path().parent_path().parent_path() / "materials" / "cards");
  std::filesystem::copy_file(root / "materials/cards/simulation-mix.yaml",
                             path.parent_path().parent_path().parent_path() / "materials/cards/simulation-mix.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(path) << text;
  try {
    load_manifest(path, profile);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("the repository's manifests load under both profiles", "[experiments]") {
  for (const auto& entry : std::filesystem::directory_iterator(root / "experiments")) {
    if (entry.path().extension() != ".yaml") continue;
    for (const char* profile : {"quick", "paper"}) {
      CAPTURE(entry.path().string(), profile);
      const Manifest m = load_manifest(entry.path(), profile);
      if (m.kind == ManifestKind::shear) CHECK_FALSE(expand_cases(m).empty());
    }
  }
}

TEST_CASE("the benchmark manifests of tests/bench load", "[experiments]") {
  // Not run by the tests (they take minutes to hours), but a user running one must not meet a load error.
  std::size_t loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root / "tests/bench")) {
    if (entry.path().extension() != ".yaml") continue;
    CAPTURE(entry.path().string());
    const Manifest m = load_manifest(entry.path(), "paper");
    if (m.kind == ManifestKind::shear) CHECK_FALSE(expand_cases(m).empty());
    ++loaded;
  }
  CHECK(loaded >= 9);
}

TEST_CASE("the full-scale yield locus of tests/bench is the paper run at one water content", "[experiments]") {
  const Manifest locus = load_manifest(root / "tests/bench/paper-yield-locus.yaml", "paper");
  const Manifest full = load_manifest(root / "experiments/yield-loci.yaml", "paper");
  REQUIRE(expand_cases(locus).size() == 3);
  // The same sample file, and each case stored where the full run's case of that id is.
  CHECK(sample_file(locus, 0.01, "out") == sample_file(full, 0.01, "out"));
  for (const ShearCase& c : expand_cases(locus)) {
    CAPTURE(c.id);
    CHECK(c.water_content == 0.01);
    const auto cases = expand_cases(full);
    CHECK(std::any_of(cases.begin(), cases.end(), [&](const ShearCase& f) {
      return case_file(full, f, "out") == case_file(locus, c, "out") && f.confining_stress == c.confining_stress;
    }));
  }
  // And a case either runs serves the other: they differ only in wording, checks and sweep lists.
  CHECK(locus.case_inputs_yaml == full.case_inputs_yaml);
  CHECK(locus.resolved_yaml != full.resolved_yaml);
}

TEST_CASE("what shapes a case: not the wording, the checks or the swept lists, but every setting", "[experiments]") {
  const std::string base =
      "experiment: x\npaper: P\ndescription: D\nmaterial: a.yaml\nshear: {velocity: 20 mm/s}\n"
      "sweep: {confining_stress: [200 Pa], water_content: [0.01]}\nchecks: [fig10.c_m]\n";
  const std::string reworded =
      "experiment: x\npaper: Q\ndescription: E\nmaterial: ../b.yaml\nshear: {velocity: 20 mm/s}\n"
      "sweep: {confining_stress: [200 Pa, 400 Pa], water_content: [0.02]}\nchecks: []\n";
  CHECK(case_inputs(base) == case_inputs(reworded));
  CHECK(case_inputs(base) != case_inputs("experiment: x\nshear: {velocity: 10 mm/s}\n"));
  // A swept method or removal fraction shapes its cases even as a single value.
  const std::string method_two =
      "experiment: x\nshear: {velocity: 20 mm/s}\n"
      "sweep: {confining_stress: [200 Pa], water_content: [0.01], method: [2]}\n";
  CHECK(case_inputs(base) != case_inputs(method_two));
}

TEST_CASE("a profile overrides only what it names", "[experiments]") {
  const Manifest paper = load_manifest(root / "experiments/stress-strain.yaml", "paper");
  const Manifest quick = load_manifest(root / "experiments/stress-strain.yaml", "quick");
  CHECK(paper.preparation.geometry.diameter == Approx(46e-3));
  CHECK(quick.preparation.geometry.diameter == Approx(20e-3));
  CHECK(quick.shear.velocity == Approx(20e-3));  // the base's: quick names no velocity
  CHECK(paper.shear.velocity == Approx(40e-3));  // the paper profile names its own
  CHECK(expand_cases(paper).size() == 2);
  CHECK(expand_cases(paper)[1].id == "sigma-300Pa_w-0.01");
}

TEST_CASE("bad manifests give errors naming file, line, key and what was expected", "[experiments]") {
  CHECK_THAT(manifest_error("unknown.yaml", "paper: \"test\"", "paper: \"test\"\ncolour: red"),
             Catch::Contains("unknown.yaml:4: colour: unknown key"));
  CHECK_THAT(manifest_error("missing.yaml", "record: {interval: 0.05 mm, snapshots: [1 mm]}\n", ""),
             Catch::Contains("record: missing required key"));
  CHECK_THAT(manifest_error("unit.yaml", "velocity: 50 mm/s", "velocity: 50 mm"),
             Catch::Contains("shear.velocity: unknown unit 'mm' (expected m/s, mm/s)"));
  CHECK_THAT(manifest_error("stiffness.yaml", "normal_stiffness: 1000 N/m", "normal_stiffness: -1000 N/m"),
             Catch::Contains("contact.normal_stiffness: must be positive"));
  CHECK_THAT(
      manifest_error("water.yaml", "water_content: [0.01]", "water_content: [0.01, 0.08]"),
      Catch::Contains("sweep.water_content: every value must lie in the pendular range 0 <= w < 0.05, got 0.08"));
  CHECK_THAT(manifest_error("dt.yaml", "time_step: 2 us, max", "time_step: 50 us, max"),
             Catch::Contains("preparation.time_step: must be positive and at most the stability guide"));
  CHECK_THAT(manifest_error("card.yaml", "simulation-mix.yaml", "no-such-card.yaml"),
             Catch::Contains("material: no material card at"));
  CHECK_THAT(manifest_error("profile.yaml", "  quick: {}\n", "", "quick"),
             Catch::Contains("profiles.quick: no such profile"));
}

TEST_CASE("analysis manifests name the runs the report and the checks read", "[lab][manifest]") {
  const auto specs = load_analysis_manifests(root / "experiments");
  for (const char* row : {"coordination", "force-network", "fabric", "cohesion-model"}) {
    CAPTURE(row);
    REQUIRE(specs.count(row) == 1);
    CHECK(specs.at(row).of == "yield-loci");
  }
  // Fig. 13: the one simulated state the text names in full, Fig. 9's wet sample at 300 Pa.
  CHECK(specs.at("force-pdf").of == "stress-strain");
  CHECK(specs.at("force-pdf").water_content == 0.01);
  CHECK(specs.at("force-pdf").confining_stress == 300.0);
  CHECK(specs.at("fabric").water_content == 0.02);  // Fig. 14: "at the end of shearing for w = 0.02"
  CHECK(specs.at("force-network").slab_diameters == 2.0);
  CHECK(std::isnan(specs.at("cohesion-model").water_content));  // every run
  const Manifest m = load_manifest(root / "experiments/force-network.yaml", "quick");
  CHECK(m.kind == ManifestKind::analysis);
  CHECK(expand_cases(m).empty());
}

TEST_CASE("a shear time step above the guide loads only when forced, and the stability map sweeps factors of it",
          "[lab][manifest]") {
  const Manifest map = load_manifest(root / "experiments/stability.yaml", "quick");
  CHECK(map.kind == ManifestKind::stability);
  REQUIRE(map.stability.time_step_factors.size() >= 2);
  CHECK(map.stability.time_step_factors.front() == 0.1);
  CHECK(map.stability.time_step_factors.back() == 3.0);
  CHECK(map.methods.size() == 2);
  CHECK(map.time_step_guide > 0);
  // tiny-shear at 2x its guide: refused, then accepted with shear.force_time_step.
  std::string text = read(root / "tests/lab/tiny-shear.yaml");
  const std::string from = "time_step: 2 us, redistribution: 1";
  REQUIRE(text.find(from) != std::string::npos);
  const auto dir = std::filesystem::temp_directory_path() / "pendular-forced" / "tests" / "lab";
  std::filesystem::create_directories(dir);
  std::filesystem::create_directories(dir.parent_path().parent_path() / "materials" / "cards");
  std::filesystem::copy_file(root / "materials/cards/simulation-mix.yaml",
                             dir.parent_path().parent_path() / "materials" / "cards" / "simulation-mix.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  auto write = [&](const std::string& shear_keys) {
    std::string t = text;
    t.replace(t.find(from), from.size(), shear_keys);
    std::ofstream(dir / "forced.yaml") << t;
    return dir / "forced.yaml";
  };
  CHECK_THROWS_WITH(load_manifest(write("time_step: 16 us, redistribution: 1"), "quick"),
                    Catch::Contains("shear.time_step: must be positive and at most the stability guide"));
  const Manifest forced = load_manifest(write("time_step: 16 us, redistribution: 1, force_time_step: true"), "quick");
  CHECK(forced.shear.time_step == Approx(16e-6));
  CHECK(forced.shear.time_step > forced.time_step_guide);
}

TEST_CASE("shear.bond_candidates reads method 1's contact list as the contacts, and only for method 1",
          "[experiments]") {
  for (const char* reading : {"all-pairs", "contacts", "method-2"}) {
    CAPTURE(reading);
    const Manifest m = load_manifest(root / "tests/bench/bond-population" / (std::string(reading) + ".yaml"), "quick");
    const Redistribution expected = std::string(reading) == "contacts"   ? Redistribution::global_from_contacts
                                    : std::string(reading) == "method-2" ? Redistribution::local
                                                                         : Redistribution::global;
    CHECK(m.shear.method == expected);
    for (const ShearCase& c : expand_cases(m)) CHECK(c.method == expected);
  }
  CHECK_THAT(manifest_error("candidates.yaml", "redistribution: 1", "redistribution: 2, bond_candidates: contacts"),
             Catch::Contains("shear.bond_candidates: applies to redistribution method 1 only"));
  CHECK_THAT(manifest_error("candidates2.yaml", "redistribution: 1", "redistribution: 1, bond_candidates: gaps"),
             Catch::Contains("shear.bond_candidates"));
}

TEST_CASE("a manifest that names no profiles runs its own values under every profile", "[experiments]") {
  // A user's manifest as written (issue 38 item 4): no `profiles:` block, so quick, paper and test all
  // run exactly what it says; before, every profile but paper refused it.
  std::string text = read(root / "tests/lab/tiny-shear.yaml");
  const auto profiles = text.find("profiles:");
  REQUIRE(profiles != std::string::npos);
  text.resize(profiles);
  const auto dir = std::filesystem::temp_directory_path() / "pendular-manifests" / "tests" / "lab";
  std::filesystem::create_directories(dir);
  std::filesystem::create_directories(dir.parent_path().parent_path() / "materials" / "cards");
  std::filesystem::copy_file(root / "materials/cards/simulation-mix.yaml",
                             dir.parent_path().parent_path() / "materials/cards/simulation-mix.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto path = dir / "no-profiles.yaml";
  std::ofstream(path) << text;
  const Manifest paper = load_manifest(path, "paper");
  CHECK_FALSE(paper.defines_profiles);
  for (const char* profile : {"quick", "test"}) {
    CAPTURE(profile);
    const Manifest m = load_manifest(path, profile);
    CHECK_FALSE(m.defines_profiles);
    CHECK(m.case_inputs_yaml == paper.case_inputs_yaml);
    CHECK(m.shear.distance == paper.shear.distance);
  }
  CHECK(load_manifest(root / "tests/lab/tiny-shear.yaml", "quick").defines_profiles);
}
