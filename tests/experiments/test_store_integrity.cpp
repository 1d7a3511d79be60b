#include <fcntl.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <iterator>
#include <string>

#include "experiments/orchestrator.hpp"
#include "store/case_layout.hpp"
#include "store/hdf5_file.hpp"
#include "store/safe_files.hpp"
#include "store/state_io.hpp"

using namespace pendular;

namespace {
std::filesystem::path fresh(const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / ("pendular-integrity-" + name + ".h5");
  std::filesystem::remove(path);
  return path;
}

void write_example(const std::filesystem::path& path) {
  store::File file = store::File::create(path);
  file.attribute("confining_stress_Pa", 300.0);
  file.attribute("experiment", std::string("yield-loci"));
  const store::Group series = file.create_group("series");
  series.write("tau", std::vector<double>{1.0, 2.0, 3.0}, 1, "Pa");
  series.write("pairs", std::vector<std::int64_t>{0, 1, 1, 2}, 2);
  file.close();
}

// Changes the file as an outside tool would, through HDF5 itself (so HDF5's own checks pass).
void edit(const std::filesystem::path& path, bool dataset) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(file >= 0);
  if (dataset) {
    const hid_t set = H5Dopen2(file, "/series/tau", H5P_DEFAULT);
    const double values[3] = {1.0, 2.0, 3.0000001};
    REQUIRE(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) >= 0);
    H5Dclose(set);
  } else {
    const hid_t attr = H5Aopen(file, "confining_stress_Pa", H5P_DEFAULT);
    const double value = 300.0000001;
    REQUIRE(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value) >= 0);
    H5Aclose(attr);
  }
  H5Fclose(file);
}
// Rewrites the file as a pendular of another result layout would have sealed it: layout_version set to
// `layout` (or removed when 0) and the content digest recomputed, so only the layout differs.
void reseal_with_layout(const std::filesystem::path& path, std::int64_t layout) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(file >= 0);
  REQUIRE(H5Adelete(file, "content_digest") >= 0);
  if (layout == 0) {
    REQUIRE(H5Adelete(file, "layout_version") >= 0);
  } else {
    const hid_t attr = H5Aopen(file, "layout_version", H5P_DEFAULT);
    REQUIRE(H5Awrite(attr, H5T_NATIVE_INT64, &layout) >= 0);
    H5Aclose(attr);
  }
  {
    const store::Group root(H5Gopen2(file, "/", H5P_DEFAULT), path.string(), "/");
    root.attribute("content_digest", store::content_digest(file));
  }
  H5Fclose(file);
}
}  // namespace

TEST_CASE("every file carries the result layout; a file of another layout is refused naming both", "[store]") {
  const auto path = fresh("layout");
  write_example(path);
  CHECK(store::File::open(path).integer_attribute("layout_version") == store::layout_version);
  SECTION("a file sealed before layouts were numbered") {
    reseal_with_layout(path, 0);
    CHECK_THROWS_AS(store::File::open(path), store::LayoutError);
    CHECK_THROWS_WITH(store::File::open(path),
                      Catch::Contains("written before result layouts were numbered (layout 1)") &&
                          Catch::Contains("reads layout " + std::to_string(store::layout_version)));
  }
  SECTION("a file of a later layout") {
    reseal_with_layout(path, store::layout_version + 1);
    CHECK_THROWS_WITH(store::File::open(path),
                      Catch::Contains("has result layout " + std::to_string(store::layout_version + 1)) &&
                          Catch::Contains("this pendular reads layout " + std::to_string(store::layout_version)));
  }
  SECTION("the layout's own resealing leaves an openable file (the test's edit touches nothing else)") {
    reseal_with_layout(path, store::layout_version);
    CHECK_NOTHROW(store::File::open(path));
  }
}

