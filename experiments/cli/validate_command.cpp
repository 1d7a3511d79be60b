// `pendular validate`: verdicts for a results directory against validation/references.yaml.
#include <fmt/core.h>

#include <memory>

#include "experiments/cli/commands.hpp"
#include "validation/checker.hpp"

#ifndef PENDULAR_SOURCE_DIR
#define PENDULAR_SOURCE_DIR "."
#endif

namespace pendular::cli {

namespace {
struct ValidateOptions {
  std::string results;
  std::string references = std::string(PENDULAR_SOURCE_DIR) + "/validation/references.yaml";
  std::string cards = std::string(PENDULAR_SOURCE_DIR) + "/materials/cards";
};

int run_validate(const ValidateOptions& o) {
  const auto checks = check_results(o.results, o.references, o.cards);
  std::size_t passed = 0, failed = 0, not_run = 0;
  fmt::print("| check | verdict | measured | reference | margin | source | detail |\n| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& c : checks) {
    (c.verdict == Verdict::pass ? passed : c.verdict == Verdict::fail ? failed : not_run)++;
    const std::string reference =
        c.compare == "relative"   ? fmt::format("{:g} +- {:g} %", c.reference, 100 * c.tolerance)
        : c.compare == "absolute" ? fmt::format("{:g} +- {:g}", c.reference, c.tolerance)
        : c.compare == "below"    ? fmt::format("< {:g}", c.reference)
        : c.compare == "above"    ? fmt::format("> {:g}", c.reference)
        : c.compare == "card"     ? fmt::format("cards, {:g} %", 100 * c.tolerance)
                                  : fmt::format("rise ratio < {:.3g}", c.reference);
    if (c.verdict == Verdict::not_run)
      fmt::print("| {} | not run | | {} | | {} | {} |\n", c.id, reference, c.source, c.detail);
    else
      fmt::print("| {} | {} | {:.4g} | {} | {:+.3g} | {} | {} |\n", c.id, verdict_name(c.verdict), c.measured, reference,
                 c.margin, c.source, c.detail);
  }
  fmt::print("\nvalidate: {} passed, {} failed, {} not run\n", passed, failed, not_run);
  return failed > 0 ? 1 : 0;
}
}  // namespace

void register_validate(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Check a results directory against the paper's reference values");
  cmd->add_option("results", o->results, "Results directory (as written by run)")->required();
  cmd->add_option("--references", o->references, "Reference values (default: validation/references.yaml)")->check(CLI::ExistingFile);
  cmd->add_option("--cards", o->cards, "Material cards (default: materials/cards)")->check(CLI::ExistingDirectory);
  cmd->callback([&run, o] { run = [o] { return run_validate(*o); }; });
}

}  // namespace pendular::cli
