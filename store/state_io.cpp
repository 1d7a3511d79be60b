#include "store/state_io.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace pendular::store {

namespace {
void put(std::vector<double>& out, const Vec3& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }

class Reader {  // walks a flat array in the order it was written
 public:
  Reader(std::vector<double> values, std::string what) : values_(std::move(values)), what_(std::move(what)) {}
  double next() {
    if (at_ >= values_.size()) throw IntegrityError(what_ + " is shorter than its record");
    return values_[at_++];
  }
  Vec3 vec() {
    const double x = next(), y = next(), z = next();
    return {x, y, z};
  }
  // A whole number in [low, high], as a double field of the record holds an enum, flag or index.
  int whole(int low, int high) {
    const double value = next();
    if (!(value >= low && value <= high) || value != static_cast<double>(static_cast<int>(value)))
      throw IntegrityError(what_ + " holds " + std::to_string(value) + " where a whole number in [" +
                           std::to_string(low) + ", " + std::to_string(high) + "] belongs");
    return static_cast<int>(value);
  }
  void finish() const {
    if (at_ != values_.size()) throw IntegrityError(what_ + " is longer than its records");
  }

 private:
  std::vector<double> values_;
  std::string what_;
  std::size_t at_ = 0;
};

std::string dataset(const Group& g, const char* name) { return g.file() + ": dataset " + g.path() + "/" + name; }

// A grain (wall) index read from a file: below the count the file's own tables give.
Index checked_index(std::int64_t value, std::size_t count, const std::string& what, const char* of) {
  if (value < 0 || static_cast<std::uint64_t>(value) >= count)
    throw IntegrityError(what + " names " + of + " " + std::to_string(value) + " of " + std::to_string(count));
  return static_cast<Index>(value);
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& x : v) put(out, x);
  return out;
}

std::vector<Vec3> unflatten(const std::vector<double>& v) {
  std::vector<Vec3> out(v.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}

void put_wall(std::vector<double>& out, const Wall& w) {
  out.push_back(w.shape == WallShapeKind::plane ? 0.0 : 1.0);
  put(out, w.plane.point);
  put(out, w.plane.normal);
  put(out, w.cylinder.axis_point);
  out.insert(out.end(), {w.cylinder.radius, w.cylinder.z_min, w.cylinder.z_max, static_cast<double>(w.drive)});
  put(out, w.velocity);
  out.insert(out.end(), {w.mass, w.applied_load, w.load_damping, static_cast<double>(w.free_across)});
  for_each_contact_value(w.law_parameters, [&](std::string_view, double value) { out.push_back(value); });
  put(out, w.force_from_grains);
  put(out, w.torque_from_grains);
  out.push_back(w.normal_velocity);
  put(out, w.displacement);
  put(out, w.displacement_at_build);
  out.push_back(static_cast<double>(w.seam_partner));
}

Wall take_wall(Reader& in, std::size_t walls) {
  Wall w;
  w.shape = in.whole(0, 1) == 0 ? WallShapeKind::plane : WallShapeKind::cylinder;
  w.plane.point = in.vec();
  w.plane.normal = in.vec();
  w.cylinder.axis_point = in.vec();
  w.cylinder.radius = in.next();
  w.cylinder.z_min = in.next();
  w.cylinder.z_max = in.next();
  w.drive = static_cast<WallDrive>(in.whole(0, static_cast<int>(WallDrive::force_controlled)));
  w.velocity = in.vec();
  w.mass = in.next();
  w.applied_load = in.next();
  w.load_damping = in.next();
  w.free_across = in.next() != 0.0;
  w.law_parameters = read_contact_values([&] { return in.next(); });
  w.law = ContactLaw::from(w.law_parameters);
  w.force_from_grains = in.vec();
  w.torque_from_grains = in.vec();
  w.normal_velocity = in.next();
  w.displacement = in.vec();
  w.displacement_at_build = in.vec();
  w.seam_partner = in.whole(-1, static_cast<int>(walls) - 1);
  return w;
}
}  // namespace

// The layout of a state group; read_state refuses any other (a checkpoint of an older pendular).
constexpr std::int64_t state_layout = 2;