TEST_CASE("a file pendular wrote opens; one changed after, or never sealed, is refused by name", "[store][hostile]") {
  const auto path = fresh("sealed");
  write_example(path);
  {
    const store::File file = store::File::open(path);
    CHECK(file.open_group("series").read_doubles("tau") == std::vector<double>{1.0, 2.0, 3.0});
  }
  SECTION("the digest is the content's: the same content gives the same digest, in another file") {
    const auto twin = fresh("twin");
    write_example(twin);
    CHECK(store::File::open(path).string_attribute("content_digest") ==
          store::File::open(twin).string_attribute("content_digest"));
  }
  SECTION("a dataset edited by 1e-7 relative") {
    edit(path, true);
    CHECK_THROWS_AS(store::File::open(path), store::IntegrityError);
    CHECK_THROWS_WITH(store::File::open(path), Catch::Contains(path.string() + " has changed since pendular wrote it"));
  }
  SECTION("an attribute edited by 1e-7 relative") {
    edit(path, false);
    CHECK_THROWS_AS(store::File::open(path), store::IntegrityError);
  }
  SECTION("a file closed without sealing (a writer that stopped) has no digest") {
    const auto unsealed = fresh("unsealed");
    {
      const store::File file = store::File::create(unsealed);
      file.attribute("experiment", std::string("x"));
    }  // the destructor closes without sealing
    CHECK_THROWS_AS(store::File::open(unsealed), store::IntegrityError);
    CHECK_THROWS_WITH(store::File::open(unsealed), Catch::Contains("has no content digest"));
  }
  SECTION("create never writes over what is there, a link included") {
    const auto target = fresh("link-target");
    write_example(target);
    const auto link = fresh("link");
    std::filesystem::create_symlink(target, link);
    CHECK_THROWS_AS(store::File::create(link), store::Hdf5Error);
    CHECK_NOTHROW(store::File::open(target));  // untouched
    std::filesystem::remove(link);
  }
}

TEST_CASE("a shear checkpoint's summary and loop state are named fields that read back exactly", "[store]") {
  const auto path = fresh("case-layout");
  ShearSummary summary;
  summary.records = 41;
  summary.steps = 123457;
  summary.inertial_number = 0.1 / 3.0;
  summary.bonds_removed = 7;
  summary.rest_sigma = 300.0 + 1e-13;
  summary.rest_plane_stress = 301.25;
  summary.rest_lid_stress = 299.5;
  summary.rest_ring_stress = -1.0 / 7.0;
  summary.rest_momentum_rate_stress = 1.0 / 3.0;
  summary.relaxation_time = 0.0123;
  summary.came_to_rest = true;
  ShearProgress loop;
  loop.next_record = 2e-5 / 3.0;
  loop.next_snapshot = 3;
  loop.ring_start = Vec3(1e-9, -2e-9, 1.0 / 3.0);
  loop.start_time = 0.25;
  loop.first_step = 99999;
  {
    store::File file = store::File::create(path);
    store::write_shear_summary(file, summary);
    store::write_shear_loop(file, loop);
    file.close();
  }
  const store::File file = store::File::open(path);
  const ShearSummary back = store::read_shear_summary(file);
  CHECK(back.records == 41);
  CHECK(back.steps == 123457);
  CHECK(back.inertial_number == summary.inertial_number);  // exact: doubles are stored as they are
  CHECK(back.bonds_removed == 7);
  CHECK(back.rest_sigma == summary.rest_sigma);
  CHECK(back.rest_ring_stress == summary.rest_ring_stress);
  CHECK(back.rest_momentum_rate_stress == summary.rest_momentum_rate_stress);
  CHECK(back.came_to_rest);
  CHECK(file.open_group("summary").double_attribute("rest_lid_stress_Pa") == 299.5);
  ShearProgress loop_back;
  store::read_shear_loop(file, loop_back);
  CHECK(loop_back.next_record == loop.next_record);
  CHECK(loop_back.next_snapshot == 3);
  CHECK(loop_back.ring_start == loop.ring_start);
  CHECK(loop_back.first_step == 99999);
  // A field the file lacks is named with its group and file.
  CHECK_THROWS_WITH(file.open_group("summary").double_attribute("no_such_field"),
                    Catch::Contains("no attribute no_such_field") && Catch::Contains(path.string()));
}

// Hostile files, part two (issue 42): crafted through the HDF5 C API, most with the content digest
// recomputed afterwards, so that the readers' own checks are what stands between them and a crash.
namespace {
// Changes the file through HDF5 and, when `reseal`, records the content digest anew as pendular would.
void tamper(const std::filesystem::path& path, const std::function<void(hid_t)>& change, bool reseal = true) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(file >= 0);
  change(file);
  if (reseal) {
    REQUIRE(H5Adelete(file, "content_digest") >= 0);
    const store::Group root(H5Gopen2(file, "/", H5P_DEFAULT), path.string(), "");
    root.attribute("content_digest", store::content_digest(file));
  }
  REQUIRE(H5Fclose(file) >= 0);
}

