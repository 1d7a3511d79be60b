#pragma once
// Subcommands of build/pendular; each registers its options and returns its exit code.
#include <CLI/CLI.hpp>
#include <cctype>
#include <cmath>
#include <functional>
#include <string>
#include <string_view>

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

// A word as a POSIX shell reads it back: unchanged when it is plain, else in single quotes (a
// resume hint must work when --out holds a space or a quote).
inline std::string shell_quoted(const std::string& word) {
  bool plain = !word.empty();
  for (const char c : word)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                      std::string_view("/._-+=:,@").find(c) != std::string_view::npos);
  if (plain) return word;
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Adds `bench` to the app; the callback stored in `run` executes it after parsing.
void register_bench(CLI::App& app, std::function<int()>& run);
void register_capillary(CLI::App& app, std::function<int()>& run);
void register_run(CLI::App& app, std::function<int()>& run);  // run and prepare
void register_theory(CLI::App& app, std::function<int()>& run);
void register_analyze(CLI::App& app, std::function<int()>& run);
void register_validate(CLI::App& app, std::function<int()>& run);
void register_reproduce(CLI::App& app, std::function<int()>& run);
void register_render(CLI::App& app, std::function<int()>& run);
void register_plan(CLI::App& app, std::function<int()>& run);

}  // namespace pendular::cli
