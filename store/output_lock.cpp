#include "store/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace pendular::store {

OutputLock::OutputLock(const std::filesystem::path& directory, const std::string& command) {
  std::error_code ec;
  // A results directory is pendular's own: the root of the filesystem never is (as root, every
  // experiment would be a directory at /).
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(directory, ec);
  if (!ec && resolved == resolved.root_path())
    throw OutputError("--out " + directory.string() +
                      " is the root of the filesystem; give a directory of its own for the results");
  std::filesystem::create_directories(directory, ec);
  if (ec == std::errc::too_many_symbolic_link_levels)
    throw OutputError("--out " + directory.string() + " is a loop of symbolic links, not a directory");
  if (ec) throw OutputError("cannot create the output directory " + directory.string() + ": " + ec.message());
  const std::filesystem::path file = directory / ".pendular.lock";
  descriptor_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (descriptor_ < 0 && errno == ELOOP)
    throw OutputError(file.string() + " is a symbolic link: pendular writes nothing through links (remove it)");
  if (descriptor_ < 0)
    throw OutputError("cannot write in the output directory " + directory.string() + " (" + file.string() + ": " +
                      std::strerror(errno) + ")");
  if (::flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char holder[512] = "";
    const ssize_t n = ::pread(descriptor_, holder, sizeof holder - 1, 0);
    ::close(descriptor_);
    descriptor_ = -1;
    if (error == EWOULDBLOCK) {
      std::string who = n > 0 ? std::string(holder, std::size_t(n)) : std::string("unknown");
      while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
      throw OutputError(directory.string() + " is in use by another pendular process (" + who +
                        "); wait for it to finish or choose another --out");
    }
    throw OutputError("cannot lock " + file.string() + ": " + std::strerror(error));
  }
  // Who holds it, for the message a second process prints.
  const std::string me = "pid " + std::to_string(::getpid()) + ": " + command + "\n";
  if (::ftruncate(descriptor_, 0) != 0 || ::pwrite(descriptor_, me.data(), me.size(), 0) != ssize_t(me.size()))
    throw OutputError("cannot write in the output directory " + directory.string() + " (" + file.string() + ": " +
                      std::strerror(errno) + ")");
}

OutputLock::~OutputLock() {
  if (descriptor_ >= 0) ::close(descriptor_);  // closing releases the lock
}

}  // namespace pendular::store
