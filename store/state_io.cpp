#include "store/state_io.hpp"

#include <stdexcept>

namespace pendular::store {

namespace {
void put(std::vector<double>& out, const Vec3& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }

class Reader {  // walks a flat array in the order it was written
 public:
  explicit Reader(std::vector<double> values) : values_(std::move(values)) {}
  double next() {
    if (at_ >= values_.size()) throw std::runtime_error("checkpoint: a state record is shorter than expected");
    return values_[at_++];
  }
  Vec3 vec() {
    const double x = next(), y = next(), z = next();
    return {x, y, z};
  }

 private:
  std::vector<double> values_;
  std::size_t at_ = 0;
};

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

Wall take_wall(Reader& in) {
  Wall w;
  w.shape = in.next() == 0.0 ? WallShapeKind::plane : WallShapeKind::cylinder;
  w.plane.point = in.vec();
  w.plane.normal = in.vec();
  w.cylinder.axis_point = in.vec();
  w.cylinder.radius = in.next();
  w.cylinder.z_min = in.next();
  w.cylinder.z_max = in.next();
  w.drive = static_cast<WallDrive>(static_cast<int>(in.next()));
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
  w.seam_partner = static_cast<int>(in.next());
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

std::vector<BondRecord> read_bonds(const Group& g) {
  const auto pairs = g.read_integers("bond_pairs");
  const auto volume = g.read_doubles("bond_volume");
  std::vector<BondRecord> bonds;
  for (std::size_t b = 0; b < volume.size(); ++b)
    bonds.push_back({static_cast<Index>(pairs[2 * b]), static_cast<Index>(pairs[2 * b + 1]), volume[b]});
  return bonds;
}

SimulationState read_state(const Group& g, double density) {
  const std::int64_t layout =
      g.has_attribute("state_layout") ? static_cast<std::int64_t>(g.double_attribute("state_layout")) : 1;
  if (layout != state_layout)
    throw std::runtime_error("checkpoint: state layout " + std::to_string(layout) + ", this pendular reads layout " +
                             std::to_string(state_layout) +
                             " (written by another version: delete the checkpoint to rerun the case)");
  SimulationState s;
  const auto position = unflatten(g.read_doubles("position"));
  const auto radius = g.read_doubles("radius");
  const auto material = g.read_integers("material");
  for (std::size_t i = 0; i < radius.size(); ++i)
    s.particles.add(position[i], radius[i], density, static_cast<int>(material[i]));
  s.particles.velocity = unflatten(g.read_doubles("velocity"));
  s.particles.spin = unflatten(g.read_doubles("spin"));
  s.particles.force = unflatten(g.read_doubles("force"));
  s.particles.torque = unflatten(g.read_doubles("torque"));
  s.particles.applied_force = unflatten(g.read_doubles("applied_force"));
  s.particles.free_liquid = g.read_doubles("free_liquid");
  s.reference_positions = unflatten(g.read_doubles("reference_position"));
  Reader walls(g.read_doubles("wall_state"));
  const auto wall_count = static_cast<std::size_t>(g.double_attribute("walls"));
  for (std::size_t w = 0; w < wall_count; ++w) s.walls.push_back(take_wall(walls));
  Reader t(g.read_doubles("settings"));
  SimulationSettings& st = s.settings;
  st.time_step = t.next();
  st.gravity = t.vec();
  st.skin = t.next();
  st.reach = t.next();
  st.periodic = {t.next() != 0.0, t.next() != 0.0};
  st.periodic_box.lower = t.vec();
  st.periodic_box.upper = t.vec();
  st.overlap_bound = t.next();
  st.background_damping = t.next();
  st.min_parallel_grains = static_cast<std::size_t>(t.next());
  st.liquid_check_interval = static_cast<std::size_t>(t.next());
  s.time = g.double_attribute("time");
  s.steps = static_cast<std::size_t>(g.double_attribute("steps"));
  s.force_rebuild = g.double_attribute("force_rebuild") != 0.0;
  s.wet = g.double_attribute("wet") != 0.0;
  Reader liquid(g.read_doubles("liquid"));
  s.liquid.surface_tension = liquid.next();
  s.liquid.contact_angle = liquid.next();
  s.liquid.density = liquid.next();
  const double method = liquid.next();
  if (method != 1.0 && method != 2.0 && method != 3.0)
    throw IntegrityError("checkpoint: its liquid record names redistribution method " + std::to_string(method) +
                         ", not 1, 2 or 3");
  s.method = static_cast<Redistribution>(static_cast<int>(method));
  s.water_volume = liquid.next();
  s.bonds = read_bonds(g);
  const auto pair_bodies = g.read_integers("pair_history_grains");
  const auto pair_history = unflatten(g.read_doubles("pair_history"));
  for (std::size_t k = 0; k < pair_history.size(); ++k)
    s.pair_history.push_back(
        {static_cast<Index>(pair_bodies.at(2 * k)), static_cast<Index>(pair_bodies.at(2 * k + 1)), pair_history[k]});
  const auto wall_bodies = g.read_integers("wall_history_bodies");
  const auto wall_history = unflatten(g.read_doubles("wall_history"));
  for (std::size_t k = 0; k < wall_history.size(); ++k)
    s.wall_history.push_back(
        {static_cast<Index>(wall_bodies.at(2 * k)), static_cast<Index>(wall_bodies.at(2 * k + 1)), wall_history[k]});
  return s;
}

}  // namespace pendular::store
