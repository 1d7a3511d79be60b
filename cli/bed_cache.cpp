#include "cli/bed_cache.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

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

std::optional<Particles> load_bed(const std::filesystem::path& file, const StandardBedSpec& spec) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  char head[8];
  std::uint64_t key = 0, count = 0;
  in.read(head, 8);
  in.read(reinterpret_cast<char*>(&key), sizeof key);
  in.read(reinterpret_cast<char*>(&count), sizeof count);
  if (!in || std::memcmp(head, magic, 8) != 0 || key != bed_key(spec) || count != spec.particles) return std::nullopt;
  std::vector<double> values(count * 4);
  in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(double)));
  if (!in) return std::nullopt;
  Particles particles;
  particles.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    particles.add(Vec3(values[4 * i], values[4 * i + 1], values[4 * i + 2]), values[4 * i + 3], spec.density);
  return particles;
}

void save_bed(const std::filesystem::path& file, const StandardBedSpec& spec, const Particles& particles) {
  std::filesystem::create_directories(file.parent_path());
  const auto temporary = std::filesystem::path(file.string() + ".partial");
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write the bed cache " + temporary.string());
    const std::uint64_t key = bed_key(spec), count = particles.size();
    out.write(magic, 8);
    out.write(reinterpret_cast<const char*>(&key), sizeof key);
    out.write(reinterpret_cast<const char*>(&count), sizeof count);
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double row[4] = {particles.position[i].x(), particles.position[i].y(), particles.position[i].z(),
                             particles.radius[i]};
      out.write(reinterpret_cast<const char*>(row), sizeof row);
    }
    out.flush();
    if (!out) throw std::runtime_error("writing the bed cache " + temporary.string() + " failed (disk full?)");
  }
  std::filesystem::rename(temporary, file);
}

}  // namespace pendular::cli
