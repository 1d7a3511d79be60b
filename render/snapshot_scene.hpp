#pragma once
// Reads a stored snapshot of a case file (experiments/README.md, /snapshots/NNN) into what the
// renders draw: grains, pairs with their normal forces, and the cell at that moment.
#include <filesystem>

#include "render/scene.hpp"

namespace pendular::store {

std::size_t snapshot_count(const std::filesystem::path& case_file);

// `index` < 0 counts from the end (-1: the last). Throws std::runtime_error naming the file and what is missing.
render::SnapshotScene load_snapshot_scene(const std::filesystem::path& case_file, long index = -1);

}  // namespace pendular::store
