#include <hdf5.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "store/case_layout.hpp"
#include "store/hdf5_file.hpp"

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
