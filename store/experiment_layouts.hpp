#pragma once
// The layouts of the files the non-shear experiment kinds write, in one place with the case file's
// (store/case_layout.hpp): each a record type with its column table, written by its kind
// (experiments/kinds/) and read by validation and the report through the same table.
#include <string>
#include <vector>

#include "store/case_layout.hpp"

namespace pendular::store {

// DIR/<experiment>/curves.h5 (kind capillary-law, Fig. 8): f_c(gap) for each bridge volume.
struct CapillaryCurveTable {
  static constexpr const char* file = "curves.h5";
  double radius_1 = 0, radius_2 = 0;  // m
  std::vector<double> gap, volume, rupture_gap, f0, kappa;
  std::vector<double> force;  // N, row per volume, column per gap (negative = attractive)
  static const std::vector<Column<CapillaryCurveTable>>& columns();  // force apart: its width is the gap count
  void write(const Group& g) const;
  void read(const Group& g);
};

// DIR/<experiment>/attribution.h5 (kind bond-attribution, Fig. 16): z(w) on one dry sample.
struct AttributionTable {
  static constexpr const char* file = "attribution.h5";
  std::vector<double> water_content, coordination, bonds, lambda, largest_rupture_gap, passes;
  static const std::vector<Column<AttributionTable>>& columns();
  void write(const Group& g) const { write_columns(g, *this); }
  void read(const Group& g) { read_columns(g, *this); }
};

// DIR/<experiment>/map.h5 (kind stability): one row per run, time-step factor by method.
struct StabilityMap {
  static constexpr const char* file = "map.h5";
  std::vector<double> time_step_factor, method, verdict, tau_mean, kinetic_energy_mean, steps, wall_time;
  static const std::vector<Column<StabilityMap>>& columns();
  void write(const Group& g) const { write_columns(g, *this); }
  void read(const Group& g) { read_columns(g, *this); }
};

// DIR/<experiment>/study.h5 (kind speed-accuracy): which scene stands for which knob value, one
// group entries/NNN of named attributes each.
struct StudyEntry {
  std::size_t knob_index = 0, value_index = 0;
  std::string knob, key, value, scene;
  bool reference = false, chosen = false;
};
inline constexpr const char* study_index_file = "study.h5";
void write_study_entries(const Group& parent, const std::vector<StudyEntry>& entries);
std::vector<StudyEntry> read_study_entries(const Group& parent);

}  // namespace pendular::store
