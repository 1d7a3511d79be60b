// `pendular bench`: throughput of the engine on the standard settled bed.
#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/bed_cache.hpp"
#include "cli/commands.hpp"
#include "cli/openmp_wait.hpp"
#include "cli/progress.hpp"
#include "engine/observables.hpp"
#include "engine/scenes/standard_bed.hpp"

namespace pendular::cli {

namespace {

struct BenchOptions {
  std::size_t particles = 10000;
  std::size_t steps = 5000;
  int threads = 0;
  bool json = false;
  bool wet = false;
  double water_content = 0.01;
  std::uint64_t seed = 1;
  std::string cache_dir;
  std::string export_bed;             // a LAMMPS data file of the settled bed, for the peer comparison
  std::string tangential = "spring";  // the timed phase's tangential law (the bed settles with the default)
};

// The settled bed as a LAMMPS data file (atom_style sphere: id type diameter density x y z).
void export_lammps_bed(const std::string& path, const Particles& p, const StandardBedSpec& spec) {
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z() + p.radius[i]);
  std::string text = fmt::format(
      "pendular standard bed: {} spheres settled in a {} m box\n\n{} atoms\n1 atom types\n\n"
      "0 {} xlo xhi\n0 {} ylo yhi\n0 {} zlo zhi\n\nAtoms # sphere\n\n",
      p.size(), spec.box_side, p.size(), spec.box_side, spec.box_side, 2.0 * top);
  for (std::size_t i = 0; i < p.size(); ++i)
    text += fmt::format("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, 2.0 * p.radius[i], spec.density,
                        p.position[i].x(), p.position[i].y(), p.position[i].z());
  std::ofstream out(path);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

std::filesystem::path executable_dir() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::current_path() : self.parent_path();
}

int run_bench(const BenchOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();
  StandardBedSpec spec;
  spec.particles = options.particles;
  spec.seed = options.seed;

  const std::filesystem::path cache_dir =
      options.cache_dir.empty() ? executable_dir() / "bench-cache" : std::filesystem::path(options.cache_dir);
  const auto cache_file = cache_dir / fmt::format("bed-{:016x}.bin", bed_key(spec));
  std::string refused;
  auto cached = load_bed(cache_file, spec, &refused);
  if (!refused.empty()) fmt::print(stderr, "bench: the cached bed is refused, settling it again: {}\n", refused);
  Scene scene = make_standard_bed(spec, !cached.has_value());
  if (cached) {
    scene.particles = std::move(*cached);
    if (!options.json) fmt::print(stderr, "bench: settled bed from the cache {}\n", cache_file.string());
  } else {
    fmt::print(stderr, "bench: settling {} grains under gravity (once; cached in {})\n", spec.particles,
               cache_dir.string());
    ProgressLine progress;
    const SettleReport report = settle_standard_bed(scene, spec, [&](double t, double ratio) {
      progress.update(
          fmt::format("  settling: {:.3f} s simulated, kinetic energy ratio {:.2e} (settled below {:.0e}), {:.0f} s", t,
                      ratio, spec.settle.kinetic_energy_ratio, progress.elapsed()));
    });
    progress.finish();
    if (!report.settled) {
      fmt::print(stderr, "bench: the bed did not settle within {} s simulated (kinetic energy ratio {:.2e})\n",
                 spec.settle.max_time, report.kinetic_energy_ratio);
      return 1;
    }
    fmt::print(stderr, "bench: settled after {:.3f} s simulated ({} steps) in {:.0f} s\n", report.time, report.steps,
               progress.elapsed());
    try {
      save_bed(cache_file, spec, scene.particles);
    } catch (const std::exception& e) {  // the bed is settled: the benchmark runs, uncached
      fmt::print(stderr, "bench: {}\n", e.what());
    }
  }
  sort_spatially(scene.particles, spatial_sort_cell(scene.particles));
  if (!options.export_bed.empty()) {
    export_lammps_bed(options.export_bed, scene.particles, spec);
    fmt::print(stderr, "bench: settled bed written to {} (LAMMPS data, atom_style sphere)\n", options.export_bed);
  }

  const TangentialLaw timed_law = *tangential_law_named(options.tangential);
  for (auto& law : scene.interactions.parameters) law.tangential = timed_law;
  for (auto& wall : scene.walls) wall.law_parameters.tangential = timed_law;
  Simulation simulation(std::move(scene.particles), scene.interactions, scene.walls, scene.settings);
  AttributionReport attribution;
  if (options.wet) {
    // Capillary bridges active in the timed phase: the paper's attribution at w, method 1 redistribution.
    const double water = water_volume_for_content(options.water_content, simulation.particles().total_mass(),
                                                  LiquidProperties{}.density);
    attribution = simulation.wet(water, LiquidProperties{}, Redistribution::global);
  }
  simulation.run(100);  // warm caches and the neighbor list before timing
  simulation.reset_phase_times();
  const std::size_t builds_before = simulation.neighbors().build_count();
  const auto start = std::chrono::steady_clock::now();
  simulation.run(options.steps);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double throughput = static_cast<double>(options.particles) * static_cast<double>(options.steps) / seconds;
  const double contacts = contacts_per_particle(simulation);
  const auto& t = simulation.phase_times();
  const double phases = t.neighbors + t.forces + t.integration;
  const std::size_t rebuilds = simulation.neighbors().build_count() - builds_before;
  if (options.json) {
    fmt::print(
        "{{\"particle_steps_per_s\": {:.6g}, \"particles\": {}, \"steps\": {}, \"threads\": {}, "
        "\"contacts_per_particle\": {:.4f}, \"seconds\": {:.4f}, \"neighbor_share\": {:.4f}, \"force_share\": {:.4f}, "
        "\"integration_share\": {:.4f}, \"rebuilds\": {}, \"time_step_s\": {:g}, \"wet\": {}, "
        "\"water_content\": {:g}, \"bonds_per_particle\": {:.4f}, \"tangential\": \"{}\", \"openmp_wait\": \"{}\"}}\n",
        throughput, options.particles, options.steps, threads, contacts, seconds, t.neighbors / phases,
        t.forces / phases, t.integration / phases, rebuilds, spec.time_step, options.wet,
        options.wet ? options.water_content : 0.0, bond_counts(simulation).z(), options.tangential,
        openmp_wait_setting());
  } else {
    fmt::print(
        "pendular bench: {} grains (standard settled bed, {}, {} tangential law), {} steps at dt = {:g} s, {} "
        "thread(s) ({})\n",
        options.particles, options.wet ? fmt::format("wet, w = {:g}", options.water_content) : "dry",
        options.tangential, options.steps, spec.time_step, threads, openmp_wait_setting());
    if (options.wet)
      fmt::print("  liquid bonds per particle : {:.2f} at the start ({} bonds), {:.2f} at the end\n",
                 attribution.coordination, attribution.bonds, bond_counts(simulation).z());
    fmt::print("  particle-steps per second : {:.3e}\n", throughput);
    fmt::print("  wall time                 : {:.2f} s\n", seconds);
    fmt::print("  contacts per particle     : {:.2f}\n", contacts);
    fmt::print("  listed pairs per particle : {:.2f}\n",
               static_cast<double>(simulation.neighbors().pair_count()) / static_cast<double>(options.particles));
    fmt::print("  neighbor-list rebuilds    : {}\n", rebuilds);
    fmt::print("  time share                : neighbor search {:.1f} %, forces {:.1f} %, integration {:.1f} %\n",
               100 * t.neighbors / phases, 100 * t.forces / phases, 100 * t.integration / phases);
  }
  return 0;
}

}  // namespace