hid_t space_of(const std::vector<hsize_t>& dims) {
  return dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(int(dims.size()), dims.data(), nullptr);
}

// The attribute `name` of `owner` (a path in the file) replaced by one of `type` and `dims`, holding `data`.
void replace_attribute(hid_t file, const char* owner, const char* name, hid_t type, const std::vector<hsize_t>& dims,
                       const void* data) {
  const hid_t object = H5Oopen(file, owner, H5P_DEFAULT);
  REQUIRE(object >= 0);
  if (H5Aexists(object, name) > 0) REQUIRE(H5Adelete(object, name) >= 0);
  const hid_t space = space_of(dims);
  const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(attr >= 0);
  REQUIRE(H5Awrite(attr, type, data) >= 0);
  H5Aclose(attr);
  H5Sclose(space);
  H5Oclose(object);
}

// The dataset at `path` replaced by one of `type` and `dims`, holding `data` (stored as given, no conversion).
void replace_dataset(hid_t file, const char* path, hid_t type, const std::vector<hsize_t>& dims, const void* data) {
  REQUIRE(H5Ldelete(file, path, H5P_DEFAULT) >= 0);
  const hid_t space = space_of(dims);
  const hid_t set = H5Dcreate2(file, path, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(set >= 0);
  REQUIRE(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0);
  H5Dclose(set);
  H5Sclose(space);
}

// The values of the dataset at `path` overwritten in place (same shape and type).
template <class T>
void overwrite(hid_t file, const std::string& path, hid_t memory_type, const std::vector<T>& values) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  REQUIRE(set >= 0);
  REQUIRE(H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
  H5Dclose(set);
}

template <class T>
std::vector<T> stored(const std::filesystem::path& path, const std::string& dataset, hid_t memory_type) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<T> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  REQUIRE(H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(file);
  return values;
}

// A message naming both the file and the object (a dataset or an attribute) it is about.
class Names : public Catch::MatcherBase<std::string> {
 public:
  Names(const std::filesystem::path& file, std::string object) : file_(file.string()), object_(std::move(object)) {}
  bool match(const std::string& message) const override {
    return message.find(file_) != std::string::npos && message.find(object_) != std::string::npos;
  }
  std::string describe() const override { return "names " + file_ + " and " + object_; }

 private:
  std::string file_, object_;
};
}  // namespace

TEST_CASE("an attribute is one value of its reader's class, else an integrity error naming file and attribute",
          "[store][hostile]") {
  const auto path = fresh("attribute-shape");
  write_example(path);
  SECTION("confining_stress_Pa stored as 5000 doubles (the digest recomputed)") {
    const std::vector<double> many(5000, 300.0);
    tamper(path,
           [&](hid_t f) { replace_attribute(f, "/", "confining_stress_Pa", H5T_NATIVE_DOUBLE, {5000}, many.data()); });
    const store::File file = store::File::open(path);
    CHECK_THROWS_AS(file.double_attribute("confining_stress_Pa"), store::IntegrityError);
    CHECK_THROWS_WITH(file.double_attribute("confining_stress_Pa"),
                      Names(path, "confining_stress_Pa") && Catch::Contains("5000 values"));
  }
  SECTION("content_digest stored as an array of three digests") {
    tamper(
        path,
        [&](hid_t f) {
          const std::string digest = store::File::open(path).string_attribute("content_digest");
          const hid_t type = H5Tcopy(H5T_C_S1);
          H5Tset_size(type, digest.size());
          const std::string three = digest + digest + digest;
          replace_attribute(f, "/", "content_digest", type, {3}, three.data());
          H5Tclose(type);
        },
        false);
    CHECK_THROWS_AS(store::File::open(path), store::IntegrityError);
    CHECK_THROWS_WITH(store::File::open(path), Names(path, "content_digest") && Catch::Contains("3 values"));
  }
  SECTION("a number where a string belongs, a string where a number belongs") {
    const double number = 1.5;
    tamper(path, [&](hid_t f) {
      replace_attribute(f, "/", "experiment", H5T_NATIVE_DOUBLE, {}, &number);
      const hid_t type = H5Tcopy(H5T_C_S1);
      H5Tset_size(type, 3);
      replace_attribute(f, "/", "confining_stress_Pa", type, {}, "300");
      H5Tclose(type);
    });
    const store::File file = store::File::open(path);
    CHECK_THROWS_WITH(file.string_attribute("experiment"),
                      Names(path, "experiment") && Catch::Contains("floating-point values, not string"));
    CHECK_THROWS_WITH(file.double_attribute("confining_stress_Pa"),
                      Names(path, "confining_stress_Pa") && Catch::Contains("string values"));
  }
  SECTION("layout_version stored as a double is not an integer") {
    const double two = double(store::layout_version);
    tamper(path, [&](hid_t f) { replace_attribute(f, "/", "layout_version", H5T_NATIVE_DOUBLE, {}, &two); });
    CHECK_THROWS_AS(store::File::open(path), store::IntegrityError);
    CHECK_THROWS_WITH(store::File::open(path), Names(path, "layout_version"));
  }
  SECTION("a one-element (1 x 1) array is one value, and an integer is a number") {
    const double value = 250.0;
    const std::int64_t count = 7;
    tamper(path, [&](hid_t f) {
      replace_attribute(f, "/", "confining_stress_Pa", H5T_NATIVE_DOUBLE, {1, 1}, &value);
      replace_attribute(f, "/", "grains", H5T_NATIVE_INT64, {}, &count);
    });
    const store::File file = store::File::open(path);
    CHECK(file.double_attribute("confining_stress_Pa") == 250.0);
    CHECK(file.double_attribute("grains") == 7.0);
    CHECK(file.integer_attribute("grains") == 7);
  }
}

