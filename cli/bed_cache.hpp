#pragma once
// Settled benchmark beds on disk, so repeated benchmarks do not settle again.
#include <filesystem>
#include <optional>

#include "engine/scenes/standard_bed.hpp"

namespace pendular::cli {

// Identifies a bed by every input that shapes it.
std::uint64_t bed_key(const StandardBedSpec& spec);

// Positions and radii of a settled bed, if a cache file for exactly this spec exists.
std::optional<Particles> load_bed(const std::filesystem::path& file, const StandardBedSpec& spec);
// Written to a temporary name and renamed, so a half-written file never looks finished.
void save_bed(const std::filesystem::path& file, const StandardBedSpec& spec, const Particles& particles);

}  // namespace pendular::cli
