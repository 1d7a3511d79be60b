#pragma once
// External programs (gnuplot, ffmpeg) run from an argument vector, never through a shell: no name,
// title or path the program is handed can be read as a command.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pendular::programs {

// The program's full path found on PATH (a regular, executable file), or nothing.
std::optional<std::filesystem::path> find_on_path(const std::string& name);

// Runs arguments[0] (looked up on PATH) with its arguments in `working_directory`, standard input
// from /dev/null, standard output and error to `log_file` (created or truncated; relative paths are
// taken in the working directory). Returns the exit status; throws when it cannot be started or ends
// on a signal.
int run(const std::vector<std::string>& arguments, const std::filesystem::path& working_directory,
        const std::filesystem::path& log_file);

}  // namespace pendular::programs
