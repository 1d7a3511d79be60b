// `pendular validate`: verdicts for a results directory against validation/references.yaml.
#include <fmt/core.h>

#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/project_root.hpp"
#include "config/manifest.hpp"
#include "store/hdf5_file.hpp"
#include "validation/checker.hpp"

namespace pendular::cli {

namespace {
struct ValidateOptions {
  std::string results;
  std::string references = (project_root() / "validation" / "references.yaml").string();
  std::string cards = (project_root() / "materials" / "cards").string();
  std::vector<std::string> manifests;  // empty: the repository's experiments/*.yaml
  bool ci = false;                     // only the checks references.yaml marks `ci: true`, each must pass
};

// "line N: stored '...', now '...'" for the first line where two texts differ.
std::string first_difference(const std::string& stored, const std::string& now) {
  std::istringstream a(stored), b(now);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "no line differs";
    if (!more_a) la = "(end)";
    if (!more_b) lb = "(end)";
    if (la != lb || !more_a || !more_b) return fmt::format("line {}: stored '{}', now '{}'", line, la, lb);
  }
}

// Result files whose recorded inputs (the resolved manifest, or for a shear case what of it shapes
// the case, and the material card's text) differ from the manifests given: results of other inputs
// must not be judged as these.
std::vector<std::string> input_mismatches(const std::filesystem::path& results, const std::vector<std::string>& given) {
  std::vector<std::string> files = given;
  if (files.empty()) {
    const auto dir = project_root() / "experiments";
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::map<std::pair<std::string, std::string>, Manifest> loaded;  // (file, profile)
  std::map<std::string, std::string> by_experiment;                // experiment -> manifest file
  for (const auto& f : files) by_experiment[load_manifest(f, "paper").experiment] = f;
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(results)) return out;
  for (const auto& dir : std::filesystem::directory_iterator(results)) {
    if (!dir.is_directory() || dir.path().filename() == "samples") continue;  // samples are shared by identity hash
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      if (entry.path().extension() != ".h5") continue;
      std::optional<store::File> opened;
      try {
        opened.emplace(store::File::open(entry.path()));
      } catch (const store::Hdf5Error& e) {  // an edited or damaged file judges nothing
        out.push_back(fmt::format("{}; `pendular run` of its manifest sets it aside and runs it again", e.what()));
        continue;
      }
      const store::File& h5 = *opened;
      if (!h5.has_attribute("experiment") || !h5.has_attribute("manifest_resolved")) continue;
      const auto it = by_experiment.find(h5.string_attribute("experiment"));
      if (it == by_experiment.end()) continue;
      const std::string profile = h5.string_attribute("profile");
      auto key = std::pair{it->second, profile};
      if (!loaded.count(key)) loaded.emplace(key, load_manifest(it->second, profile));
      const Manifest& m = loaded.at(key);
      // A shear case is judged on what shapes it (case_inputs: a manifest that differs only in
      // wording, checks or sweep lists ran the same case); any other result on the whole manifest.
      const bool shear_case = h5.has_attribute("case");
      const std::string stored =
          shear_case ? case_inputs(h5.string_attribute("manifest_resolved")) : h5.string_attribute("manifest_resolved");
      const std::string& now = shear_case ? m.case_inputs_yaml : m.resolved_yaml;
      if (stored != now)
        out.push_back(fmt::format("{} was made from other inputs than {} (profile {}): {}", entry.path().string(),
                                  it->second, profile, first_difference(stored, now)));
      else if (h5.has_attribute("material_card") && h5.string_attribute("material_card") != m.material.text)
        out.push_back(fmt::format("{} was made with another material card than {}: {}", entry.path().string(),
                                  m.material.file,
                                  first_difference(h5.string_attribute("material_card"), m.material.text)));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

int run_validate(const ValidateOptions& o) {
  const auto mismatches = input_mismatches(o.results, o.manifests);
  if (!mismatches.empty()) {
    for (const auto& m : mismatches) fmt::print(stderr, "pendular: validate: {}\n", m);
    fmt::print(stderr,
               "pendular: validate: refused: {} result file(s) above cannot be judged (damaged, of another result "
               "layout, or made from other inputs than the manifests given): rerun them, or pass the manifests they "
               "were made from (--manifest)\n",
               mismatches.size());
    return 2;
  }
  const auto checks =
      check_results(o.results, o.references, o.cards, load_analysis_manifests(project_root() / "experiments"));
  std::size_t passed = 0, failed = 0, unresolved = 0, not_run = 0, conflicts = 0;
  std::vector<CheckResult> judged;
  fmt::print(
      "| check | verdict | measured on | measured | 95 % interval | reference | margin | source | detail |\n| --- | "
      "--- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& c : checks) {
    if (o.ci && !c.ci) continue;
    judged.push_back(c);
    (c.verdict == Verdict::pass         ? passed
     : c.verdict == Verdict::fail       ? failed
     : c.verdict == Verdict::unresolved ? unresolved
     : c.verdict == Verdict::conflict   ? conflicts
                                        : not_run)++;
    const std::string reference = c.compare == "relative"
                                      ? fmt::format("{:g} +- {:g} %", c.reference, 100 * c.tolerance)
                                  : c.compare == "absolute" ? fmt::format("{:g} +- {:g}", c.reference, c.tolerance)
                                  : c.compare == "below"    ? fmt::format("< {:g}", c.reference)
                                  : c.compare == "above"    ? fmt::format("> {:g}", c.reference)
                                  : c.compare == "card"     ? fmt::format("cards, {:g} %", 100 * c.tolerance)
                                                            : fmt::format("rise ratio < {:.3g}", c.reference);
    // The interval, or why the value was compared as is; with the value alone's verdict where they differ.
    const std::string interval =
        c.low && c.high ? fmt::format("{:.4g} to {:.4g}{}", *c.low, *c.high,
                                      c.point_verdict && *c.point_verdict != c.verdict
                                          ? fmt::format(" (the value alone: {})", verdict_name(*c.point_verdict))
                                          : "")
                        : std::string("none: compared as is");
    if (c.verdict == Verdict::not_run)
      fmt::print("| {} | not run | | | | {} | | {} | {} |\n", c.id, reference, c.source, c.detail);
    else
      fmt::print("| {} | {} | {} | {:.4g} | {} | {} | {:+.3g} | {} | {} |\n", c.id, verdict_name(c.verdict),
                 packing_note(c), c.measured, interval, reference, c.margin, c.source, c.detail);
  }
  fmt::print(
      "\nvalidate: {} passed, {} failed, {} unresolved (the 95 % interval straddles the band's edge), {} not run, {} "
      "conflict with the paper's own numbers{}\n",
      passed, failed, unresolved, not_run, conflicts,
      o.ci ? " (the CI stage's checks: references.yaml, ci: true)" : "");
  // In the CI stage a check that could not run, or is unresolved, fails too; outside it both are results.
  const ExitStatus status = verdicts_exit_status(judged, o.ci, count_result_files(o.results));
  if (status.code != 0) fmt::print(stderr, "pendular: validate: exit {}: {}\n", status.code, status.why);
  return status.code;
}
}  // namespace

void register_validate(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Check a results directory against the paper's reference values");
  cmd->footer(
      "Examples (exit 0 no check fails, 1 a check fails (with --ci also one unresolved or not run), no check "
      "is judged or the directory holds no result file, 2 stale or damaged result files):\n  build/pendular validate "
      "results\n  build/pendular validate results --ci");
  cmd->add_option("results", o->results, "Results directory (as written by run)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--references", o->references, "Reference values")->check(CLI::ExistingFile);
  cmd->add_option("--cards", o->cards, "Directory of material cards")->check(CLI::ExistingDirectory);
  cmd->add_option("--manifest", o->manifests,
                  "Manifest the results must come from (repeatable; default: the repository's experiments/*.yaml); "
                  "case files of the same experiment made from other inputs are refused")
      ->check(CLI::ExistingFile);
  cmd->add_flag(
      "--ci", o->ci,
      "Judge only the checks references.yaml marks for the CI stage (ci: true), which the test profile supports; "
      "exit 1 if any fails, is unresolved or is not run");
  cmd->callback([&run, o] { run = [o] { return run_validate(*o); }; });
}

}  // namespace pendular::cli
