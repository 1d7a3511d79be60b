#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <optional>

#include "experiments/orchestrator.hpp"
#include "store/hdf5_file.hpp"

using namespace pendular;

namespace {
const std::filesystem::path root(PENDULAR_SOURCE_DIR);

double mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  return std::accumulate(v.begin() + from, v.begin() + to, 0.0) / static_cast<double>(to - from);
}

// Runs tests/lab/tiny-shear.yaml (558 grains, 14 mm cell) with the given water content.
std::filesystem::path run_tiny(double water_content, const std::string& tag) {
  Manifest m = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  m.water_contents = {water_content};
  RunOptions options;
  options.out = std::filesystem::temp_directory_path() / ("pendular-tiny-" + tag);
  std::filesystem::remove_all(options.out);
  const RunSummary summary = run_manifest(m, options);
  REQUIRE(summary.ran == 1);
  REQUIRE(summary.failed == 0);
  return case_file(m, expand_cases(m)[0], options.out);
}

// Two preparations of one sample agree bit for bit: positions, liquid, bonds, phi and phase times.
void check_same_sample(const PreparedSample& a, const PreparedSample& b) {
  CHECK(a.particles.position == b.particles.position);
  CHECK(a.particles.free_liquid == b.particles.free_liquid);
  REQUIRE(a.bonds.size() == b.bonds.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.bonds.size(); ++k)
    differing += a.bonds[k].i != b.bonds[k].i || a.bonds[k].j != b.bonds[k].j || a.bonds[k].volume != b.bonds[k].volume;
  CHECK(differing == 0);
  CHECK(a.solid_fraction == b.solid_fraction);
  CHECK(a.attribution.bonds == b.attribution.bonds);
  CHECK(a.deposition_time == b.deposition_time);
  CHECK(a.consolidation_time == b.consolidation_time);
  CHECK(a.water_volume == b.water_volume);  // the sample file's water_volume_m3, to the last bit
  CHECK(a.coordination == b.coordination);
  CHECK(a.lid_height == b.lid_height);
}
}  // namespace

TEST_CASE("a tiny wet shear cell runs end to end and stores every dataset", "[lab]") {
  const auto path = run_tiny(0.01, "wet");
  REQUIRE(std::filesystem::exists(path));
  REQUIRE_FALSE(std::filesystem::exists(path.string() + ".partial"));
  const store::File file = store::File::open(path);
  CHECK(file.string_attribute("case") == "sigma-300Pa_w-0.01");
  CHECK_FALSE(file.string_attribute("manifest_resolved").empty());
  CHECK_FALSE(file.string_attribute("material_card").empty());
  CHECK_FALSE(file.string_attribute("pendular_git_revision").empty());
  const store::Group series = file.open_group("series");
  for (const char* name :
       {"time", "shear_distance", "tau", "sigma", "lid_height", "lid_stress", "plane_stress", "solid_fraction",
        "kinetic_energy", "z_contact_compressive", "z_contact_tensile", "z_gap", "gap_bond_fraction", "contact_stress"})
    CHECK(series.has(name));
  const auto tau = series.read_doubles("tau");
  const auto distance = series.read_doubles("shear_distance");
  const auto lid = series.read_doubles("lid_stress");
  REQUIRE(tau.size() == distance.size());
  REQUIRE(tau.size() > 20);
  CHECK(distance.back() == Approx(1.5e-3).margin(1e-5));
  CHECK(mean(tau, tau.size() / 2, tau.size()) > 0.0);  // the sample resists the shear
  // The Newtonian lid holds the confining stress on average over the run (2 %, the bound).
  CHECK(mean(lid, 0, lid.size()) == Approx(300.0).epsilon(0.02));
  CHECK(series.read_doubles("z_gap").front() > 0.0);  // wet: bonds across gaps exist
  const store::Group snapshots = file.open_group("snapshots");
  CHECK(snapshots.has("000"));
  const store::Group snap = snapshots.open_group("000");
  CHECK(snap.read_doubles("radius").size() == 558);
  CHECK(snap.read_integers("pairs", 2).size() == 2 * snap.read_doubles("pair_normal_force").size());
}