void register_bench(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* bench = app.add_subcommand("bench", "Throughput on the standard settled bed (particle-steps per second)");
  bench->footer(
      "Examples:\n  build/pendular bench --steps 2000 --threads 1\n  build/pendular bench --wet --tangential viscous "
      "--json");
  bench->add_option("--particles", options->particles, "Number of grains of the settled bed")
      ->check(CLI::Range(1ul, 10000000ul));
  bench->add_option("--steps", options->steps, "Timed steps (after a warm-up)")->check(CLI::Range(1ul, 100000000ul));
  bench->add_option("--threads", options->threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 1024));
  bench->add_option("--seed", options->seed, "Seed of the bed's random placement");
  bench->add_option("--cache-dir", options->cache_dir,
                    "Where settled beds are kept (default: bench-cache beside the program)");
  bench->add_flag("--json", options->json, "Print one JSON object");
  bench->add_option("--export-bed", options->export_bed, "Also write the settled bed as a LAMMPS data file");
  bench->add_flag("--wet", options->wet, "Attribute liquid bonds (method 1) before timing");
  std::vector<std::string> laws;
  for (const auto& entry : tangential_laws) laws.emplace_back(entry.keyword);
  bench->add_option("--tangential", options->tangential, "Tangential law of the timed steps")
      ->check(CLI::IsMember(laws));
  bench->add_option("--water-content", options->water_content, "w = m_w / m_s for --wet")
      ->check(CLI::Range(1e-6, 0.05));
  bench->callback([&run, options] { run = [options] { return run_bench(*options); }; });
}

}  // namespace pendular::cli
