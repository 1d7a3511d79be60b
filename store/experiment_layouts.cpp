#include "store/experiment_layouts.hpp"

namespace pendular::store {

const std::vector<Column<CapillaryCurveTable>>& CapillaryCurveTable::columns() {
  static const std::vector<Column<CapillaryCurveTable>> table = {
      {"gap", &CapillaryCurveTable::gap, 1, "m", "gaps"},
      {"volume", &CapillaryCurveTable::volume, 1, "m^3", "volumes"},
      {"rupture_gap", &CapillaryCurveTable::rupture_gap, 1, "m", "volumes"},
      {"f0", &CapillaryCurveTable::f0, 1, "N", "volumes"},
      {"kappa", &CapillaryCurveTable::kappa, 1, "N/m", "volumes"},
  };
  return table;
}

namespace {
constexpr const char* curves_force = "force";
}  // namespace

void CapillaryCurveTable::write(const Group& g) const {
  g.attribute("radius_1_m", radius_1);
  g.attribute("radius_2_m", radius_2);
  write_columns(g, *this);
  g.write(curves_force, force, gap.size(), "N (rows: volumes, columns: gaps; negative = attractive)");
}

void CapillaryCurveTable::read(const Group& g) {
  radius_1 = g.double_attribute("radius_1_m");
  radius_2 = g.double_attribute("radius_2_m");
  read_columns(g, *this);
  force = g.read_doubles(curves_force, gap.size());
  if (force.size() != volume.size() * gap.size())
    throw IntegrityError(g.file() + ": dataset " + g.path() + "/" + curves_force + " has " +
                         std::to_string(force.size()) + " values, not one per volume and gap (" +
                         std::to_string(volume.size()) + " x " + std::to_string(gap.size()) + ")");
}

const std::vector<Column<AttributionTable>>& AttributionTable::columns() {
  static const std::vector<Column<AttributionTable>> table = {
      {"water_content", &AttributionTable::water_content, 1, "1"},
      {"coordination", &AttributionTable::coordination, 1, "bonds per grain"},
      {"bonds", &AttributionTable::bonds, 1, "1"},
      {"lambda", &AttributionTable::lambda, 1, "1/m (V_b = lambda d_i d_j l_ij)"},
      {"largest_rupture_gap", &AttributionTable::largest_rupture_gap, 1, "m"},
      {"passes", &AttributionTable::passes, 1, "1"},
  };
  return table;
}

const std::vector<Column<StabilityMap>>& StabilityMap::columns() {
  static const std::vector<Column<StabilityMap>> table = {
      {"time_step_factor", &StabilityMap::time_step_factor, 1, "1 (of the guide)"},
      {"method", &StabilityMap::method, 1, "1 or 2"},
      {"class", &StabilityMap::verdict, 1, "0 stable, 1 inaccurate, 2 failed"},
      {"tau_mean", &StabilityMap::tau_mean, 1, "Pa (second half of the run; NaN when failed)"},
      {"kinetic_energy_mean", &StabilityMap::kinetic_energy_mean, 1, "J"},
      {"steps", &StabilityMap::steps, 1, "1"},
      {"wall_time", &StabilityMap::wall_time, 1, "s"},
  };
  return table;
}

namespace {
constexpr const char* study_entries = "entries";
std::int64_t integer(std::size_t n) { return static_cast<std::int64_t>(n); }
}  // namespace

void write_study_entries(const Group& parent, const std::vector<StudyEntry>& entries) {
  const Group g = parent.create_group(study_entries);
  for (std::size_t n = 0; n < entries.size(); ++n) {
    const StudyEntry& e = entries[n];
    const Group entry = g.create_group(snapshot_name(n));
    entry.attribute("knob_index", integer(e.knob_index));
    entry.attribute("knob", e.knob);
    entry.attribute("key", e.key);
    entry.attribute("value", e.value);
    entry.attribute("value_index", integer(e.value_index));
    entry.attribute("scene", e.scene);
    entry.attribute("reference", integer(e.reference ? 1 : 0));
    entry.attribute("chosen", integer(e.chosen ? 1 : 0));
  }
}

std::vector<StudyEntry> read_study_entries(const Group& parent) {
  const Group g = parent.open_group(study_entries);
  std::vector<StudyEntry> entries;
  for (std::size_t n = 0; g.has(snapshot_name(n)); ++n) {
    const Group entry = g.open_group(snapshot_name(n));
    StudyEntry& e = entries.emplace_back();
    e.knob_index = static_cast<std::size_t>(entry.integer_attribute("knob_index"));
    e.knob = entry.string_attribute("knob");
    e.key = entry.string_attribute("key");
    e.value = entry.string_attribute("value");
    e.value_index = static_cast<std::size_t>(entry.integer_attribute("value_index"));
    e.scene = entry.string_attribute("scene");
    e.reference = entry.integer_attribute("reference") != 0;
    e.chosen = entry.integer_attribute("chosen") != 0;
  }
  return entries;
}

}  // namespace pendular::store