void write_state(const Group& g, const SimulationState& s) {
  g.attribute("state_layout", state_layout);
  const Particles& p = s.particles;
  g.write("position", flatten(p.position), 3, "m");
  g.write("velocity", flatten(p.velocity), 3, "m/s");
  g.write("spin", flatten(p.spin), 3, "rad/s");
  g.write("force", flatten(p.force), 3, "N");
  g.write("torque", flatten(p.torque), 3, "N m");
  g.write("applied_force", flatten(p.applied_force), 3, "N");
  g.write("radius", p.radius, 1, "m");
  g.write("free_liquid", p.free_liquid, 1, "m^3");
  g.write("reference_position", flatten(s.reference_positions), 3, "m");
  std::vector<std::int64_t> material(p.material.begin(), p.material.end());
  g.write("material", material);
  std::vector<double> walls;
  for (const auto& w : s.walls) put_wall(walls, w);
  g.attribute("walls", static_cast<std::int64_t>(s.walls.size()));
  g.write("wall_state", walls);
  const SimulationSettings& t = s.settings;
  std::vector<double> settings{t.time_step,
                               t.gravity.x(),
                               t.gravity.y(),
                               t.gravity.z(),
                               t.skin,
                               t.reach,
                               static_cast<double>(t.periodic[0]),
                               static_cast<double>(t.periodic[1])};
  put(settings, t.periodic_box.lower);
  put(settings, t.periodic_box.upper);
  settings.insert(settings.end(), {t.overlap_bound, t.background_damping, static_cast<double>(t.min_parallel_grains),
                                   static_cast<double>(t.liquid_check_interval)});
  g.write("settings", settings);
  g.attribute("time", s.time);
  g.attribute("steps", static_cast<std::int64_t>(s.steps));
  g.attribute("force_rebuild", static_cast<std::int64_t>(s.force_rebuild));
  g.attribute("wet", static_cast<std::int64_t>(s.wet));
  g.write("liquid", std::vector<double>{s.liquid.surface_tension, s.liquid.contact_angle, s.liquid.density,
                                        static_cast<double>(static_cast<int>(s.method)), s.water_volume});
  write_bonds(g, s.bonds);
  std::vector<std::int64_t> pair_bodies, wall_bodies;
  std::vector<double> pair_history, wall_history;
  for (const auto& h : s.pair_history) {
    pair_bodies.insert(pair_bodies.end(), {h.i, h.j});
    put(pair_history, h.history);
  }
  for (const auto& h : s.wall_history) {
    wall_bodies.insert(wall_bodies.end(), {h.wall, h.grain});
    put(wall_history, h.history);
  }
  g.write("pair_history_grains", pair_bodies, 2);
  g.write("pair_history", pair_history, 3, "m");
  g.write("wall_history_bodies", wall_bodies, 2);
  g.write("wall_history", wall_history, 3, "m");
}

void write_bonds(const Group& g, const std::vector<BondRecord>& bonds) {
  std::vector<std::int64_t> pairs;
  std::vector<double> volume;
  for (const auto& b : bonds) {
    pairs.insert(pairs.end(), {b.i, b.j});
    volume.push_back(b.volume);
  }
  g.write("bond_pairs", pairs, 2);
  g.write("bond_volume", volume, 1, "m^3");
}

std::vector<BondRecord> read_bonds(const Group& g, std::size_t grains) {
  const auto pairs = g.read_integers("bond_pairs", 2);
  const auto volume = g.read_doubles("bond_volume");
  const std::string what = dataset(g, "bond_pairs");
  if (pairs.size() != 2 * volume.size())
    throw IntegrityError(what + " has " + std::to_string(pairs.size() / 2) + " pairs, bond_volume " +
                         std::to_string(volume.size()) + " values");
  std::vector<BondRecord> bonds;
  for (std::size_t b = 0; b < volume.size(); ++b)
    bonds.push_back({checked_index(pairs[2 * b], grains, what, "grain"),
                     checked_index(pairs[2 * b + 1], grains, what, "grain"), volume[b]});
  return bonds;
}