TEST_CASE("a dataset is read as written: its class, rank, columns and a size its file can hold", "[store][hostile]") {
  const auto path = fresh("dataset-shape");
  write_example(path);
  SECTION("series/tau as integers") {
    const std::vector<std::int64_t> integers{1, 2, 3};
    tamper(path, [&](hid_t f) { replace_dataset(f, "/series/tau", H5T_NATIVE_INT64, {3}, integers.data()); });
    const store::File file = store::File::open(path);
    CHECK_THROWS_AS(file.open_group("series").read_doubles("tau"), store::IntegrityError);
    CHECK_THROWS_WITH(file.open_group("series").read_doubles("tau"),
                      Names(path, "series/tau") && Catch::Contains("integer values"));
  }
  SECTION("series/pairs flattened to rank 1, or given three columns") {
    const std::vector<std::int64_t> flat{0, 1, 1, 2, 2, 0};
    const bool three_columns = GENERATE(false, true);
    tamper(path, [&](hid_t f) {
      replace_dataset(f, "/series/pairs", H5T_NATIVE_INT64,
                      three_columns ? std::vector<hsize_t>{2, 3} : std::vector<hsize_t>{6}, flat.data());
    });
    const store::File file = store::File::open(path);
    CHECK_THROWS_WITH(file.open_group("series").read_integers("pairs", 2),
                      Names(path, "series/pairs") && Catch::Contains(three_columns ? "3 columns" : "rank 1"));
  }
  SECTION("a dataset declaring 2^47 doubles is refused before anything is allocated") {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hsize_t dims[1] = {hsize_t{1} << 47}, chunk[1] = {1024};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(properties, 1, chunk);  // nothing written: nothing stored, only the declared size
    const hid_t set = H5Dcreate2(file, "/series/time", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, properties, H5P_DEFAULT);
    REQUIRE(set >= 0);
    H5Dclose(set);
    H5Pclose(properties);
    H5Sclose(space);
    {
      const store::Group series(H5Gopen2(file, "/series", H5P_DEFAULT), path.string(), "/series");
      CHECK_THROWS_WITH(series.read_doubles("time"),
                        Names(path, "series/time") && Catch::Contains("more than the file"));
      CHECK_THROWS_AS(store::content_digest(file), store::IntegrityError);
    }
    H5Fclose(file);
    CHECK_THROWS_AS(store::File::open(path), store::IntegrityError);
  }
}

namespace {
store::Snapshot three_grain_snapshot() {
  store::Snapshot snap;
  snap.shear_distance = 1e-4;
  snap.position = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  snap.velocity = std::vector<double>(9, 0.0);
  snap.radius = {0.5, 0.5, 0.5};
  snap.pairs = {0, 1, 1, 2};
  snap.pair_bond_volume = {1e-12, 2e-12};
  snap.pair_gap = {1e-6, 2e-6};
  snap.pair_normal_force = {1.0, -0.5};
  snap.pair_force_on_first = std::vector<double>(6, 0.25);
  return snap;
}
}  // namespace

