#pragma once
// The shear case file's layout, written and read in this one place: the time series and snapshots of
// a case (and of its checkpoint), the checkpoint's loop state and shear summary, and a preparation
// checkpoint's progress. Each group's names and units are listed once, in a table the writer and
// every reader use; scalar records are named attributes, never positional arrays. A change here is a
// new store::layout_version.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/scenes/shear_cell.hpp"
#include "store/hdf5_file.hpp"

namespace pendular::store {

// One double dataset of a record type's group: its name, the member holding it, values per row,
// units, and what its rows count (columns counting the same thing have as many rows). A layout is a
// table of these, which the writer and every reader go through.
template <class Record>
struct Column {
  const char* name;
  std::vector<double> Record::*values;
  std::size_t width;
  const char* units;
  const char* rows = "records";
};

// Refuses (IntegrityError naming the file and both datasets) a column of `g` with another row count
// than `rows` of the columns counting the same thing as `column`; a reader indexes one by another.
// A column the group lacks is refused by the reader that asks for it.
template <class Record>
void check_rows(const Group& g, const Column<Record>& column, std::size_t rows) {
  for (const auto& c : Record::columns())
    if (c.values != column.values && std::string(c.rows) == column.rows && g.has(c.name) &&
        g.rows(c.name, c.width) != rows)
      throw IntegrityError(g.file() + ": " + g.path() + "/" + c.name + " has " +
                           std::to_string(g.rows(c.name, c.width)) + " rows, " + g.path() + "/" + column.name + " " +
                           std::to_string(rows) + " (both count " + column.rows + ")");
}

template <class Record>
void write_columns(const Group& g, const Record& record) {
  for (const auto& c : Record::columns()) g.write(c.name, record.*c.values, c.width, c.units);
}
template <class Record>
void read_columns(const Group& g, Record& record) {
  for (const auto& c : Record::columns()) {
    record.*c.values = g.read_doubles(c.name, c.width);
    check_rows(g, c, (record.*c.values).size() / c.width);
  }
}

// The groups of a case file (and of a shear checkpoint), and a snapshot's non-column names.
inline constexpr const char* series_group = "series";
inline constexpr const char* snapshots_group = "snapshots";
inline constexpr const char* snapshot_distance = "shear_distance_m";  // attribute of each snapshot, m
inline constexpr const char* snapshot_pairs = "pairs";                // integer dataset, P x 2

// A case's group "series": one value a record (contact_stress: six).
struct SeriesColumns {
  std::vector<double> time, shear_distance, tau, sigma, lid_height, lid_stress, plane_stress, solid_fraction,
      kinetic_energy, z_contact_compressive, z_contact_tensile, z_gap, gap_bond_fraction, contact_stress;
  static const std::vector<Column<SeriesColumns>>& columns();
  void add(const ShearRecord& r);
  void write(const Group& g) const;
  void read(const Group& g);
};

// One snapshot, the group "snapshots/NNN": the grains, and the pairs that touch or hold a bond.
struct Snapshot {
  double shear_distance = 0;  // m
  std::vector<double> position, velocity, radius, pair_bond_volume, pair_gap, pair_normal_force, pair_force_on_first;
  std::vector<std::int64_t> pairs;                        // two grain indices a pair
  static const std::vector<Column<Snapshot>>& columns();  // the double columns (pairs is an integer dataset)
  void write(const Group& g) const;
  void read(const Group& g);
};

// Reads one column of a series or snapshot group by its member, with the layout's name, width and
// row count (that of the columns counting the same thing).
template <class Columns>
std::vector<double> read_column(const Group& g, std::vector<double> Columns::*member) {
  for (const auto& c : Columns::columns())
    if (c.values == member) {
      auto values = g.read_doubles(c.name, c.width);
      check_rows(g, c, values.size() / c.width);
      return values;
    }
  throw Hdf5Error("read_column: a column the layout does not list");
}

// A snapshot's pairs (P x 2 grain indices), P the pair columns' rows and each index below the grain
// columns' rows; else an IntegrityError naming the file and the dataset.
std::vector<std::int64_t> read_snapshot_pairs(const Group& snapshot);

std::string snapshot_name(std::size_t n);            // "000", "001", ...
std::size_t snapshot_count(const Group& snapshots);  // in the group "snapshots"
void write_snapshots(const Group& parent, const std::vector<Snapshot>& snapshots);
std::vector<Snapshot> read_snapshots(const Group& parent);

// A checkpoint's group "summary" and "loop" (where the shear stands), named attributes.
void write_shear_summary(const Group& parent, const ShearSummary& s);
ShearSummary read_shear_summary(const Group& parent);
void write_shear_loop(const Group& parent, const ShearProgress& p);
void read_shear_loop(const Group& parent, ShearProgress& p);  // fills next_record .. first_step

// A preparation checkpoint's group "preparation": the phase and what the finished phases reported.
void write_preparation_progress(const Group& parent, const PreparationProgress& p);
void read_preparation_progress(const Group& parent, PreparationProgress& p);  // all but the simulation

// A prepared sample's file (DIR/samples/sample-*.h5): the grains, their free liquid and bonds, and
// what the preparation reported, as named attributes. The sample's identity and the provenance are
// the caller's (experiments/sample_cache.*), which decides whether a stored sample may be reused.
inline constexpr const char* sample_identity_attribute = "sample_identity";
inline constexpr const char* preparation_wall_time_attribute = "preparation_wall_time_s";
// wall_seconds: every segment's; earlier_seconds: those before a resume (0 for one segment).
void write_prepared_sample(const File& file, const PreparedSample& s, double water_content, double wall_seconds,
                           double earlier_seconds);
PreparedSample read_prepared_sample(const File& file, double grain_density);  // kg/m^3, the card's

}  // namespace pendular::store
