#pragma once
// Writing inside a results directory without ever writing through a symbolic link: a file is
// written new under NAME.partial (created exclusively, never following a link) and renamed over
// NAME, which replaces a link rather than writing to its target; the directories below the results
// directory (the nearest one holding .pendular.lock) may not be links either.
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace pendular::store {

class UnsafePath : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Refuses a symbolic link among `directory` and its parents up to the results directory. Outside a
// results directory (no .pendular.lock above) nothing is refused.
void refuse_linked_directories(const std::filesystem::path& directory);

// Removes whatever stands at a temporary name (a stale file or a planted link; never a link's
// target), so that it can be created new.
void clear_temporary(const std::filesystem::path& temporary);

// Creates `file` for writing, new: fails if anything (a link included) is there. A descriptor.
int create_new_file(const std::filesystem::path& file);

// target.partial written, synced and renamed to target; nothing half-written stays behind.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace pendular::store
