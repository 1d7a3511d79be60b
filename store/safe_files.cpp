#include "store/safe_files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace pendular::store {

void refuse_linked_directories(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> chain;
  for (std::filesystem::path p = std::filesystem::absolute(directory).lexically_normal(); !p.empty();
       p = p.parent_path()) {
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(p / ".pendular.lock", ec))) {
      for (const auto& below : chain)  // the results directory itself may be a link: the user chose it
        if (std::filesystem::is_symlink(std::filesystem::symlink_status(below, ec)))
          throw UnsafePath(below.string() + " is a symbolic link inside the results directory " + p.string() +
                           ": pendular writes nothing through links (remove it, or choose another --out)");
      return;
    }
    chain.push_back(p);
    if (p == p.root_path()) return;
  }
}

void clear_temporary(const std::filesystem::path& temporary) {
  std::error_code ec;
  std::filesystem::remove(temporary, ec);  // removes a link itself, not its target
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw UnsafePath("cannot remove the stale temporary " + temporary.string() + ": " + ec.message());
}

int create_new_file(const std::filesystem::path& file) {
  const int descriptor = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (descriptor < 0) throw UnsafePath(file.string() + ": cannot open for writing: " + std::strerror(errno));
  return descriptor;
}

Temporary create_temporary(const std::filesystem::path& target) {
  static std::atomic<unsigned long> counter{0};
  const std::string stem = target.string() + ".partial." + std::to_string(::getpid()) + ".";
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path name = stem + std::to_string(counter.fetch_add(1));
    const int descriptor = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (descriptor >= 0) return {name, descriptor};
    if (errno != EEXIST) throw UnsafePath(name.string() + ": cannot open for writing: " + std::strerror(errno));
  }
  throw UnsafePath("no free temporary name beside " + target.string() + " (" + stem + "*: 100 taken)");
}

void clear_dead_temporaries(const std::filesystem::path& target) {
  const std::string prefix = target.filename().string() + ".partial.";
  std::error_code ec;
  const auto dir = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const auto dot = rest.find('.');
    if (dot == 0 || dot == std::string::npos || rest.find_first_not_of("0123456789.") != std::string::npos) continue;
    const long pid = std::strtol(rest.substr(0, dot).c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to tell
    std::error_code ignored;
    std::filesystem::remove(entry.path(), ignored);  // a link itself, never its target
  }
}

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  std::error_code ec;
  if (!target.parent_path().empty()) {
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) throw UnsafePath("cannot create the directory " + target.parent_path().string() + ": " + ec.message());
    refuse_linked_directories(target.parent_path());
  }
  const auto [temporary, descriptor] = create_temporary(target);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(descriptor, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(descriptor);
      std::filesystem::remove(temporary, ec);
      throw UnsafePath("cannot write " + temporary.string() + ": " + why);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(descriptor) != 0 || ::close(descriptor) != 0) {
    const std::string why = std::strerror(errno);
    std::filesystem::remove(temporary, ec);
    throw UnsafePath("cannot write " + temporary.string() + ": " + why);
  }
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    std::filesystem::remove(temporary);
    throw UnsafePath("cannot rename " + temporary.string() + " to " + target.string() + ": " + ec.message());
  }
  clear_dead_temporaries(target);
}

}  // namespace pendular::store
