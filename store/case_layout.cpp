#include "store/case_layout.hpp"

#include <cmath>

#include <cstdio>

#include "store/state_io.hpp"

namespace pendular::store {

const std::vector<Column<SeriesColumns>>& SeriesColumns::columns() {
  static const std::vector<Column<SeriesColumns>> table = {
      {"time", &SeriesColumns::time, 1, "s"},
      {"shear_distance", &SeriesColumns::shear_distance, 1, "m"},
      {"tau", &SeriesColumns::tau, 1, "Pa"},
      {"sigma", &SeriesColumns::sigma, 1, "Pa"},
      {"lid_height", &SeriesColumns::lid_height, 1, "m"},
      {"lid_stress", &SeriesColumns::lid_stress, 1, "Pa"},
      {"plane_stress", &SeriesColumns::plane_stress, 1, "Pa"},
      {"solid_fraction", &SeriesColumns::solid_fraction, 1, "1"},
      {"kinetic_energy", &SeriesColumns::kinetic_energy, 1, "J"},
      {"z_contact_compressive", &SeriesColumns::z_contact_compressive, 1, "bonds per grain"},
      {"z_contact_tensile", &SeriesColumns::z_contact_tensile, 1, "bonds per grain"},
      {"z_gap", &SeriesColumns::z_gap, 1, "bonds per grain"},
      {"gap_bond_fraction", &SeriesColumns::gap_bond_fraction, 1, "1"},
      {"contact_stress", &SeriesColumns::contact_stress, 6, "Pa (xx yy zz xy xz yz)"},
  };
  return table;
}

void SeriesColumns::add(const ShearRecord& r) {
  time.push_back(r.time);
  shear_distance.push_back(r.shear_distance);
  tau.push_back(r.tau);
  sigma.push_back(r.sigma);
  lid_height.push_back(r.lid_height);
  lid_stress.push_back(r.lid_stress);
  plane_stress.push_back(r.plane_stress);
  solid_fraction.push_back(r.solid_fraction);
  kinetic_energy.push_back(r.kinetic_energy);
  z_contact_compressive.push_back(r.z_contact_compressive);
  z_contact_tensile.push_back(r.z_contact_tensile);
  z_gap.push_back(r.z_gap);
  gap_bond_fraction.push_back(r.gap_bond_fraction);
  contact_stress.insert(contact_stress.end(), r.contact_stress.begin(), r.contact_stress.end());
}

void SeriesColumns::write(const Group& g) const { write_columns(g, *this); }

void SeriesColumns::read(const Group& g) { read_columns(g, *this); }

const std::vector<Column<Snapshot>>& Snapshot::columns() {
  static const std::vector<Column<Snapshot>> table = {
      {"position", &Snapshot::position, 3, "m", "grains"},
      {"velocity", &Snapshot::velocity, 3, "m/s", "grains"},
      {"radius", &Snapshot::radius, 1, "m", "grains"},
      {"pair_bond_volume", &Snapshot::pair_bond_volume, 1, "m^3", "pairs"},
      {"pair_gap", &Snapshot::pair_gap, 1, "m", "pairs"},
      {"pair_normal_force", &Snapshot::pair_normal_force, 1, "N (positive in compression)", "pairs"},
      {"pair_force_on_first", &Snapshot::pair_force_on_first, 3, "N", "pairs"},
  };
  return table;
}

void Snapshot::write(const Group& g) const {
  g.attribute(snapshot_distance, shear_distance);
  // The written order is the layout's (position, velocity, radius, pairs, then the pair columns).
  const auto& c = columns();
  for (std::size_t k = 0; k < 3; ++k) g.write(c[k].name, this->*c[k].values, c[k].width, c[k].units);
  g.write(snapshot_pairs, pairs, 2);
  for (std::size_t k = 3; k < c.size(); ++k) g.write(c[k].name, this->*c[k].values, c[k].width, c[k].units);
}

void Snapshot::read(const Group& g) {
  shear_distance = g.double_attribute(snapshot_distance);
  read_columns(g, *this);
  pairs = read_snapshot_pairs(g);
}

std::vector<std::int64_t> read_snapshot_pairs(const Group& snapshot) {
  const std::size_t grains = snapshot.rows("radius");
  const std::size_t pair_rows = snapshot.rows("pair_normal_force");
  auto pairs = snapshot.read_integers(snapshot_pairs, 2);
  const std::string what = snapshot.file() + ": " + snapshot.path() + "/" + snapshot_pairs;
  if (pairs.size() != 2 * pair_rows)
    throw IntegrityError(what + " has " + std::to_string(pairs.size() / 2) + " pairs, its pair columns " +
                         std::to_string(pair_rows));
  for (const std::int64_t grain : pairs)
    if (grain < 0 || static_cast<std::uint64_t>(grain) >= grains)
      throw IntegrityError(what + " names grain " + std::to_string(grain) + " of " + std::to_string(grains));
  return pairs;
}

std::string snapshot_name(std::size_t n) {
  char name[24];
  std::snprintf(name, sizeof name, "%03zu", n);
  return name;
}

std::size_t snapshot_count(const Group& snapshots) {
  std::size_t n = 0;
  while (snapshots.has(snapshot_name(n))) ++n;
  return n;
}

void write_snapshots(const Group& parent, const std::vector<Snapshot>& snapshots) {
  const Group g = parent.create_group(snapshots_group);
  for (std::size_t n = 0; n < snapshots.size(); ++n) snapshots[n].write(g.create_group(snapshot_name(n)));
}

std::vector<Snapshot> read_snapshots(const Group& parent) {
  const Group g = parent.open_group(snapshots_group);
  std::vector<Snapshot> snapshots(snapshot_count(g));
  for (std::size_t n = 0; n < snapshots.size(); ++n) snapshots[n].read(g.open_group(snapshot_name(n)));
  return snapshots;
}

namespace {
std::int64_t count(std::size_t n) { return static_cast<std::int64_t>(n); }
std::size_t size_of(const Group& g, const char* name) {
  const std::int64_t value = g.integer_attribute(name);
  if (value < 0)
    throw IntegrityError(g.file() + ": attribute " + g.path() + "@" + name + " is a count below zero (" +
                         std::to_string(value) + ")");
  return static_cast<std::size_t>(value);
}
}  // namespace

void write_shear_summary(const Group& parent, const ShearSummary& s) {
  const Group g = parent.create_group("summary");
  g.attribute("records", count(s.records));
  g.attribute("steps", count(s.steps));
  g.attribute("inertial_number", s.inertial_number);
  g.attribute("bonds_removed", count(s.bonds_removed));
  g.attribute("rest_sigma_Pa", s.rest_sigma);
  g.attribute("rest_plane_stress_Pa", s.rest_plane_stress);
  g.attribute("rest_lid_stress_Pa", s.rest_lid_stress);
  g.attribute("rest_ring_stress_Pa", s.rest_ring_stress);
  g.attribute("rest_momentum_rate_stress_Pa", s.rest_momentum_rate_stress);
  g.attribute("relaxation_time_s", s.relaxation_time);
  g.attribute("came_to_rest", count(s.came_to_rest ? 1 : 0));
}

ShearSummary read_shear_summary(const Group& parent) {
  const Group g = parent.open_group("summary");
  ShearSummary s;
  s.records = size_of(g, "records");
  s.steps = size_of(g, "steps");
  s.inertial_number = g.double_attribute("inertial_number");
  s.bonds_removed = size_of(g, "bonds_removed");
  s.rest_sigma = g.double_attribute("rest_sigma_Pa");
  s.rest_plane_stress = g.double_attribute("rest_plane_stress_Pa");
  s.rest_lid_stress = g.double_attribute("rest_lid_stress_Pa");
  s.rest_ring_stress = g.double_attribute("rest_ring_stress_Pa");
  // Checkpoints written before 2026-12-24 did not measure it.
  s.rest_momentum_rate_stress = g.has_attribute("rest_momentum_rate_stress_Pa")
                                    ? g.double_attribute("rest_momentum_rate_stress_Pa")
                                    : std::nan("");
  s.relaxation_time = g.double_attribute("relaxation_time_s");
  s.came_to_rest = g.integer_attribute("came_to_rest") != 0;
  return s;
}

void write_shear_loop(const Group& parent, const ShearProgress& p) {
  const Group g = parent.create_group("loop");
  g.attribute("next_record_m", p.next_record);
  g.attribute("next_snapshot", count(p.next_snapshot));
  g.attribute("ring_start_x_m", p.ring_start.x());
  g.attribute("ring_start_y_m", p.ring_start.y());
  g.attribute("ring_start_z_m", p.ring_start.z());
  g.attribute("start_time_s", p.start_time);
  g.attribute("first_step", count(p.first_step));
}

void read_shear_loop(const Group& parent, ShearProgress& p) {
  const Group g = parent.open_group("loop");
  p.next_record = g.double_attribute("next_record_m");
  p.next_snapshot = size_of(g, "next_snapshot");
  p.ring_start = Vec3(g.double_attribute("ring_start_x_m"), g.double_attribute("ring_start_y_m"),
                      g.double_attribute("ring_start_z_m"));
  p.start_time = g.double_attribute("start_time_s");
  p.first_step = size_of(g, "first_step");
}

void write_preparation_progress(const Group& parent, const PreparationProgress& p) {
  const Group g = parent.create_group("preparation");
  g.attribute("phase", count(static_cast<std::size_t>(p.phase)));
  g.attribute("deposition_time_s", p.deposition_time);
  const AttributionReport& a = p.attribution;
  g.attribute("attribution_bonds", count(a.bonds));
  g.attribute("attribution_candidate_pairs", count(a.candidate_pairs));
  g.attribute("attribution_passes", count(a.passes));
  g.attribute("attribution_lambda_per_m", a.lambda);
  g.attribute("attribution_largest_rupture_gap_m", a.largest_rupture_gap);
  g.attribute("attribution_required_reach_m", a.required_reach);
  g.attribute("attribution_coordination", a.coordination);
}

void read_preparation_progress(const Group& parent, PreparationProgress& p) {
  const Group g = parent.open_group("preparation");
  const std::int64_t phase = g.integer_attribute("phase");
  if (phase != 1 && phase != 2)
    throw IntegrityError(g.file() + ": attribute " + g.path() + "@phase is " + std::to_string(phase) + ", not 1 or 2");
  p.phase = static_cast<int>(phase);
  p.deposition_time = g.double_attribute("deposition_time_s");
  AttributionReport& a = p.attribution;
  a.bonds = size_of(g, "attribution_bonds");
  a.candidate_pairs = size_of(g, "attribution_candidate_pairs");
  a.passes = size_of(g, "attribution_passes");
  a.lambda = g.double_attribute("attribution_lambda_per_m");
  a.largest_rupture_gap = g.double_attribute("attribution_largest_rupture_gap_m");
  a.required_reach = g.double_attribute("attribution_required_reach_m");
  a.coordination = g.double_attribute("attribution_coordination");
}

void write_prepared_sample(const File& file, const PreparedSample& s, double water_content, double wall_seconds,
                           double earlier_seconds) {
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
  file.attribute(preparation_wall_time_attribute, wall_seconds);
  file.attribute("preparation_earlier_wall_time_s", earlier_seconds);
  const auto& p = s.particles;
  std::vector<double> position, radius(p.radius), free(p.free_liquid);
  for (const auto& x : p.position) position.insert(position.end(), {x.x(), x.y(), x.z()});
  file.write("position", position, 3, "m");
  file.write("radius", radius, 1, "m");
  file.write("free_liquid", free, 1, "m^3");
  write_bonds(file, s.bonds);
}

PreparedSample read_prepared_sample(const File& file, double grain_density) {
  PreparedSample s;
  s.water_volume = file.double_attribute("water_volume_m3");
  s.lid_height = file.double_attribute("lid_height_m");
  s.solid_fraction = file.double_attribute("solid_fraction");
  s.coordination = file.double_attribute("wet_coordination");
  const auto position = file.read_doubles("position", 3);
  const auto radius = file.read_doubles("radius");
  const auto free = file.read_doubles("free_liquid");
  if (position.size() != 3 * radius.size() || free.size() != radius.size())
    throw IntegrityError("a sample's position, radius and free_liquid have " + std::to_string(position.size()) + ", " +
                         std::to_string(radius.size()) + " and " + std::to_string(free.size()) +
                         " values: not 3 per grain, 1 per grain and 1 per grain (" + file.file() + ")");
  for (std::size_t i = 0; i < radius.size(); ++i) {
    s.particles.add(Vec3(position[3 * i], position[3 * i + 1], position[3 * i + 2]), radius[i], grain_density);
    s.particles.free_liquid[i] = free[i];
  }
  s.bonds = read_bonds(file, radius.size());
  return s;
}

}  // namespace pendular::store