SimulationState read_state(const Group& g, double density, int materials) {
  const std::int64_t layout = g.has_attribute("state_layout") ? g.integer_attribute("state_layout") : 1;
  if (layout != state_layout)
    throw LayoutError(g.file() + ": checkpoint state layout " + std::to_string(layout) +
                      ", this pendular reads layout " + std::to_string(state_layout) +
                      " (written by another version: delete the checkpoint to rerun the case)");
  SimulationState s;
  // Every per-grain table has the radius column's rows; every index is checked against those counts.
  const auto radius = g.read_doubles("radius");
  const std::size_t grains = radius.size();
  const auto grain_vectors = [&](const char* name) {
    auto values = unflatten(g.read_doubles(name, 3));
    if (values.size() != grains)
      throw IntegrityError(dataset(g, name) + " has " + std::to_string(values.size()) + " rows, radius " +
                           std::to_string(grains));
    return values;
  };
  const auto position = grain_vectors("position");
  const auto material = g.read_integers("material");
  if (material.size() != grains)
    throw IntegrityError(dataset(g, "material") + " has " + std::to_string(material.size()) + " rows, radius " +
                         std::to_string(grains));
  for (std::size_t i = 0; i < grains; ++i)
    s.particles.add(position[i], radius[i], density,
                    static_cast<int>(checked_index(material[i], static_cast<std::size_t>(materials),
                                                   dataset(g, "material"), "material")));
  s.particles.velocity = grain_vectors("velocity");
  s.particles.spin = grain_vectors("spin");
  s.particles.force = grain_vectors("force");
  s.particles.torque = grain_vectors("torque");
  s.particles.applied_force = grain_vectors("applied_force");
  s.particles.free_liquid = g.read_doubles("free_liquid");
  if (s.particles.free_liquid.size() != grains)
    throw IntegrityError(dataset(g, "free_liquid") + " has " + std::to_string(s.particles.free_liquid.size()) +
                         " rows, radius " + std::to_string(grains));
  s.reference_positions = grain_vectors("reference_position");
  auto wall_state = g.read_doubles("wall_state");
  const std::int64_t wall_count = g.integer_attribute("walls");
  if (wall_count < 0 || static_cast<std::uint64_t>(wall_count) > wall_state.size())  // before any wall is made
    throw IntegrityError(g.file() + ": attribute " + g.path() + "@walls is " + std::to_string(wall_count) +
                         " for a wall_state of " + std::to_string(wall_state.size()) + " values");
  Reader walls(std::move(wall_state), dataset(g, "wall_state"));
  for (std::int64_t w = 0; w < wall_count; ++w)
    s.walls.push_back(take_wall(walls, static_cast<std::size_t>(wall_count)));
  walls.finish();
  Reader t(g.read_doubles("settings"), dataset(g, "settings"));
  SimulationSettings& st = s.settings;
  st.time_step = t.next();
  st.gravity = t.vec();
  st.skin = t.next();
  st.reach = t.next();
  st.periodic = {t.whole(0, 1) != 0, t.whole(0, 1) != 0};
  st.periodic_box.lower = t.vec();
  st.periodic_box.upper = t.vec();
  st.overlap_bound = t.next();
  st.background_damping = t.next();
  st.min_parallel_grains = static_cast<std::size_t>(t.whole(0, std::numeric_limits<int>::max()));
  st.liquid_check_interval = static_cast<std::size_t>(t.whole(0, std::numeric_limits<int>::max()));
  t.finish();
  s.time = g.double_attribute("time");
  const std::int64_t steps = g.integer_attribute("steps");
  if (steps < 0) throw IntegrityError(g.file() + ": attribute " + g.path() + "@steps is below zero");
  s.steps = static_cast<std::size_t>(steps);
  s.force_rebuild = g.integer_attribute("force_rebuild") != 0;
  s.wet = g.integer_attribute("wet") != 0;
  Reader liquid(g.read_doubles("liquid"), dataset(g, "liquid"));
  s.liquid.surface_tension = liquid.next();
  s.liquid.contact_angle = liquid.next();
  s.liquid.density = liquid.next();
  s.method = static_cast<Redistribution>(liquid.whole(1, 3));  // 3: method 1 from contacts
  s.water_volume = liquid.next();
  liquid.finish();
  s.bonds = read_bonds(g, grains);
  const auto pair_bodies = g.read_integers("pair_history_grains", 2);
  const auto pair_history = unflatten(g.read_doubles("pair_history", 3));
  if (pair_bodies.size() != 2 * pair_history.size())
    throw IntegrityError(dataset(g, "pair_history_grains") + " has " + std::to_string(pair_bodies.size() / 2) +
                         " rows, pair_history " + std::to_string(pair_history.size()));
  for (std::size_t k = 0; k < pair_history.size(); ++k)
    s.pair_history.push_back({checked_index(pair_bodies[2 * k], grains, dataset(g, "pair_history_grains"), "grain"),
                              checked_index(pair_bodies[2 * k + 1], grains, dataset(g, "pair_history_grains"), "grain"),
                              pair_history[k]});
  const auto wall_bodies = g.read_integers("wall_history_bodies", 2);
  const auto wall_history = unflatten(g.read_doubles("wall_history", 3));
  if (wall_bodies.size() != 2 * wall_history.size())
    throw IntegrityError(dataset(g, "wall_history_bodies") + " has " + std::to_string(wall_bodies.size() / 2) +
                         " rows, wall_history " + std::to_string(wall_history.size()));
  for (std::size_t k = 0; k < wall_history.size(); ++k)
    s.wall_history.push_back(
        {checked_index(wall_bodies[2 * k], s.walls.size(), dataset(g, "wall_history_bodies"), "wall"),
         checked_index(wall_bodies[2 * k + 1], grains, dataset(g, "wall_history_bodies"), "grain"), wall_history[k]});
  return s;
}

}  // namespace pendular::store
