#pragma once
// Subcommands of build/pendular; each registers its options and returns its exit code.
#include <CLI/CLI.hpp>
#include <cmath>
#include <functional>
#include <string>

namespace pendular::cli {

// A finite number > 0; the message names the value, CLI11 prefixes the option.
inline const CLI::Validator positive_number(
    [](std::string& input) -> std::string {
      std::size_t used = 0;
      double value = 0;
      try {
        value = std::stod(input, &used);
      } catch (const std::exception&) {
        return "expected a number, got '" + input + "'";
      }
      if (used != input.size()) return "expected a number, got '" + input + "'";
      if (!(value > 0.0) || !std::isfinite(value)) return "must be a positive number, got " + input;
      return {};
    },
    "POSITIVE");

// Adds `bench` to the app; the callback stored in `run` executes it after parsing.
void register_bench(CLI::App& app, std::function<int()>& run);
void register_capillary(CLI::App& app, std::function<int()>& run);
void register_run(CLI::App& app, std::function<int()>& run);  // run and prepare
void register_theory(CLI::App& app, std::function<int()>& run);
void register_analyze(CLI::App& app, std::function<int()>& run);
void register_validate(CLI::App& app, std::function<int()>& run);
void register_reproduce(CLI::App& app, std::function<int()>& run);
void register_render(CLI::App& app, std::function<int()>& run);

}  // namespace pendular::cli