TEST_CASE("a snapshot's, a series' and a sample's lengths and grain indices are checked against the layout",
          "[store][hostile]") {
  const auto path = fresh("indices");
  {
    store::File file = store::File::create(path);
    store::write_snapshots(file, {three_grain_snapshot()});
    store::SeriesColumns series;
    for (int k = 0; k < 3; ++k) series.add(ShearRecord{});
    series.write(file.create_group(store::series_group));
    PreparedSample sample;
    for (int k = 0; k < 2; ++k) sample.particles.add(Vec3(k, 0, 0), 0.5, 2500.0);
    sample.bonds = {{0, 1, 1e-12}};
    store::write_prepared_sample(file, sample, 0.01, 1.0, 0.0);
    file.close();
  }
  {
    const store::File file = store::File::open(path);
    CHECK(store::read_snapshots(file).front().pairs == std::vector<std::int64_t>{0, 1, 1, 2});
    CHECK(store::read_prepared_sample(file, 2500.0).bonds.size() == 1);
  }
  SECTION("a pair naming grain 7 of 3, or grain -1") {
    const std::int64_t grain = GENERATE(7, -1);
    tamper(path, [&](hid_t f) {
      overwrite(f, "/snapshots/000/pairs", H5T_NATIVE_INT64, std::vector<std::int64_t>{0, 1, 1, grain});
    });
    const store::File file = store::File::open(path);
    CHECK_THROWS_AS(store::read_snapshots(file), store::IntegrityError);
    CHECK_THROWS_WITH(store::read_snapshots(file), Names(path, "snapshots/000/pairs") &&
                                                       Catch::Contains("grain " + std::to_string(grain) + " of 3"));
    const store::Group snap = file.open_group(store::snapshots_group).open_group("000");
    CHECK_THROWS_AS(store::read_snapshot_pairs(snap), store::IntegrityError);
  }
  SECTION("a pair column one value short of the pairs") {
    const double gap = 1e-6;
    tamper(path, [&](hid_t f) { replace_dataset(f, "/snapshots/000/pair_gap", H5T_NATIVE_DOUBLE, {1}, &gap); });
    const store::File file = store::File::open(path);
    CHECK_THROWS_WITH(store::read_snapshots(file), Names(path, "snapshots/000/pair_gap") && Catch::Contains("pairs"));
    const store::Group snap = file.open_group(store::snapshots_group).open_group("000");
    CHECK_THROWS_AS(store::read_column(snap, &store::Snapshot::pair_normal_force), store::IntegrityError);
  }
  SECTION("a series column one record short of the others") {
    const std::vector<double> two{1.0, 2.0};
    tamper(path, [&](hid_t f) { replace_dataset(f, "/series/tau", H5T_NATIVE_DOUBLE, {2}, two.data()); });
    const store::File file = store::File::open(path);
    const store::Group series = file.open_group(store::series_group);
    CHECK_THROWS_WITH(store::read_column(series, &store::SeriesColumns::shear_distance),
                      Names(path, "series/tau") && Catch::Contains("records"));
    CHECK_THROWS_AS(store::read_column(series, &store::SeriesColumns::tau), store::IntegrityError);
  }
  SECTION("a sample's bond naming grain 5 of 2") {
    tamper(path, [&](hid_t f) { overwrite(f, "/bond_pairs", H5T_NATIVE_INT64, std::vector<std::int64_t>{0, 5}); });
    const store::File file = store::File::open(path);
    CHECK_THROWS_AS(store::read_prepared_sample(file, 2500.0), store::IntegrityError);
    CHECK_THROWS_WITH(store::read_prepared_sample(file, 2500.0),
                      Names(path, "bond_pairs") && Catch::Contains("grain 5 of 2"));
  }
}

namespace {
// Three grains between two cylinders joined at a seam, with a bond and both kinds of contact history.
SimulationState small_state() {
  SimulationState s;
  for (int k = 0; k < 3; ++k) s.particles.add(Vec3(k, 0, 0), 0.5, 2500.0);
  s.reference_positions = s.particles.position;
  Wall lower, upper;
  lower.shape = upper.shape = WallShapeKind::cylinder;
  lower.seam_partner = 1;
  upper.seam_partner = 0;
  s.walls = {lower, upper};
  s.steps = 12;
  s.wet = true;
  s.bonds = {{0, 1, 1e-12}};
  s.pair_history = {{0, 2, Vec3(1e-9, 0, 0)}};
  s.wall_history = {{1, 2, Vec3(0, 1e-9, 0)}};
  return s;
}
}  // namespace

