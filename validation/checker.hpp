#pragma once
// Turns a results directory into verdicts against the reference values of validation/references.yaml.
#include <filesystem>
#include <string>
#include <vector>

namespace pendular {

enum class Verdict { pass, fail, not_run };

struct CheckResult {
  std::string id, quantity, source, why, compare, measure;
  double reference = 0, tolerance = 0;
  Verdict verdict = Verdict::not_run;
  double measured = 0;
  double margin = 0;    // how far inside (> 0) or outside (< 0) the band, in the comparison's units
  std::string detail;   // what was measured from which file, or why it could not be
};

// `cards`: the material cards' directory (Table II rows). Throws config::ConfigError for a bad
// references file; a missing result is a "not run" verdict, never an error.
std::vector<CheckResult> check_results(const std::filesystem::path& results, const std::filesystem::path& references,
                                       const std::filesystem::path& cards);

const char* verdict_name(Verdict verdict);

}  // namespace pendular
