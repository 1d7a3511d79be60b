#pragma once
// Reading YAML cards and manifests strictly: unknown keys and missing keys are errors, values may
// carry units ("1.5 mm", "300 Pa") converted to SI at parse time, and every error names the file,
// the line, the key, the value and what was expected.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pendular::config {

// What a value measures; selects the units it may be written in.
enum class Quantity {
  dimensionless,
  length,
  stress,
  density,
  surface_tension,
  angle,
  time,
  velocity,
  stiffness,
  volume
};

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& key, const std::string& message)
      : std::runtime_error(format(file, line, key, message)), file_(file), line_(line), key_(key), message_(message) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based, 0 when unknown
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }  // without file, line and key

 private:
  static std::string format(const std::string& file, int line, const std::string& key, const std::string& message);
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

// "0.5 mm" -> 5e-4 for Quantity::length. Throws std::invalid_argument with what was expected.
double parse_quantity(const std::string& text, Quantity quantity);
std::string units_of(Quantity quantity);  // e.g. "m, mm, um" for messages

// The most bytes a card or manifest may have: each result file records both as text attributes,
// which HDF5 keeps under 64 KiB.
constexpr std::size_t largest_input = 32768;

// A card's or manifest's text, read once: regular files only, at most largest_input bytes.
// Throws ConfigError naming the file.
std::string read_input(const std::filesystem::path& file);

// A name that can stand as one file or directory name and nothing more: at most 100 letters, digits,
// '-', '_' or '.', not starting with '.' (so never "..", a path, a hidden file or a shell word).
bool is_plain_name(std::string_view name);

// Text as one CSV field (RFC 4180): quoted, with quotes doubled, when it holds a comma, a quote or a
// line break; as it is otherwise. A card named `beads, wet` stays one column.
std::string csv_field(std::string_view text);
// Text as a JSON string, quotes included: quote, backslash and control characters escaped.
std::string json_string(std::string_view text);

// One mapping of a YAML document. Reads keys by name, remembers which were read, and on finish()
// rejects any other key. Paths such as "grains.size_distribution" appear in messages.
class Section {
 public:
  Section(YAML::Node node, std::string file, std::string path);
  static Section load_file(const std::filesystem::path& file);
  static Section load_string(const std::string& text, const std::string& name);

  bool has(const std::string& key) const;
  double number(const std::string& key, Quantity quantity = Quantity::dimensionless);
  double number_or(const std::string& key, double fallback, Quantity quantity = Quantity::dimensionless);
  // A number or a list of numbers, as a list.
  std::vector<double> numbers(const std::string& key, Quantity quantity = Quantity::dimensionless);
  std::string text(const std::string& key);
  std::vector<std::string> strings(const std::string& key);  // a list of plain values
  std::string text_or(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed);
  std::string choice_or(const std::string& key, const std::vector<std::string>& allowed, const std::string& fallback);
  long integer(const std::string& key);
  long integer_or(const std::string& key, long fallback);
  bool flag_or(const std::string& key, bool fallback);
  Section section(const std::string& key);
  std::optional<Section> optional_section(const std::string& key);
  std::vector<Section> sections(const std::string& key);  // a list of mappings
  void finish() const;                                    // unknown keys are errors

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  YAML::Node node() const { return node_; }
  // Enforces a condition on a value that was read, with the same context as a parse error.
  // The message gets ", got '<value as written>'" when the key holds a scalar and the message does
  // not already quote it.
  void require(bool condition, const std::string& key, const std::string& message) const {
    if (!condition) fail(key, with_value(key, message));
  }

 private:
  YAML::Node child(const std::string& key);
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  int line_of(const std::string& key) const;
  std::string with_value(const std::string& key, const std::string& message) const;
  std::string scalar(const std::string& key, const YAML::Node& value);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace pendular::config
