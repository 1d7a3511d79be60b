#include <hdf5.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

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
}  // namespace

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
