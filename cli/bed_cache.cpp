#include "cli/bed_cache.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "store/safe_files.hpp"

namespace pendular::cli {

namespace {
constexpr char magic[8] = {'P', 'E', 'N', 'D', 'B', 'E', 'D', '1'};

class Hasher {  // FNV-1a over the bytes of each value
 public:
  template <class T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes) state_ = (state_ ^ b) * 0x100000001b3ull;
  }
  std::uint64_t value() const { return state_; }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ull;
};
}  // namespace

std::uint64_t bed_key(const StandardBedSpec& spec) {
  Hasher h;
  h.add(std::uint64_t{3});  // layout and protocol version: bump when settling changes
  h.add(static_cast<std::uint64_t>(spec.particles));
  h.add(spec.box_side);
  h.add(spec.density);
  for_each_contact_value(spec.law, [&](std::string_view, double value) { h.add(value); });
  for (const auto& c : spec.mix.classes) {
    h.add(c.diameter);
    h.add(c.fraction);
  }
  h.add(static_cast<int>(spec.mix.basis));
  h.add(spec.seed);
  h.add(spec.placement_solid_fraction);
  h.add(spec.settle_time_step_fraction);
  h.add(spec.settle_drag);
  h.add(spec.settle.kinetic_energy_ratio);
  h.add(spec.time_step);
  return h.value();
}

std::optional<Particles> load_bed(const std::filesystem::path& file, const StandardBedSpec& spec,
                                  std::string* refused) {
  const auto refuse = [&](const std::string& why) -> std::optional<Particles> {
    if (refused) *refused = file.string() + ": " + why;
    return std::nullopt;
  };
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(file, ec);
  if (ec || status.type() == std::filesystem::file_type::not_found) return std::nullopt;  // none cached yet
  if (status.type() != std::filesystem::file_type::regular) return refuse("not a regular file");
  const int descriptor = ::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (descriptor < 0) return refuse(std::string("cannot open: ") + std::strerror(errno));
  struct stat info {};
  const bool regular = ::fstat(descriptor, &info) == 0 && S_ISREG(info.st_mode);
  std::string bytes;
  if (regular) {
    bytes.resize(static_cast<std::size_t>(info.st_size));
    std::size_t got = 0;
    while (got < bytes.size()) {
      const ssize_t n = ::read(descriptor, bytes.data() + got, bytes.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
    bytes.resize(got);
  }
  ::close(descriptor);
  if (!regular) return refuse("not a regular file");
  constexpr std::size_t head = 8 + 2 * sizeof(std::uint64_t);
  std::uint64_t key = 0, count = 0;
  if (bytes.size() < head || std::memcmp(bytes.data(), magic, 8) != 0) return refuse("not a bed cache (no header)");
  std::memcpy(&key, bytes.data() + 8, sizeof key);
  std::memcpy(&count, bytes.data() + 8 + sizeof key, sizeof count);
  if (key != bed_key(spec)) return refuse("the cache of another bed (its key differs)");
  if (count != spec.particles)
    return refuse("holds " + std::to_string(count) + " grains, the bed has " + std::to_string(spec.particles));
  if (bytes.size() != head + count * 4 * sizeof(double))
    return refuse(std::to_string(bytes.size()) + " bytes, " + std::to_string(count) + " grains take " +
                  std::to_string(head + count * 4 * sizeof(double)) + " (cut short or padded)");
  std::vector<double> values(count * 4);
  std::memcpy(values.data(), bytes.data() + head, values.size() * sizeof(double));
  Particles particles;
  particles.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double* row = &values[4 * i];
    if (!std::isfinite(row[0]) || !std::isfinite(row[1]) || !std::isfinite(row[2]) || !std::isfinite(row[3]) ||
        row[3] <= 0)
      return refuse("grain " + std::to_string(i) + " has a position or radius that is no grain's");
    particles.add(Vec3(row[0], row[1], row[2]), row[3], spec.density);
  }
  return particles;
}

void save_bed(const std::filesystem::path& file, const StandardBedSpec& spec, const Particles& particles) {
  std::string bytes;
  const auto append = [&](const void* data, std::size_t size) { bytes.append(static_cast<const char*>(data), size); };
  const std::uint64_t key = bed_key(spec), count = particles.size();
  append(magic, 8);
  append(&key, sizeof key);
  append(&count, sizeof count);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double row[4] = {particles.position[i].x(), particles.position[i].y(), particles.position[i].z(),
                           particles.radius[i]};
    append(row, sizeof row);
  }
  try {  // like every other file: new and exclusive, never through a link, renamed when whole
    store::write_file_atomically(file, bytes);
  } catch (const store::UnsafePath& e) {
    throw std::runtime_error(std::string("cannot write the bed cache: ") + e.what());
  }
}

}  // namespace pendular::cli