TEST_CASE("a checkpoint's state: every grain, wall, seam partner and material index within the state's own tables",
          "[store][hostile]") {
  const auto path = fresh("state");
  {
    store::File file = store::File::create(path);
    store::write_state(file.create_group("state"), small_state());
    file.close();
  }
  {
    const SimulationState back = store::read_state(store::File::open(path).open_group("state"), 2500.0, 1);
    CHECK(back.particles.size() == 3);
    CHECK(back.walls.at(0).seam_partner == 1);
    CHECK(back.wall_history.at(0).wall == 1);
    CHECK(back.steps == 12);
  }
  const auto refused = [&](const std::string& dataset, const std::string& why) {
    const store::File file = store::File::open(path);
    CHECK_THROWS_AS(store::read_state(file.open_group("state"), 2500.0, 1), store::IntegrityError);
    CHECK_THROWS_WITH(store::read_state(file.open_group("state"), 2500.0, 1),
                      Names(path, dataset) && Catch::Contains(why));
  };
  SECTION("a grain of material 3 where the table has one") {
    tamper(path, [&](hid_t f) {
      overwrite(f, "/state/material", H5T_NATIVE_INT64, std::vector<std::int64_t>{0, 0, 3});
    });
    refused("state/material", "material 3 of 1");
  }
  SECTION("a bond, a pair history and a wall history naming what is not there") {
    const int which = GENERATE(0, 1, 2);
    const char* const datasets[3] = {"state/bond_pairs", "state/pair_history_grains", "state/wall_history_bodies"};
    const std::vector<std::int64_t> values[3] = {{0, 3}, {9, 2}, {4, 2}};
    const char* const why[3] = {"grain 3 of 3", "grain 9 of 3", "wall 4 of 2"};
    tamper(path, [&](hid_t f) { overwrite(f, std::string("/") + datasets[which], H5T_NATIVE_INT64, values[which]); });
    refused(datasets[which], why[which]);
  }
  SECTION("a seam partner beyond the walls") {
    auto walls = stored<double>(path, "/state/wall_state", H5T_NATIVE_DOUBLE);
    walls[walls.size() / 2 - 1] = 5.0;  // the first wall's record ends with its seam partner
    tamper(path, [&](hid_t f) { overwrite(f, "/state/wall_state", H5T_NATIVE_DOUBLE, walls); });
    refused("state/wall_state", "[-1, 1]");
  }
  SECTION("a wall count larger than the walls' record") {
    const std::int64_t many = std::int64_t{1} << 40;
    tamper(path, [&](hid_t f) { replace_attribute(f, "/state", "walls", H5T_NATIVE_INT64, {}, &many); });
    refused("state@walls", std::to_string(many));
  }
  SECTION("grains' velocities one row short") {
    const std::vector<double> two_rows(6, 0.0);
    tamper(path, [&](hid_t f) { replace_dataset(f, "/state/velocity", H5T_NATIVE_DOUBLE, {2, 3}, two_rows.data()); });
    refused("state/velocity", "2 rows");
  }
}

