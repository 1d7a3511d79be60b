#pragma once
// Where the repository's own inputs (experiments/, materials/cards/, validation/references.yaml) are
// found at run time, never only where the program was built: $PENDULAR_HOME if set, else the folder
// above the program (build/pendular), else the working directory, else the source tree it was built from.
#include <filesystem>

namespace pendular::cli {

std::filesystem::path project_root();

}  // namespace pendular::cli
