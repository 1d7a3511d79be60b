#include "cli/project_root.hpp"

#include <cstdlib>
#include <system_error>

#ifndef PENDULAR_SOURCE_DIR
#define PENDULAR_SOURCE_DIR "."
#endif

namespace pendular::cli {

namespace {
bool holds_inputs(const std::filesystem::path& root) {
  std::error_code ec;
  return std::filesystem::is_regular_file(root / "validation" / "references.yaml", ec) &&
         std::filesystem::is_directory(root / "experiments", ec);
}
}  // namespace

std::filesystem::path project_root() {
  if (const char* home = std::getenv("PENDULAR_HOME"); home && *home) return home;
  std::error_code ec;
  const auto program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && holds_inputs(program.parent_path().parent_path())) return program.parent_path().parent_path();
  if (holds_inputs(std::filesystem::current_path(ec))) return std::filesystem::current_path(ec);
  return PENDULAR_SOURCE_DIR;
}

}  // namespace pendular::cli
