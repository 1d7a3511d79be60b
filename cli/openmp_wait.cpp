#include "cli/openmp_wait.hpp"

#include <unistd.h>

#include <cstdlib>

namespace pendular::cli {

void choose_openmp_spin(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  // libgomp reads its environment once, in its constructor, before main runs: the program starts
  // again with the variable set (the set variable keeps it from doing so twice). Should the start
  // fail, it goes on with libgomp's default, and the variable goes so as not to claim otherwise.
  if (setenv("GOMP_SPINCOUNT", default_openmp_spin_count, 0) == 0) {
    execv("/proc/self/exe", argv);
    unsetenv("GOMP_SPINCOUNT");
  }
}

std::string openmp_wait_setting() {
  if (const char* policy = std::getenv("OMP_WAIT_POLICY")) return std::string("OMP_WAIT_POLICY=") + policy;
  if (const char* spin = std::getenv("GOMP_SPINCOUNT")) return std::string("GOMP_SPINCOUNT=") + spin;
  return "libgomp's default";
}

}  // namespace pendular::cli
