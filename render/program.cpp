#include "render/program.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace pendular::programs {

std::optional<std::filesystem::path> find_on_path(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos) return std::nullopt;
  const char* path = std::getenv("PATH");
  const std::string directories = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= directories.size()) {
    const std::size_t end = std::min(directories.find(':', start), directories.size());
    const std::string directory = directories.substr(start, end - start);
    start = end + 1;
    if (directory.empty() || directory.front() != '/') continue;  // a relative PATH entry is the caller's cwd: skip
    const std::filesystem::path candidate = std::filesystem::path(directory) / name;
    struct stat status {};
    if (::stat(candidate.c_str(), &status) == 0 && S_ISREG(status.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return std::nullopt;
}

int run(const std::vector<std::string>& arguments, const std::filesystem::path& working_directory,
        const std::filesystem::path& log_file) {
  if (arguments.empty()) throw std::invalid_argument("programs::run: no program named");
  const auto program = find_on_path(arguments.front());
  if (!program) throw std::runtime_error(arguments.front() + " was not found on PATH");
  std::vector<char*> argv;
  for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0) throw std::runtime_error("posix_spawn_file_actions_init failed");
  // In this order: the child changes directory first, so a relative log file lands there.
  int failed = posix_spawn_file_actions_addchdir_np(&actions, working_directory.c_str());
  failed = failed ? failed : posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  failed = failed ? failed
                  : posix_spawn_file_actions_addopen(&actions, 1, log_file.c_str(),
                                                     O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
  failed = failed ? failed : posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t child = 0;
  if (!failed) failed = posix_spawn(&child, program->c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed)
    throw std::runtime_error("could not start " + program->string() + " in " + working_directory.string() + ": " +
                             std::strerror(failed));
  int status = 0;
  while (::waitpid(child, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
  if (WIFSIGNALED(status))
    throw std::runtime_error(program->string() + " ended on signal " + std::to_string(WTERMSIG(status)));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace pendular::programs
