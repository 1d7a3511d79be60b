#pragma once
// Subcommands of build/pendular; each registers its options and returns its exit code.
#include <CLI/CLI.hpp>
#include <cctype>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <string_view>

#include "config/config.hpp"

namespace pendular::cli {

// The whole of an option's text read as a double: its value, or which way it is not one.
struct ParsedNumber {
  enum class Problem { none, not_a_number, out_of_range } problem = Problem::none;
  double value = 0;
};
inline ParsedNumber parse_number(const std::string& input) {
  ParsedNumber out;
  std::size_t used = 0;
  try {
    out.value = std::stod(input, &used);
  } catch (const std::out_of_range&) {
    out.problem = ParsedNumber::Problem::out_of_range;
    return out;
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != input.size()) out.problem = ParsedNumber::Problem::not_a_number;
  return out;
}

// A finite number > 0; the message names the value, CLI11 prefixes the option.
inline const CLI::Validator positive_number(
    [](std::string& input) -> std::string {
      const ParsedNumber n = parse_number(input);
      if (n.problem != ParsedNumber::Problem::none) return "expected a number, got '" + input + "'";
      if (!(n.value > 0.0) || !std::isfinite(n.value)) return "must be a positive number, got " + input;
      return {};
    },
    "POSITIVE");

// Every number an option takes means something finite: NaN and infinities are refused, and so is -0
// (a sign on nothing: write 0). main() puts it on every floating-point option of every subcommand.
inline const CLI::Validator finite_number(
    [](std::string& input) -> std::string {
      const ParsedNumber n = parse_number(input);
      if (n.problem == ParsedNumber::Problem::out_of_range) return "out of the range of a double: " + input;
      if (n.problem == ParsedNumber::Problem::not_a_number) return {};  // CLI11's own conversion names it
      if (!std::isfinite(n.value)) return "must be a finite number, got " + input;
      if (n.value == 0.0 && std::signbit(n.value)) return "-0 has a sign on nothing: write 0";
      return {};
    },
    "FINITE");

// A count or seed is never negative (an unsigned option would otherwise take -1 as 2^64 - 1).
inline const CLI::Validator not_negative(
    [](std::string& input) -> std::string {
      const auto first = input.find_first_not_of(" \t");
      if (first != std::string::npos && input[first] == '-') return "must not be negative, got " + input;
      return {};
    },
    "NOT NEGATIVE");

// Puts finite_number on every floating-point option and not_negative on every unsigned one, in
// `app` and its subcommands, so that no option forgets them.
inline void refuse_meaningless_numbers(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    if (type.find("FLOAT") != std::string::npos) option->check(finite_number);
    if (type.find("UINT") != std::string::npos) option->check(not_negative);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) refuse_meaningless_numbers(*sub);
}

// A value written as the cards write it ("0.5 mm", "30deg", "72.8 mN/m") or bare in SI units, turned
// into the SI number the option holds before any other check sees it (put on with ->transform).
inline CLI::Validator in_units(config::Quantity quantity) {
  return CLI::Validator(
      [quantity](std::string& input) -> std::string {
        try {
          std::ostringstream si;
          si.precision(17);
          si << config::parse_quantity(input, quantity);
          input = si.str();
          return {};
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
      },
      "NUMBER [" + config::units_of(quantity) + "]");
}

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