TEST_CASE("a preparation continued from a checkpoint of either phase gives the same sample bit for bit",
          "[lab][resume]") {
  Manifest m = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  PreparationSpec spec = m.preparation;
  spec.water_content = 0.01;
  const PreparedSample straight = prepare_sample(spec);
  // Keep a checkpoint at every check of both phases, then continue from one of each.
  std::vector<PreparationProgress> kept;
  PreparationHooks hooks;
  hooks.checkpoint_due = [] { return true; };
  hooks.checkpoint = [&](const PreparationProgress& p) { kept.push_back(p); };
  const PreparedSample with_checkpoints = prepare_sample(spec, hooks);
  CHECK(with_checkpoints.particles.position == straight.particles.position);  // checkpoints change nothing
  const auto deposition = std::find_if(kept.begin(), kept.end(), [](const auto& p) { return p.phase == 1; });
  const auto consolidation = std::find_if(kept.rbegin(), kept.rend(), [](const auto& p) { return p.phase == 2; });
  REQUIRE(deposition != kept.end());
  REQUIRE(consolidation != kept.rend());
  for (const PreparationProgress* from : {&*deposition, &*consolidation}) {
    INFO("resumed from phase " << from->phase << " at t = " << from->simulation.time << " s");
    const PreparedSample resumed = prepare_sample(spec, PreparationHooks{}, from);
    check_same_sample(resumed, straight);
  }
  // A stop request checkpoints first, then stops.
  std::size_t checks = 0;
  PreparationHooks stopping;
  stopping.checkpoint = [&](const PreparationProgress&) { ++checks; };
  stopping.stop_requested = [] { return true; };
  CHECK_THROWS_AS(prepare_sample(spec, stopping), PreparationInterrupted);
  CHECK(checks == 1);
}

TEST_CASE("a tiny dry cell at rest: the plane carries N / S plus the weight above", "[lab]") {
  const auto path = run_tiny(0.0, "dry");
  const store::File file = store::File::open(path);
  // Averaged over the last 1 ms window under the case's load, before the ring moves: the stress the
  // floor and the lower ring measure through the plane plus what the upper ring's friction holds up
  // (static friction can hold a share of the load, Janssen's effect) equals what the lid pushes with
  // plus the weight above, W_above / S = sigma - N / S, plus the rate of change of the grains' upward
  // momentum (the plane's load is read from the floor and the lower ring): Newton's law for the grains,
  // to 1e-4 (measured 2e-5: forces summed at every step, momenta at the window's ends; without the
  // momentum term the sum scattered by 0.3 % over preparation seeds, the settling of each packing:
  // tests/bench/rest_balance_seeds.sh).
  const double sigma = file.double_attribute("rest_sigma_Pa");
  const double ring = file.double_attribute("rest_ring_stress_Pa");
  const double lid = file.double_attribute("rest_lid_stress_Pa");
  const double settling = file.double_attribute("rest_momentum_rate_stress_Pa");
  CHECK(file.double_attribute("rest_plane_stress_Pa") + ring == Approx(lid + (sigma - 300.0) + settling).epsilon(1e-4));
  CHECK(ring >= 0.0);  // friction on the ring holds the grains up, never pulls them down at rest
  CHECK(file.double_attribute("rest_lid_stress_Pa") == Approx(300.0).epsilon(0.02));
}

TEST_CASE("the capillary-law manifest tabulates Fig. 8 with rupture distances and kappa", "[lab]") {
  const Manifest m = load_manifest(root / "experiments/capillary-law.yaml", "quick");
  RunOptions options;
  options.out = std::filesystem::temp_directory_path() / "pendular-capillary-law";
  std::filesystem::remove_all(options.out);
  run_manifest(m, options);
  const store::File file = store::File::open(options.out / "capillary-law" / "curves.h5");
  const auto volume = file.read_doubles("volume");
  const auto rupture = file.read_doubles("rupture_gap");
  const auto kappa = file.read_doubles("kappa");
  const auto gap = file.read_doubles("gap");
  const auto force = file.read_doubles("force", gap.size());  // a row per volume, a column per gap
  REQUIRE(volume.size() == 5);
  REQUIRE(force.size() == volume.size() * gap.size());
  for (std::size_t v = 0; v < volume.size(); ++v) {
    CHECK(rupture[v] == Approx(std::cbrt(volume[v])));  // theta = 0: delta_max = V_b^(1/3)
    CHECK(kappa[v] == Approx(0.40).epsilon(0.032));     // Eq. kappa (see test_capillary_law)
    for (std::size_t k = 1; k < gap.size(); ++k) {
      const double before = force[v * gap.size() + k - 1], now = force[v * gap.size() + k];
      if (gap[k] <= rupture[v])
        CHECK(now >= before);  // attraction weakens with the gap
      else
        CHECK(now == 0.0);  // and vanishes beyond rupture
    }
  }
}

TEST_CASE("a lid that no longer carries the confining stress stops the case with the step and the cause",
          "[lab][faults]") {
  // Provoked by a margin tighter than the lid's own fluctuations (about 1 % over 10 records): the
  // check must fire, name the stresses and mark the case failed without a result file.
  Manifest m = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  m.shear.lid_stress_margin = 1e-6;
  RunOptions options;
  options.out = std::filesystem::temp_directory_path() / "pendular-tiny-lid-fault";
  std::filesystem::remove_all(options.out);
  const RunSummary summary = run_manifest(m, options);
  REQUIRE(summary.failed == 1);
  REQUIRE(summary.failures.size() == 1);
  CHECK_THAT(summary.failures[0], Catch::Contains("the lid lost the confining stress"));
  CHECK_THAT(summary.failures[0], Catch::Contains("under a load of 300 Pa"));
  CHECK_THAT(summary.failures[0], Catch::Contains("step "));
  CHECK_FALSE(std::filesystem::exists(case_file(m, expand_cases(m)[0], options.out)));
}

