#pragma once
// One writer per results directory. `run`, `prepare` and `reproduce` hold an advisory lock
// (flock) on DIR/.pendular.lock for their whole life; a second process pointed at the same
// directory is refused instead of writing beside the first. The kernel drops the lock when the
// holder exits, even by SIGKILL, so a crash never leaves the directory locked.
#include <filesystem>
#include <stdexcept>

namespace pendular::store {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputLock {
 public:
  // Creates `directory` if needed; throws OutputError naming the path when it cannot be created or
  // written, or when another process holds it (with that process's id and command).
  explicit OutputLock(const std::filesystem::path& directory, const std::string& command);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int descriptor_ = -1;
};

}  // namespace pendular::store