TEST_CASE("a result file is opened only as a regular file; the digest walk ends on a link to a parent",
          "[store][hostile]") {
  const auto dir = std::filesystem::temp_directory_path() / "pendular-integrity-special";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  SECTION("a FIFO where a case file goes is refused at once, not waited on") {
    const auto fifo = dir / "sigma-1Pa_w-0.h5";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    auto opening = std::async(std::launch::async, [&] { store::File::open(fifo); });
    const bool returned = opening.wait_for(std::chrono::seconds(10)) == std::future_status::ready;
    if (!returned) {  // a writer lets the blocked open go on, so that the test fails instead of hanging
      const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (writer >= 0) ::close(writer);
    }
    REQUIRE(returned);
    CHECK_THROWS_AS(opening.get(), store::IntegrityError);
    CHECK_THROWS_WITH(store::File::open(fifo), Names(fifo, "not a regular file"));
  }
  SECTION("a directory, or a symbolic link to a good file") {
    const auto target = dir / "target.h5";
    write_example(target);
    std::filesystem::create_symlink(target, dir / "link.h5");
    std::filesystem::create_directory(dir / "directory.h5");
    CHECK_THROWS_WITH(store::File::open(dir / "link.h5"), Catch::Contains("is a symbolic link"));
    CHECK_THROWS_AS(store::File::open(dir / "directory.h5"), store::IntegrityError);
    CHECK_NOTHROW(store::File::open(target));
  }
  SECTION("a hard link back to the root group (legal HDF5) is walked once") {
    const auto path = dir / "loop.h5";
    write_example(path);
    tamper(path, [&](hid_t f) { REQUIRE(H5Lcreate_hard(f, "/", f, "/series/up", H5P_DEFAULT, H5P_DEFAULT) >= 0); });
    CHECK_NOTHROW(store::File::open(path));
  }
  SECTION("groups nested a hundred thousand deep are refused, not recursed into") {
    const auto path = dir / "deep.h5";
    write_example(path);
    tamper(
        path,
        [&](hid_t f) {
          hid_t group = H5Gopen2(f, "/series", H5P_DEFAULT);
          int levels = 0;
          for (; levels < 100000 && group >= 0; ++levels) {
            const hid_t inner = H5Gcreate2(group, "g", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
            H5Gclose(group);
            group = inner;
          }
          REQUIRE(group >= 0);
          H5Gclose(group);
        },
        false);
    CHECK_THROWS_WITH(store::File::open(path), Catch::Contains("nested deeper than"));
  }
  SECTION("soft and external links are refused (they lead outside the walk)") {
    const auto path = dir / "links.h5";
    write_example(path);
    const bool external = GENERATE(false, true);
    tamper(
        path,
        [&](hid_t f) {
          if (external)
            REQUIRE(H5Lcreate_external((dir / "elsewhere.h5").c_str(), "/", f, "/series/out", H5P_DEFAULT,
                                       H5P_DEFAULT) >= 0);
          else
            REQUIRE(H5Lcreate_soft("/series", f, "/series/again", H5P_DEFAULT, H5P_DEFAULT) >= 0);
        },
        false);
    CHECK_THROWS_AS(store::File::open(path), store::IntegrityError);
    CHECK_THROWS_WITH(store::File::open(path), Catch::Contains("soft or external link"));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the content digest sees datatypes and attribute shapes, and names its scheme", "[store][hostile]") {
  const auto path = fresh("digest-types");
  write_example(path);
  SECTION("series/tau re-declared big-endian with the same bytes (digest not recomputed)") {
    const auto bytes = stored<double>(path, "/series/tau", H5T_NATIVE_DOUBLE);
    tamper(
        path,
        [&](hid_t f) {
          replace_dataset(f, "/series/tau", H5T_IEEE_F64BE, {3}, bytes.data());  // stored as given: same bytes
          const hid_t set = H5Dopen2(f, "/series/tau", H5P_DEFAULT);
          const hid_t type = H5Tcopy(H5T_C_S1);
          H5Tset_size(type, 2);
          const hid_t space = H5Screate(H5S_SCALAR);
          const hid_t attr = H5Acreate2(set, "units", type, space, H5P_DEFAULT, H5P_DEFAULT);
          H5Awrite(attr, type, "Pa");
          H5Aclose(attr), H5Sclose(space), H5Tclose(type), H5Dclose(set);
        },
        false);
    CHECK_THROWS_WITH(store::File::open(path), Names(path, "has changed since pendular wrote it"));
  }
  SECTION("confining_stress_Pa re-declared as a one-element array, or layout_version as unsigned, same bytes") {
    const bool unsigned_layout = GENERATE(false, true);
    tamper(
        path,
        [&](hid_t f) {
          if (unsigned_layout) {
            const auto layout = static_cast<std::uint64_t>(store::layout_version);
            replace_attribute(f, "/", "layout_version", H5T_NATIVE_UINT64, {}, &layout);
          } else {
            const double value = 300.0;
            replace_attribute(f, "/", "confining_stress_Pa", H5T_NATIVE_DOUBLE, {1}, &value);
          }
        },
        false);
    CHECK_THROWS_WITH(store::File::open(path), Names(path, "has changed since pendular wrote it"));
  }
  SECTION("a file sealed under the first scheme (fnv1a64:) is of another scheme") {
    CHECK(store::File::open(path).string_attribute("content_digest").rfind("fnv1a64v2:", 0) == 0);
    tamper(
        path,
        [&](hid_t f) {
          const hid_t type = H5Tcopy(H5T_C_S1);
          const std::string old = "fnv1a64:0123456789abcdef";
          H5Tset_size(type, old.size());
          replace_attribute(f, "/", "content_digest", type, {}, old.data());
          H5Tclose(type);
        },
        false);
    CHECK_THROWS_AS(store::File::open(path), store::IntegrityError);
    CHECK_THROWS_WITH(store::File::open(path), Names(path, "another content digest scheme"));
  }
}

TEST_CASE("run sets aside a case and a sample that fail the readers' checks (digests recomputed) and redoes them",
          "[lab][hostile]") {
  const Manifest m = load_manifest(std::filesystem::path(PENDULAR_SOURCE_DIR) / "tests/lab/tiny-shear.yaml", "quick");
  RunOptions options;
  options.out = std::filesystem::temp_directory_path() / "pendular-integrity-run";
  std::filesystem::remove_all(options.out);
  REQUIRE(run_manifest(m, options).ran == 1);
  const auto case_path = case_file(m, expand_cases(m).at(0), options.out);
  const auto sample_path = sample_file(m, m.water_contents.at(0), options.out);
  const std::vector<double> many(5000, 300.0);
  tamper(case_path,
         [&](hid_t f) { replace_attribute(f, "/", "confining_stress_Pa", H5T_NATIVE_DOUBLE, {5000}, many.data()); });
  auto bonds = stored<std::int64_t>(sample_path, "/bond_pairs", H5T_NATIVE_INT64);
  REQUIRE_FALSE(bonds.empty());
  bonds.front() = std::int64_t{1} << 40;  // a grain far beyond the sample's
  tamper(sample_path, [&](hid_t f) { overwrite(f, "/bond_pairs", H5T_NATIVE_INT64, bonds); });
  const RunSummary again = run_manifest(m, options);
  CHECK(again.samples_prepared == 1);
  CHECK(again.ran == 1);
  CHECK(std::filesystem::exists(case_path.string() + ".rejected"));
  CHECK(std::filesystem::exists(sample_path.string() + ".rejected"));
  CHECK(store::File::open(case_path).double_attribute("confining_stress_Pa") == m.confining_stresses.at(0));
}

TEST_CASE("two writers of one file never clear each other's temporary: each has its own, the last rename wins",
          "[store][hostile]") {
  // Two `analyze` of one results directory write analysis/cases.csv at once: a temporary another
  // process holds open (here: one this test made at every name a shared NAME.partial scheme uses) is
  // left alone, and the file written is whole.
  const auto dir = std::filesystem::temp_directory_path() / ("pendular-two-writers-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto target = dir / "cases.csv";
  const auto others = dir / "cases.csv.partial";  // the other writer's, half-written
  { std::ofstream(others) << "half of the other's"; }
  store::write_file_atomically(target, "mine\n");
  CHECK(std::filesystem::exists(others));  // not cleared from under the other writer
  std::ifstream in(target);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text == "mine\n");
  // Two temporaries of the same target are two names, this process's (pid) alone, neither the other's.
  const store::Temporary a = store::create_temporary(target), b = store::create_temporary(target);
  ::close(a.descriptor);
  ::close(b.descriptor);
  CHECK(a.path != b.path);
  CHECK(a.path.filename().string().rfind("cases.csv.partial." + std::to_string(::getpid()) + ".", 0) == 0);
  // A link planted at the next name is never written through: that name is passed over.
  std::filesystem::remove(a.path);
  const std::string b_name = b.path.string();
  const auto next = std::stoul(b_name.substr(b_name.rfind('.') + 1)) + 1;
  std::filesystem::create_symlink(dir / "victim", b_name.substr(0, b_name.rfind('.') + 1) + std::to_string(next));
  CHECK_NOTHROW(store::write_file_atomically(target, "again\n"));
  CHECK_FALSE(std::filesystem::exists(dir / "victim"));
  std::size_t left = 0;  // nothing of this process's writes stays behind but what the test made
  for (const auto& e : std::filesystem::directory_iterator(dir)) left += e.path() != target;
  CHECK(left == 3);  // the other's temporary, b, and the planted link
  // A temporary of a process that is gone (killed mid-write) is cleared by the next write; a live
  // one's (b, this process's) is not.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  REQUIRE(child > 0);
  ::waitpid(child, nullptr, 0);
  const auto dead = dir / ("cases.csv.partial." + std::to_string(child) + ".7");
  { std::ofstream(dead) << "half of a killed writer's"; }
  store::write_file_atomically(target, "third\n");
  CHECK_FALSE(std::filesystem::exists(dead));
  CHECK(std::filesystem::exists(b.path));
  CHECK(std::filesystem::exists(others));
  std::filesystem::remove_all(dir);
}
