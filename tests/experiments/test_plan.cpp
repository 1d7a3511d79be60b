#include <catch2/catch.hpp>
#include <filesystem>

#include "experiments/plan.hpp"
#include "store/hdf5_file.hpp"

using namespace pendular;

namespace {

const std::filesystem::path root(PENDULAR_SOURCE_DIR);

PlannedJob job(const char* label, bool sample, double seconds, std::ptrdiff_t needs, std::size_t deal) {
  PlannedJob j;
  j.experiment = "made-up";
  j.label = label;
  j.sample = sample;
  j.seconds = seconds;
  j.needs = needs;
  j.deal = deal;
  return j;
}

// Two samples (10 s, 20 s) and three cases: two of 30 s after the first, one of 5 s after the second.
WorkPlan two_samples() {
  WorkPlan plan;
  plan.phases = {"made-up"};
  plan.jobs = {job("A", true, 10, -1, 0), job("B", true, 20, -1, 1), job("A1", false, 30, 0, 0),
               job("A2", false, 30, 0, 1), job("B1", false, 5, 1, 2)};
  return plan;
}

}  // namespace

TEST_CASE("plan: the critical path, the total and the wall times on N cores, worked by hand", "[plan]") {
  const WorkPlan plan = two_samples();
  CHECK(total_seconds(plan) == 95.0);
  const CriticalPath path = critical_path(plan);
  CHECK(path.seconds == 40.0);  // A then A1 (B then B1 is 25 s)
  CHECK(plan.jobs[std::size_t(path.job)].label == "A1");
  CHECK(one_process_seconds(plan, 1) == 95.0);
  // Two cores: A and B at 0; at 10 A1 (A2 ties, B1 waits for B); at 20 A2, done at 50; B1 at 40-45.
  CHECK(one_process_seconds(plan, 2) == 50.0);
  // Three: the third core waits for A (10), then A1 and A2 run side by side: the critical path.
  CHECK(one_process_seconds(plan, 3) == 40.0);
  CHECK(one_process_seconds(plan, 64) == 40.0);
  CHECK(one_process_seconds(plan, 1 << 20) == 40.0);  // a million cores: as many as jobs, at once
  // --mpi, two ranks: samples A (rank 0) and B (rank 1), a barrier at 20; cases dealt 0, 1, 2: rank 0
  // runs A1 and B1 (35 s), rank 1 A2 (30 s).
  CHECK(mpi_seconds(plan, 2) == 55.0);
  // Three ranks: 20 + 30; one rank: everything in turn.
  CHECK(mpi_seconds(plan, 3) == 50.0);
  CHECK(mpi_seconds(plan, 1) == 95.0);
  CHECK(mpi_seconds(plan, 1 << 20) == 50.0);
  // reproduce --mpi's one deal, by seconds: samples B (20) to rank 0, A (10) to rank 1; cases A1 to 0,
  // A2 to 1, B1 to the lighter, 0 or 1 tied at 30: the first, rank 0. Samples 20, then cases 35.
  std::vector<double> weights;
  for (const PlannedJob& j : plan.jobs) weights.push_back(j.seconds);
  const std::vector<int> ranks = assign_ranks(plan, weights, 2);
  CHECK(ranks == std::vector<int>{1, 0, 0, 1, 0});
  CHECK(mpi_queue_seconds(plan, ranks, 2) == 55.0);
  // Three ranks: each case its own rank, 20 + 30; a stored job (weight 0) goes last, to the lightest.
  CHECK(mpi_queue_seconds(plan, assign_ranks(plan, weights, 3), 3) == 50.0);
  CHECK(mpi_queue_seconds(plan, assign_ranks(plan, weights, 1 << 20), 1 << 20) == 50.0);
  weights[2] = 0.0;  // A1 stored
  CHECK(assign_ranks(plan, weights, 2) == std::vector<int>{1, 0, 1, 0, 1});
}

