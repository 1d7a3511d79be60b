#include "experiments/case_runner.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "engine/observables.hpp"
#include "store/case_layout.hpp"
#include "store/state_io.hpp"

namespace pendular {

std::filesystem::path checkpoint_file(const std::filesystem::path& case_path) {
  return case_path.string() + ".checkpoint";
}

std::filesystem::path case_file(const Manifest& manifest, const ShearCase& shear_case,
                                const std::filesystem::path& out) {
  return out / manifest.experiment / (shear_case.id + ".h5");
}

namespace run {

// case_inputs: what of the resolved manifest shapes a case, not its wording, checks or sweep lists.
bool made_from_same_inputs(const store::File& h5, const Manifest& manifest, const ShearCase& c) {
  if (!h5.has_attribute("manifest_resolved") ||
      case_inputs(h5.string_attribute("manifest_resolved")) != manifest.case_inputs_yaml ||
      !h5.has_attribute("material_card") || h5.string_attribute("material_card") != manifest.material.text)
    return false;
  for (const auto& [key, value] :
       {std::pair{"confining_stress_Pa", c.confining_stress}, std::pair{"water_content", c.water_content}})
    if (h5.has_attribute(key) && h5.double_attribute(key) != value) return false;
  return true;
}

namespace {

// The snapshot a case keeps at `distance`: every grain, and the pairs that touch or hold a bond.
store::Snapshot take_snapshot(const Simulation& sim, double distance) {
  store::Snapshot snap;
  snap.shear_distance = distance;
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    snap.position.insert(snap.position.end(), {p.position[i].x(), p.position[i].y(), p.position[i].z()});
    snap.velocity.insert(snap.velocity.end(), {p.velocity[i].x(), p.velocity[i].y(), p.velocity[i].z()});
    snap.radius.push_back(p.radius[i]);
  }
  for (const PairState& pair : touching_or_bonded_pairs(sim)) {
    snap.pairs.insert(snap.pairs.end(), {pair.first, pair.second});
    snap.pair_bond_volume.push_back(pair.bond_volume);
    snap.pair_gap.push_back(pair.gap);
    snap.pair_normal_force.push_back(pair.normal_force);
    const Vec3& f = pair.force_on_first;
    snap.pair_force_on_first.insert(snap.pair_force_on_first.end(), {f.x(), f.y(), f.z()});
  }
  return snap;
}

}  // namespace

void run_shear_case(RunContext& context, const std::vector<ShearCase>& cases, std::size_t k, const SampleSet& samples) {
  const Manifest& manifest = context.manifest;
  const RunOptions& options = context.options;
  const int threads_per_job = context.pool.threads_per_job();
  auto& board = context.board;
  const ShearCase& c = cases[k];
  const auto target = case_file(manifest, c, options.out);
  const auto same_inputs = [&](const store::File& h5) { return made_from_same_inputs(h5, manifest, c); };
  bool made_from_these_inputs = false;
  if (context.read_whole(target, [&](const store::File& stored) { made_from_these_inputs = same_inputs(stored); })) {
    if (made_from_these_inputs) {
      context.tally([](RunContext::Tally& t) { ++t.summary.reused; });
      board.line(fmt::format("[{}/{}] {}: finished earlier, kept {}", k + 1, cases.size(), c.id, target.string()));
      return;
    }
    board.line(
        fmt::format("[{}/{}] {}: {} was made from other inputs (manifest or card changed since); running it again",
                    k + 1, cases.size(), c.id, target.string()));
  }
  const std::size_t w = samples.index_of(c.water_content);
  if (!samples.samples[w]) {  // its sample could not be prepared (on this rank or another)
    const std::string why = samples.failures[w].empty() ? "its sample is missing"
                                                        : "its sample could not be prepared: " + samples.failures[w];
    board.line(fmt::format("[{}/{}] {}: FAILED: {}", k + 1, cases.size(), c.id, why));
    context.tally([&](RunContext::Tally& t) {
      ++t.summary.failed;
      t.summary.failures.push_back(c.id + ": " + why);
    });
    return;
  }
  const PreparedSample& sample = *samples.samples[w];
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
  bool other_inputs = false;
  // Read whole into locals first: a checkpoint that fails a reader's check leaves nothing half-read behind.
  const auto read_checkpoint = [&](const store::File& file) {
    if (!same_inputs(file)) {
      other_inputs = true;
      return;
    }
    ShearProgress progress;
    // The shear cell's grains share one law (InteractionTable::uniform): material 0 only.
    progress.simulation = store::read_state(file.open_group("state"), manifest.material.grain_density, 1);
    store::read_shear_loop(file, progress);
    progress.summary = store::read_shear_summary(file);
    store::SeriesColumns read_series;
    read_series.read(file.open_group(store::series_group));
    if (read_series.time.size() != progress.summary.records)  // each record counted once, in both
      throw store::IntegrityError(file.file() + ": summary@records is " + std::to_string(progress.summary.records) +
                                  ", the checkpoint's series holds " + std::to_string(read_series.time.size()));
    // The lid-load check's window is the series' last records (the checkpoint holds every record so far).
    const std::size_t window = std::min(read_series.lid_stress.size(), spec.lid_check_records);
    progress.recent_lid_stress.assign(read_series.lid_stress.end() - static_cast<std::ptrdiff_t>(window),
                                      read_series.lid_stress.end());
    auto read_snapshots = store::read_snapshots(file);
    if (read_snapshots.size() != progress.next_snapshot)  // each snapshot taken moved the loop's index on by one
      throw store::IntegrityError(file.file() + ": loop@next_snapshot is " + std::to_string(progress.next_snapshot) +
                                  ", the checkpoint holds " + std::to_string(read_snapshots.size()) + " snapshots");
    const double wall = file.has_attribute("wall_time_s") ? file.double_attribute("wall_time_s") : 0.0;
    series = std::move(read_series);
    snapshots = std::move(read_snapshots);
    resume_from = std::move(progress);
    earlier_wall = wall;
  };
  if (options.resume && context.read_whole(checkpoint_path, read_checkpoint)) {
    if (other_inputs) {
      board.line(fmt::format("[{}/{}] {}: the checkpoint {} was made from other inputs; starting the case afresh",
                             k + 1, cases.size(), c.id, checkpoint_path.string()));
      std::filesystem::remove(checkpoint_path);
    } else {
      board.line(fmt::format("[{}/{}] {}: resuming from {} ({} records so far)", k + 1, cases.size(), c.id,
                             checkpoint_path.string(), series.time.size()));
    }
  }  // read_whole closed the checkpoint before the case writes its next one over it
  const auto t0 = Clock::now();
  auto last = t0;
  auto last_checkpoint = t0;
  double resumed_at_distance = -1.0;  // the shear distance this segment started from, for its ETA
  ShearHooks hooks;
  hooks.record = [&](const ShearRecord& r) { series.add(r); };
  hooks.checkpoint_due = [&] {  // asked between steps: also where the case takes or gives back idle cores
    context.pool.share_idle_cores();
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
  hooks.snapshot = [&](const Simulation& sim, double distance) { snapshots.push_back(take_snapshot(sim, distance)); };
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
      file.attribute("redistribution_method", static_cast<std::int64_t>(reattributes_at_rebuild(spec.method) ? 1 : 2));
      file.attribute("bond_candidates", spec.method == Redistribution::global_from_contacts ? "contacts" : "all-pairs");
      file.attribute("inertial_number", result.inertial_number);
      file.attribute("bonds_removed", static_cast<std::int64_t>(result.bonds_removed));
      file.attribute("bond_removal_fraction", spec.bond_removal_fraction);
      file.attribute("rest_sigma_Pa", result.rest_sigma);
      file.attribute("rest_plane_stress_Pa", result.rest_plane_stress);
      file.attribute("rest_lid_stress_Pa", result.rest_lid_stress);
      file.attribute("rest_ring_stress_Pa", result.rest_ring_stress);
      file.attribute("rest_momentum_rate_stress_Pa", result.rest_momentum_rate_stress);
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
    context.tally([&](RunContext::Tally& t) {
      ++t.summary.ran;
      if (resume_from) ++t.summary.resumed;
      // The experiment's ETA: the cases left, at the mean wall time of those run here, over the jobs.
      t.case_seconds += seconds_since(t0);
      const RunSummary& s = t.summary;
      const std::size_t finished = s.ran + s.reused + s.failed + s.interrupted;
      const std::size_t left = cases.size() - std::min(cases.size(), finished);
      const double parallel = double(std::max<std::size_t>(1, std::min<std::size_t>(left, std::size_t(options.jobs))));
      board.line(fmt::format(
          "[{}/{}] {}: done in {:.0f} s ({} steps, I = {:.2g}) -> {}; {}: {} of {} cases done{}", k + 1, cases.size(),
          c.id, wall, result.steps, result.inertial_number, target.string(), manifest.experiment, finished,
          cases.size(),
          left > 0 ? fmt::format(", about {:.0f} s left", t.case_seconds / double(s.ran) * double(left) / parallel)
                   : std::string()));
    });
  } catch (const ShearInterrupted& stop) {
    board.line(
        fmt::format("[{}/{}] {}: {}; checkpoint {}", k + 1, cases.size(), c.id, stop.what(), checkpoint_path.string()));
    context.tally([](RunContext::Tally& t) { ++t.summary.interrupted; });
  } catch (const SimulationFault& fault) {
    board.line(fmt::format("[{}/{}] {}: FAILED: {}", k + 1, cases.size(), c.id, fault.what()));
    context.tally([&](RunContext::Tally& t) {
      ++t.summary.failed;
      t.summary.failures.push_back(c.id + ": " + fault.what());
    });
  }
}

}  // namespace run
}  // namespace pendular
