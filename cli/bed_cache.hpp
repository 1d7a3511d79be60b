#pragma once
// Settled benchmark beds on disk, so repeated benchmarks do not settle again.
#include <filesystem>
#include <optional>
#include <string>

#include "engine/scenes/standard_bed.hpp"

namespace pendular::cli {

// Identifies a bed by every input that shapes it.
std::uint64_t bed_key(const StandardBedSpec& spec);

// Positions and radii of a settled bed, if a cache file for exactly this spec exists and is whole: a
// regular file (not a link, a directory or a device), of this spec's key and grain count, exactly the
// size they take, every grain finite with a positive radius. Else nothing, and where a file is there
// but refused, why in `refused` (the caller settles the bed again and replaces it).
std::optional<Particles> load_bed(const std::filesystem::path& file, const StandardBedSpec& spec,
                                  std::string* refused = nullptr);
// Written like every other file (store::write_file_atomically: a temporary of its own, created
// exclusively and never through a link, synced and renamed), so a half-written file never looks
// finished and a link at the name is replaced, never written through.
void save_bed(const std::filesystem::path& file, const StandardBedSpec& spec, const Particles& particles);

}  // namespace pendular::cli
