#include "render/snapshot_scene.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "store/case_layout.hpp"
#include "store/hdf5_file.hpp"

namespace pendular::store {
namespace {

std::vector<Eigen::Vector3d> vectors(const std::vector<double>& flat) {
  std::vector<Eigen::Vector3d> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return out;
}

// The series value at shear distance `at`, linearly between records.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty() || x.size() != y.size()) return 0;
  const auto it = std::lower_bound(x.begin(), x.end(), at);
  if (it == x.begin()) return y.front();
  if (it == x.end()) return y.back();
  const std::size_t k = std::size_t(it - x.begin());
  const double t = x[k] > x[k - 1] ? (at - x[k - 1]) / (x[k] - x[k - 1]) : 1.0;
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

}  // namespace

std::size_t snapshot_count(const std::filesystem::path& case_file) {
  const File h5 = store::File::open(case_file);
  if (!h5.has(snapshots_group)) return 0;
  return snapshot_count(h5.open_group(snapshots_group));
}

render::SnapshotScene load_snapshot_scene(const std::filesystem::path& case_file, long index) {
  const std::size_t count = snapshot_count(case_file);
  if (count == 0)
    throw std::runtime_error(case_file.string() + ": no snapshot stored (the manifest's record.snapshots lists none)");
  const long chosen = index < 0 ? long(count) + index : index;
  if (chosen < 0 || chosen >= long(count))
    throw std::runtime_error(fmt::format("{}: snapshot {} asked for, the file holds {} (000 to {:03d})",
                                         case_file.string(), index, count, count - 1));
  const File h5 = store::File::open(case_file);
  const Group snapshots = h5.open_group(snapshots_group);
  const Group snap = snapshots.open_group(snapshot_name(std::size_t(chosen)));
  render::SnapshotScene scene;
  scene.position = vectors(read_column(snap, &Snapshot::position));
  scene.radius = read_column(snap, &Snapshot::radius);
  const auto pairs = read_snapshot_pairs(snap);  // each grain index within the snapshot's grains
  for (std::size_t p = 0; p + 1 < pairs.size(); p += 2) scene.pairs.push_back({long(pairs[p]), long(pairs[p + 1])});
  scene.normal_force = read_column(snap, &Snapshot::pair_normal_force);
  scene.bond_volume = read_column(snap, &Snapshot::pair_bond_volume);
  for (const auto& pair : scene.pairs)
    for (const long g : pair)
      if (g < 0 || std::size_t(g) >= scene.position.size())
        throw std::runtime_error(fmt::format("{}: snapshot {:03d} names grain {} of {}", case_file.string(), chosen, g,
                                             scene.position.size()));
  scene.shear_distance = snap.double_attribute(snapshot_distance);
  const std::vector<Eigen::Vector3d> first =
      vectors(read_column(snapshots.open_group(snapshot_name(0)), &Snapshot::position));
  if (first.size() == scene.position.size()) {
    scene.displacement.resize(first.size());
    for (std::size_t i = 0; i < first.size(); ++i) scene.displacement[i] = scene.position[i] - first[i];
  }
  if (h5.has_attribute("water_content")) scene.water_content = h5.double_attribute("water_content");
  if (h5.has_attribute("case")) scene.label = h5.string_attribute("case");
  if (h5.has_attribute("cell_diameter_m")) {
    render::CellOutline cell;
    cell.radius = 0.5 * h5.double_attribute("cell_diameter_m");
    cell.lower_height = h5.double_attribute("cell_lower_height_m");
    cell.upper_ring_height = h5.double_attribute("cell_upper_ring_height_m");
    cell.ring_offset = scene.shear_distance;  // the ring moved by the shear distance
    if (h5.has(series_group)) {
      const Group series = h5.open_group(series_group);
      cell.lid_height = interpolate(read_column(series, &SeriesColumns::shear_distance),
                                    read_column(series, &SeriesColumns::lid_height), scene.shear_distance);
    }
    scene.cell = cell;
  }
  return scene;
}

}  // namespace pendular::store
