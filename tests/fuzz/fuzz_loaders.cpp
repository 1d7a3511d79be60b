// libFuzzer target for the two YAML loaders users feed: material cards and experiment manifests.
// The contract under test: whatever the bytes, a loader returns or throws config::ConfigError (which
// the program prints as one line, exit code 2); any other exception, a crash, a hang or a sanitizer
// report is a bug. Each input is loaded as a card and as a manifest (profile quick), from a file in
// a work directory laid out like the repository, so the corpus's real manifests find their cards.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/card.hpp"
#include "config/config.hpp"
#include "config/manifest.hpp"

namespace {
std::filesystem::path input_file;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const std::filesystem::path work = std::filesystem::path(PENDULAR_FUZZ_WORK_DIR) / std::to_string(::getpid());
  std::filesystem::create_directories(work / "experiments");
  std::filesystem::create_directories(work / "materials");
  std::filesystem::copy(std::filesystem::path(PENDULAR_SOURCE_DIR) / "materials" / "cards",
                        work / "materials" / "cards",
                        std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  input_file = work / "experiments" / "input.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(input_file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)pendular::load_material_card(input_file);
  } catch (const pendular::config::ConfigError&) {
  }
  try {
    const pendular::Manifest m = pendular::load_manifest(input_file, "quick");
    (void)pendular::expand_cases(m);
  } catch (const pendular::config::ConfigError&) {
  }
  return 0;
}
