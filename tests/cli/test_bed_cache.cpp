// The bench's cache of settled beds (cli/bed_cache.cpp) is written like every other file and trusted
// only when whole: a damaged one, of another shape, or not a regular file is refused (issue 42).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli/bed_cache.hpp"

using namespace pendular;

namespace {
std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_all(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}
}  // namespace

TEST_CASE("a cached bed reads back as written; one damaged, of another shape or not a regular file is refused",
          "[bench][hostile]") {
  const auto dir = std::filesystem::temp_directory_path() / ("pendular-bed-cache-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  StandardBedSpec spec;
  spec.particles = 3;
  Particles bed;
  for (int i = 0; i < 3; ++i) bed.add(Vec3(0.001 * i, 0.002, 0.003 * i), 0.0005 + 0.0001 * i, spec.density);
  const auto file = dir / "bed.bin";
  cli::save_bed(file, spec, bed);
  std::string why;
  const auto loaded = cli::load_bed(file, spec, &why);
  REQUIRE(loaded);
  CHECK(why.empty());
  REQUIRE(loaded->size() == 3);
  CHECK(loaded->position[2].z() == bed.position[2].z());
  CHECK(loaded->radius[1] == bed.radius[1]);
  for (const auto& e : std::filesystem::directory_iterator(dir)) CHECK(e.path() == file);  // no temporary left
  const std::string whole = read_all(file);

  const auto refused = [&](const std::string& expected) {
    std::string reason;
    const auto got = cli::load_bed(file, spec, &reason);
    CHECK_FALSE(got);
    CHECK_THAT(reason, Catch::Contains(expected));
  };
  write_all(file, whole.substr(0, whole.size() - 1));  // cut short
  refused("cut short or padded");
  write_all(file, whole + "x");  // padded
  refused("cut short or padded");
  std::string nan_radius = whole;
  const double nan = std::nan("");
  std::memcpy(nan_radius.data() + 24 + 32 + 24, &nan, sizeof nan);  // grain 1's radius
  write_all(file, nan_radius);
  refused("grain 1");
  write_all(file, "PENDBED1");
  refused("no header");
  write_all(file, whole);
  StandardBedSpec other = spec;
  other.seed += 1;
  std::string reason;
  CHECK_FALSE(cli::load_bed(file, other, &reason));  // the cache of another bed
  CHECK_THAT(reason, Catch::Contains("key differs"));

  // Not a regular file: a link (even to a whole cache) and a directory are refused.
  std::filesystem::rename(file, dir / "elsewhere.bin");
  std::filesystem::create_symlink(dir / "elsewhere.bin", file);
  refused("not a regular file");
  // Saving replaces the link, never writes through it.
  cli::save_bed(file, spec, bed);
  CHECK_FALSE(std::filesystem::is_symlink(std::filesystem::symlink_status(file)));
  CHECK(read_all(dir / "elsewhere.bin") == whole);
  CHECK(cli::load_bed(file, spec));
  std::filesystem::remove(file);
  std::filesystem::create_directory(file);
  refused("not a regular file");
  std::filesystem::remove(file);
  CHECK_FALSE(cli::load_bed(file, spec, &reason));  // none cached: nothing refused
  std::filesystem::remove_all(dir);
}

TEST_CASE("the bed cache is written new under a temporary of its own: a link planted at NAME.partial is not followed",
          "[bench][hostile]") {
  const auto dir = std::filesystem::temp_directory_path() / ("pendular-bed-link-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_all(dir / "victim", "precious");
  const auto file = dir / "bed.bin";
  std::filesystem::create_symlink(dir / "victim", file.string() + ".partial");
  StandardBedSpec spec;
  spec.particles = 1;
  Particles bed;
  bed.add(Vec3(0, 0, 0), 0.001, spec.density);
  cli::save_bed(file, spec, bed);
  CHECK(read_all(dir / "victim") == "precious");
  CHECK(cli::load_bed(file, spec));
  std::filesystem::remove_all(dir);
}