TEST_CASE("grains placed above the rings fall into the cell, and a ring shorter than the deposited bed is refused",
          "[lab]") {
  // The paper's cell places 43 mm of loose grains (solid fraction 0.35) under 40 mm of rings; here
  // the same in small: 9 mm of sample is placed 15.4 mm high, and the rings end at 12 mm.
  Manifest m = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  PreparationSpec spec = m.preparation;
  spec.geometry.upper_ring_height = 7e-3;
  const PreparedSample sample = prepare_sample(spec);
  double top = 0.0;
  for (std::size_t i = 0; i < sample.particles.size(); ++i)
    top = std::max(top, sample.particles.position[i].z() + sample.particles.radius[i]);
  CHECK(top < 12e-3);
  CHECK(sample.solid_fraction > 0.55);
  // Rings ending at 9.01 mm cannot hold the 10.6 mm of deposited grains: a clear error, not a fault.
  spec.geometry.upper_ring_height = 4.01e-3;
  CHECK_THROWS_WITH(prepare_sample(spec), Catch::Contains("geometry.upper_ring_height"));
}

TEST_CASE("one deposition serves every water content: the sample is the one depositing again gives", "[lab]") {
  Manifest m = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  PreparationSpec spec = m.preparation;
  spec.water_content = 0.01;
  const PreparedSample straight = prepare_sample(spec);
  // The dry sample's deposition, handed to the wet one.
  std::optional<DepositedBed> bed;
  PreparationHooks keep;
  keep.deposited = [&](const DepositedBed& b) { bed = b; };
  PreparationSpec dry = spec;
  dry.water_content = 0.0;
  prepare_sample(dry, keep);
  REQUIRE(bed);
  CHECK(bed->deposition_time == straight.deposition_time);
  const PreparedSample shared = prepare_sample(spec, PreparationHooks{}, nullptr, &*bed);
  check_same_sample(shared, straight);
}

TEST_CASE("a resumed shear keeps the lid-load check's window: it stops at the step the uninterrupted run stops",
          "[lab][faults][checkpoint]") {
  // A margin tighter than the lid's fluctuations makes the check fire as soon as its window is full
  // (10 records); a checkpoint after 5 records must carry those 5, or the resumed run would fire 5
  // records late. Dry, so that the preparation is quick.
  Manifest m = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  const PreparedSample sample = prepare_sample(m.preparation);
  ShearSpec spec = m.shear;
  spec.confining_stress = 300.0;
  spec.lid_stress_margin = 1e-6;
  REQUIRE(spec.lid_check_records == 10);
  auto fault_step = [&](const ShearHooks& hooks, const ShearProgress* resume) -> std::size_t {
    try {
      run_shear(sample, m.preparation, spec, hooks, resume);
    } catch (const SimulationFault& fault) {
      return fault.step();
    }
    return 0;
  };
  const std::size_t uninterrupted = fault_step({}, nullptr);
  REQUIRE(uninterrupted > 0);
  std::size_t records = 0;
  std::optional<ShearProgress> saved;
  ShearHooks stopping;
  stopping.record = [&](const ShearRecord&) { ++records; };
  stopping.checkpoint_due = [&] { return records == 5; };
  stopping.checkpoint = [&](const ShearProgress& progress) { saved = progress; };
  stopping.stop_requested = [&] { return records == 5; };
  CHECK_THROWS_AS(run_shear(sample, m.preparation, spec, stopping), ShearInterrupted);
  REQUIRE(saved.has_value());
  CHECK(saved->recent_lid_stress.size() == 5);
  CHECK(fault_step({}, &*saved) == uninterrupted);
  // Without the window the check would fire later: the test can tell the two apart.
  ShearProgress forgetful = *saved;
  forgetful.recent_lid_stress.clear();
  CHECK(fault_step({}, &forgetful) > uninterrupted);
}

TEST_CASE("a sample stored with a grain pressed into the lid beyond the engine's bound still rests and shears",
          "[lab][faults]") {
  // Consolidation stops while the lid still sinks and allows 10 % overlaps; the shear's own cell is
  // built around the stored sample, and its first force evaluation came before the rest phase raised
  // the bound: a paper-scale sample with a grain 5.6 % into the lid stopped at "step 0". Here the top
  // grain is lifted 7 % of its radius into the lid.
  Manifest m = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  PreparedSample sample = prepare_sample(m.preparation);
  auto& p = sample.particles;
  std::size_t top = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.position[i].z() + p.radius[i] > p.position[top].z() + p.radius[top]) top = i;
  p.position[top].z() = sample.lid_height - 0.93 * p.radius[top];
  REQUIRE(m.preparation.consolidation_overlap_bound > 0.07);
  ShearSpec spec = m.shear;
  spec.confining_stress = 300.0;
  spec.distance = 0.1e-3;
  ShearSummary summary;
  REQUIRE_NOTHROW(summary = run_shear(sample, m.preparation, spec, {}));
  CHECK(summary.steps > 0);
}