TEST_CASE("plan: a manifest's samples and cases, each stored file once, timed at the given rates", "[plan]") {
  const Manifest loci = load_manifest(root / "experiments/yield-loci.yaml", "test");
  const auto out = std::filesystem::temp_directory_path() / "pendular-plan-test-empty";
  WorkPlan plan = plan_work({loci}, out);
  // The test profile: 2 water contents x 2 stresses.
  REQUIRE(plan.jobs.size() == 6);
  REQUIRE(plan.phases.size() == 1);
  std::size_t samples = 0;
  for (const PlannedJob& j : plan.jobs) {
    if (j.sample) {
      ++samples;
      CHECK(j.needs == -1);
    } else {
      REQUIRE(j.needs >= 0);
      CHECK(plan.jobs[std::size_t(j.needs)].sample);
      // Its water content's sample: 2 mm of shear at 20 mm/s plus the 2 ms load ramp, at dt = 2 us.
      CHECK(j.work == Approx(j.grains * (2e-3 / 20e-3 + 2e-3) / 2e-6));
      CHECK(plan.jobs[std::size_t(j.needs)].label ==
            (j.label.find("w-0.001") != std::string::npos ? "sample w = 0.001" : "sample w = 0.02"));
    }
  }
  CHECK(samples == 2);
  // The same manifest twice runs nothing twice: its files are the first one's.
  CHECK(plan_work({loci, loci}, out).jobs.size() == 6);
  // Nothing stored: every job at the given rates, 1e6 grain-steps/s for samples and 2e6 for shears.
  PlanRates given;
  given.sample_seconds_per_work = 1e-6;
  given.case_seconds_per_work = 0.5e-6;
  const PlanRates used = calibrate_plan(plan, given);
  CHECK(used.samples_measured == 0);
  CHECK(used.cases_measured == 0);
  for (const PlannedJob& j : plan.jobs) {
    CHECK_FALSE(j.measured);
    CHECK(j.seconds == Approx(j.work * (j.sample ? 1e-6 : 0.5e-6)));
  }
  CHECK(measured_rates(out).cases_measured == 0);
}

TEST_CASE("plan: a stored case counts at its recorded cost only if made from the case's inputs", "[plan]") {
  const Manifest loci = load_manifest(root / "experiments/yield-loci.yaml", "test");
  const auto out = std::filesystem::temp_directory_path() / "pendular-plan-test-stale";
  std::filesystem::remove_all(out);
  WorkPlan plan = plan_work({loci}, out);
  std::vector<std::size_t> cases;
  for (std::size_t j = 0; j < plan.jobs.size(); ++j)
    if (!plan.jobs[j].sample) cases.push_back(j);
  REQUIRE(cases.size() == 4);
  // Two finished cases: one of 123 s made from this manifest, one of 999 s from another time step
  // (what `run` would run again rather than keep). Neither records its relaxation, so each counts
  // the grain-steps the plan estimates for it: the same for the four cases.
  const auto store_case = [&](const PlannedJob& job, const std::string& resolved, double seconds) {
    std::filesystem::create_directories(job.file.parent_path());
    store::File file = store::File::create(job.file);
    file.attribute("manifest_resolved", resolved);
    file.attribute("material_card", loci.material.text);
    file.attribute("wall_time_s", seconds);
    file.attribute("steps", std::int64_t{1000});
    file.close();
  };
  std::string other = loci.resolved_yaml;
  const auto at = other.find("time_step: 2 us", other.find("shear:"));
  REQUIRE(at != std::string::npos);
  other.replace(at, 15, "time_step: 1 us");
  REQUIRE(case_inputs(other) != loci.case_inputs_yaml);
  store_case(plan.jobs[cases[0]], loci.resolved_yaml, 123.0);
  store_case(plan.jobs[cases[1]], other, 999.0);
  PlanRates given;
  given.sample_seconds_per_work = 1e-6;
  given.case_seconds_per_work = 0.5e-6;
  const PlanRates used = calibrate_plan(plan, given);
  CHECK(used.cases_measured == 1);
  CHECK(plan.jobs[cases[0]].measured);
  CHECK(plan.jobs[cases[0]].seconds == 123.0);
  // The stale one at the rate the other measured, not at its own 999 s; the unstored ones the same.
  for (const std::size_t k : {cases[1], cases[2], cases[3]}) {
    CHECK_FALSE(plan.jobs[k].measured);
    CHECK(plan.jobs[k].seconds == Approx(123.0));
  }
  std::filesystem::remove_all(out);
}
