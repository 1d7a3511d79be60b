#pragma once
// Turns a results directory into verdicts against the reference values of validation/references.yaml.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/manifest.hpp"

namespace pendular {

// A measured value with a 95 % two-sided interval passes when the interval lies inside the band, fails
// when it lies wholly outside, and is unresolved when it straddles an edge; a value without one is
// compared as is (pass or fail). conflict: the paper's own numbers, of one and the same state,
// contradict the reading the check judges (references.yaml, `conflict`, with its arithmetic); counted
// apart from pass and fail, with what the band alone gives. Unresolved and not run are counted apart too.
enum class Verdict { pass, fail, unresolved, not_run, conflict };

struct CheckResult {
  std::string id, quantity, source, why, compare, measure;
  double reference = 0, tolerance = 0;
  Verdict verdict = Verdict::not_run;
  double measured = 0;
  double margin = 0;  // how far inside (> 0) or outside (< 0) the band, in the comparison's units
  // The measured value's 95 % two-sided interval (Student's t for its degrees of freedom), with how it
  // was made; without one, `uncertainty` says the value was compared as is.
  std::optional<double> low, high;
  std::string uncertainty;
  std::optional<Verdict> point_verdict;  // where there is an interval: what the value alone gives
  bool one_packing = false;              // measured on one prepared packing (each manifest prepares one)
  std::string detail;                    // what was measured from which file, or why it could not be
  // A check whose reading of the paper changed keeps the previous one for a release: what it was,
  // why it changed, and what it gives on these results.
  std::string previous_reading, changed_because;
  std::optional<Verdict> previous_verdict;
  double previous_measured = 0;
  std::string conflict;                 // the arithmetic by which the paper contradicts itself here
  std::optional<Verdict> band_verdict;  // for a conflict: what the band alone gives
  bool ci = false;                      // judged by the CI validation stage (validate --ci on the test profile)
  std::string ci_why;                   // why it is, or is not
};

// `cards`: the material cards' directory (Table II rows); `analyses`: the analysis manifests (which
// run Figs. 13 and 14 read; load_analysis_manifests). Throws config::ConfigError for a bad
// references file; a missing result or manifest is a "not run" verdict, never an error.
std::vector<CheckResult> check_results(const std::filesystem::path& results, const std::filesystem::path& references,
                                       const std::filesystem::path& cards,
                                       const std::map<std::string, AnalysisSpec>& analyses);

const char* verdict_name(Verdict verdict);
// "one packing" for a result measured on one prepared packing, else empty: said beside its verdict.
std::string packing_note(const CheckResult& check);

// `validate`'s exit status over the checks it judged, with why when it is not 0: 1 when one fails; in
// the CI stage (`ci_stage`: only the checks marked ci) also when one is unresolved or not run, since
// the stage holds the checks a tiny cell settles and one it no longer settles is a change to look at;
// 1 also when nothing was judged (no check, e.g. references.yaml marks none ci) or the directory holds
// no result file (`result_files`, count_result_files: only the checks of the cards alone could run),
// since an empty verdict is no pass; else 0.
struct ExitStatus {
  int code = 0;
  std::string why;  // empty when code is 0
};
ExitStatus verdicts_exit_status(const std::vector<CheckResult>& judged, bool ci_stage, std::size_t result_files);
// The result files (*.h5, regular files) in the experiments' folders of a results directory; the
// shared samples/ are inputs of results, not results.
std::size_t count_result_files(const std::filesystem::path& results);

}  // namespace pendular
