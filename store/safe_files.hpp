#pragma once
// Writing inside a results directory without ever writing through a symbolic link: a file is
// written new under a temporary name of its own (created exclusively, never following a link) and
// renamed over NAME, which replaces a link rather than writing to its target; the directories below
// the results directory (the nearest one holding .pendular.lock) may not be links either. The
// temporary is NAME.partial.<pid>.<counter>, this process's and this write's alone: two processes
// writing the same file at once (two `analyze` of one results directory) never clear each other's
// temporary, and the last rename wins with a whole file.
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

// A new temporary beside `target`, NAME.partial.<pid>.<counter>, created exclusively and never
// through a link (a name already taken, by a planted link or a stale file, is passed over for the
// next counter; nothing is removed). Its path and a descriptor open for writing.
struct Temporary {
  std::filesystem::path path;
  int descriptor = -1;
};
Temporary create_temporary(const std::filesystem::path& target);

// Removes the temporaries of `target` (NAME.partial.<pid>.<counter>) whose process is gone (killed
// mid-write): none of a live process, this one's included, is touched.
void clear_dead_temporaries(const std::filesystem::path& target);

// Written under a temporary of its own (create_temporary), synced and renamed to target; nothing
// half-written stays behind, and a dead process's temporaries of it are cleared.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace pendular::store
