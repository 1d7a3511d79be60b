#include "config/config.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace pendular::config {

namespace {
// Where a YAML stream stops being text YAML accepts: the first byte that is not valid UTF-8 or is a
// control character other than tab, line feed and carriage return (YAML 1.2, "printable"), as a
// 1-based line and column (in bytes). yaml-cpp reads such bytes, but writes them back as another
// document (found by the loaders' fuzzer: tests/fuzz/crashes/invalid-utf8-key.yaml).
std::optional<std::pair<std::size_t, std::size_t>> first_unprintable(const std::string& text) {
  std::size_t line = 1, line_start = 0;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const auto continuation = [&](std::size_t k, unsigned char low = 0x80, unsigned char high = 0xBF) {
    return k < text.size() && byte(k) >= low && byte(k) <= high;
  };
  for (std::size_t k = 0; k < text.size();) {
    const unsigned char c = byte(k);
    std::size_t length = 0;
    if (c < 0x80) {
      length = (c >= 0x20 && c != 0x7F) || c == '\t' || c == '\n' || c == '\r' ? 1 : 0;
    } else if (c >= 0xC2 && c <= 0xDF) {
      length = continuation(k + 1) ? 2 : 0;
    } else if (c >= 0xE0 && c <= 0xEF) {
      const unsigned char low = c == 0xE0 ? 0xA0 : 0x80, high = c == 0xED ? 0x9F : 0xBF;  // no overlong, no surrogates
      length = continuation(k + 1, low, high) && continuation(k + 2) ? 3 : 0;
    } else if (c >= 0xF0 && c <= 0xF4) {
      const unsigned char low = c == 0xF0 ? 0x90 : 0x80, high = c == 0xF4 ? 0x8F : 0xBF;  // up to U+10FFFF
      length = continuation(k + 1, low, high) && continuation(k + 2) && continuation(k + 3) ? 4 : 0;
    }
    if (length == 0) return std::pair{line, k - line_start + 1};
    if (c == '\n') ++line, line_start = k + 1;
    k += length;
  }
  return std::nullopt;
}

// Levenshtein distance, for "did you mean" hints on short keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t k = 0; k <= b.size(); ++k) row[k] = k;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t k = 1; k <= b.size(); ++k) {
      const std::size_t up = row[k];
      row[k] = std::min({row[k] + 1, row[k - 1] + 1, diagonal + (a[i - 1] == b[k - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// 1-based line of a mapping entry; a key merged in from a profile has no mark of its own, its value does.
template <class Entry>
int line_of_entry(const Entry& entry) {
  const int key_line = entry.first.Mark().line;
  return (key_line >= 0 ? key_line : entry.second.Mark().line) + 1;
}
}  // namespace

std::string ConfigError::format(const std::string& file, int line, const std::string& key, const std::string& message) {
  std::ostringstream out;
  out << file;
  if (line > 0) out << ":" << line;
  if (!key.empty()) out << ": " << key;
  out << ": " << message;
  return out.str();
}

namespace {
const std::map<Quantity, std::vector<std::pair<std::string, double>>>& unit_table() {
  static const std::map<Quantity, std::vector<std::pair<std::string, double>>> table{
      {Quantity::dimensionless, {}},
      {Quantity::length, {{"m", 1.0}, {"mm", 1e-3}, {"um", 1e-6}, {"cm", 1e-2}}},
      {Quantity::stress, {{"Pa", 1.0}, {"kPa", 1e3}}},
      {Quantity::density, {{"kg/m^3", 1.0}, {"g/cm^3", 1e3}}},
      {Quantity::surface_tension, {{"N/m", 1.0}, {"mN/m", 1e-3}}},
      {Quantity::angle, {{"rad", 1.0}, {"deg", std::numbers::pi / 180.0}}},
      {Quantity::time, {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}}},
      {Quantity::velocity, {{"m/s", 1.0}, {"mm/s", 1e-3}}},
      {Quantity::stiffness, {{"N/m", 1.0}}},
      {Quantity::volume, {{"m^3", 1.0}, {"mm^3", 1e-9}}},
  };
  return table;
}
}  // namespace

std::string units_of(Quantity quantity) {
  const auto& units = unit_table().at(quantity);
  if (units.empty()) return "no unit";
  std::string out;
  for (const auto& [name, factor] : units) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string Section::with_value(const std::string& key, const std::string& message) const {
  if (message.find(", got ") != std::string::npos || !node_.IsMap()) return message;
  const YAML::Node value = node_[key];
  if (!value || !value.IsScalar() || message.find("'" + value.Scalar() + "'") != std::string::npos) return message;
  return message + ", got '" + value.Scalar() + "'";
}

double parse_quantity(const std::string& raw, Quantity quantity) {
  std::size_t used = 0;
  double value = 0.0;
  const std::string text = raw.substr(0, raw.find_last_not_of(" \t") + 1);
  // YAML's own spellings of the non-finite values, which std::stod does not read.
  for (const char* special : {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "+.inf", "-.inf", "+.Inf", "-.Inf"})
    if (text == special) throw std::invalid_argument("expected a finite number, got '" + raw + "'");
  try {
    value = std::stod(text, &used);
  } catch (const std::out_of_range&) {  // overflow, or a subnormal std::stod will not round to zero
    throw std::invalid_argument(
        "a number a double cannot hold (its magnitude must lie between 2.2e-308 and 1.8e308, or "
        "be 0), got '" +
        raw + "'");
  } catch (const std::exception&) {
    throw std::invalid_argument(
        "expected a number" +
        std::string(quantity == Quantity::dimensionless ? "" : " with a unit (" + units_of(quantity) + ")") +
        ", got '" + raw + "'");
  }
  // std::stod accepts "nan" and "inf": a physical value never is.
  if (!std::isfinite(value)) throw std::invalid_argument("expected a finite number, got '" + raw + "'");
  std::string unit = text.substr(used);
  unit.erase(0, unit.find_first_not_of(" \t"));
  if (unit.empty()) return value;  // plain numbers are SI
  for (const auto& [name, factor] : unit_table().at(quantity))
    if (unit == name) {
      // Checked again after the unit: 1e308 kPa is finite as written and infinite in Pa.
      if (!std::isfinite(value * factor))
        throw std::invalid_argument("'" + raw + "' is beyond what a double holds in SI units (about 1.8e308)");
      return value * factor;
    }
  if (quantity == Quantity::dimensionless) throw std::invalid_argument("expected a plain number, got '" + raw + "'");
  throw std::invalid_argument("unknown unit '" + unit + "' (expected " + units_of(quantity) + ")");
}

Section::Section(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) throw ConfigError(file_, node_.Mark().line + 1, path_, "expected a mapping of keys to values");
}

std::string read_input(const std::filesystem::path& file) {
  // Regular files only, and at most largest_input bytes of them: a device (/dev/zero), a FIFO or a
  // directory would grow without end, block, or fail on the first read.
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec) {
    if (ec == std::errc::too_many_symbolic_link_levels)
      throw ConfigError(file.string(), 0, "", "a loop of symbolic links, not a YAML file");
    if (ec == std::errc::no_such_file_or_directory) throw ConfigError(file.string(), 0, "", "no such file");
    throw ConfigError(file.string(), 0, "", "cannot open the file: " + ec.message());
  }
  if (std::filesystem::is_directory(status)) throw ConfigError(file.string(), 0, "", "is a directory, not a YAML file");
  if (!std::filesystem::is_regular_file(status))
    throw ConfigError(file.string(), 0, "",
                      "not a regular file (a device, a FIFO or a socket): cards and manifests are files");
  std::string text;
  try {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw ConfigError(file.string(), 0, "", "cannot open the file");
    text.resize(largest_input + 1);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.bad()) throw ConfigError(file.string(), 0, "", "cannot read the file");
    text.resize(static_cast<std::size_t>(in.gcount()));
  } catch (const std::ios_base::failure& e) {
    throw ConfigError(file.string(), 0, "", std::string("cannot read the file: ") + e.what());
  }
  if (text.size() > largest_input)
    throw ConfigError(file.string(), 0, "",
                      "more than " + std::to_string(largest_input) +
                          " bytes: every result file records its card and manifest as text, which HDF5 keeps "
                          "under 64 KiB (the largest shipped file is under 5 KB)");
  return text;
}

Section Section::load_file(const std::filesystem::path& file) {
  return load_string(read_input(file), file.string());  // the same checks for a file as for text
}

namespace {

// The longest key a card or manifest may have. YAML allows implicit keys of up to 1024 characters,
// and a quoted key may run over several lines; yaml-cpp reads a longer one but writes it back as text
// it cannot read, and the cases' inputs are compared as written-back text (a fuzzer finding:
// tests/fuzz/crashes/long-quoted-key.yaml). No real key comes near this.
constexpr std::size_t longest_key = 200;

void refuse_long_keys(const YAML::Node& node, const std::string& name) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      if (entry.first.IsScalar() && entry.first.Scalar().size() > longest_key)
        throw ConfigError(name, entry.first.Mark().line + 1, "",
                          "a key of " + std::to_string(entry.first.Scalar().size()) + " characters (at most " +
                              std::to_string(longest_key) + "): a quote left open may have joined lines into one key");
      refuse_long_keys(entry.first, name);
      refuse_long_keys(entry.second, name);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) refuse_long_keys(item, name);
  }
}

}  // namespace

namespace {

// Bounds on a document's shape, checked on the parser's events before any node is built: aliases
// let a few bytes stand for a structure that is endless (an alias inside its own anchor) or
// exponentially large (aliases of aliases), and every later walk over the nodes would recurse or
// expand without end. The largest card or manifest is a few hundred nodes, ten levels deep.
constexpr std::size_t deepest_nesting = 64;
constexpr std::size_t most_nodes = 100000;  // counted with every alias expanded

class ShapeCheck : public YAML::EventHandler {
 public:
  explicit ShapeCheck(std::string name) : name_(std::move(name)) {}
  int documents = 0;

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents > 1)
      fail(mark, "a second YAML document ('---'): only the first would be read, so the file holds one document");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    leaf(mark, anchor, &value);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto found = anchored_size_.find(anchor);
    if (found == anchored_size_.end())
      fail(mark, "an alias ('*') inside the node it refers to: the structure would contain itself without end");
    count(mark, found->second);
    child_done(mark, nullptr);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool mapping;
    YAML::anchor_t anchor;
    std::size_t nodes_before;
    YAML::Mark mark;
    bool at_key = true;
    std::map<std::string, int> keys;  // key -> 1-based line
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    throw ConfigError(name_, mark.line + 1, "", message);
  }
  void count(const YAML::Mark& mark, std::size_t nodes) {
    nodes_ += nodes;
    if (nodes_ > most_nodes)
      fail(mark, "more than " + std::to_string(most_nodes) +
                     " values once its aliases ('*') are expanded: no card or manifest is near this size");
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* value) {
    count(mark, 1);
    if (anchor != YAML::NullAnchor) anchored_size_[anchor] = 1;
    child_done(mark, value);
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool mapping) {
    if (stack_.size() >= deepest_nesting)
      fail(mark, "nested more than " + std::to_string(deepest_nesting) +
                     " levels deep: no card or manifest is near this depth");
    count(mark, 1);
    stack_.push_back(Frame{mapping, anchor, nodes_ - 1, mark, true, {}});
  }
  void close() {
    const Frame frame = std::move(stack_.back());
    stack_.pop_back();
    if (frame.anchor != YAML::NullAnchor) anchored_size_[frame.anchor] = nodes_ - frame.nodes_before;
    child_done(frame.mark, nullptr);
  }
  // A node is complete: in a mapping it was a key or a value, in turn. A plain key seen twice is
  // refused, since yaml-cpp keeps the first and drops the second without a word.
  void child_done(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty() || !stack_.back().mapping) return;
    Frame& parent = stack_.back();
    if (parent.at_key && scalar) {
      const auto [where, inserted] = parent.keys.emplace(*scalar, mark.line + 1);
      if (!inserted)
        fail(mark, "the key '" + *scalar + "' appears twice in one mapping (first on line " +
                       std::to_string(where->second) + "): only one would be read");
    }
    parent.at_key = !parent.at_key;
  }

  std::string name_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, std::size_t> anchored_size_;  // only anchors whose node is complete
  std::size_t nodes_ = 0;
};

}  // namespace

Section Section::load_string(const std::string& text, const std::string& name) {
  if (const auto at = first_unprintable(text))
    throw ConfigError(
        name, static_cast<int>(at->first), "",
        "column " + std::to_string(at->second) + ": not UTF-8 text (an invalid byte or a control character)");
  YAML::Node root;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    ShapeCheck shape(name);
    while (parser.HandleNextDocument(shape)) {
    }
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(name, 1, "", "expected a mapping of keys to values at the top level");
  refuse_long_keys(root, name);
  return Section(root, name, "");
}

bool Section::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

int Section::line_of(const std::string& key) const {
  for (const auto& entry : node_)
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.first.Mark().line + 1;
  return node_.Mark().line + 1;
}

void Section::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(file_, line_of(key), full(key), message);
}

YAML::Node Section::child(const std::string& key) {
  read_.insert(key);
  const YAML::Node value = node_[key];
  if (!value) {
    // A sibling spelled nearly the same is most likely the key, mistyped: say so.
    std::string hint;
    if (node_.IsMap())
      for (const auto& entry : node_) {
        if (!entry.first.IsScalar()) continue;  // finish() reports it
        const std::string other = entry.first.Scalar();
        if (!read_.count(other) && edit_distance(other, key) <= 2) {
          hint = " (found '" + other + "' on line " + std::to_string(line_of_entry(entry)) + ": a misspelling?)";
          break;
        }
      }
    throw ConfigError(file_, node_.Mark().line + 1, full(key), "missing required key" + hint);
  }
  return value;
}

std::string Section::scalar(const std::string& key, const YAML::Node& value) {
  if (!value.IsScalar()) fail(key, "expected a single value");
  return value.Scalar();
}

double Section::number(const std::string& key, Quantity quantity) {
  const std::string text = scalar(key, child(key));
  try {
    return parse_quantity(text, quantity);
  } catch (const std::invalid_argument& e) {
    fail(key, e.what());
  }
}

double Section::number_or(const std::string& key, double fallback, Quantity quantity) {
  return has(key) ? number(key, quantity) : (read_.insert(key), fallback);
}

std::vector<double> Section::numbers(const std::string& key, Quantity quantity) {
  const YAML::Node value = child(key);
  std::vector<double> out;
  auto parse = [&](const YAML::Node& item) {
    if (!item.IsScalar()) fail(key, "expected numbers");
    try {
      out.push_back(parse_quantity(item.Scalar(), quantity));
    } catch (const std::invalid_argument& e) {
      throw ConfigError(file_, item.Mark().line + 1, full(key), e.what());
    }
  };
  if (value.IsSequence()) {
    for (const auto& item : value) parse(item);
  } else {
    parse(value);
  }
  if (out.empty()) fail(key, "expected at least one value");
  return out;
}

std::string Section::text(const std::string& key) { return scalar(key, child(key)); }

std::vector<std::string> Section::strings(const std::string& key) {
  const YAML::Node value = child(key);
  if (!value.IsSequence()) fail(key, "expected a list");
  std::vector<std::string> out;
  for (const auto& item : value) {
    if (!item.IsScalar())
      throw ConfigError(file_, item.Mark().line + 1, full(key), "expected plain values in the list");
    out.push_back(item.Scalar());
  }
  return out;
}

std::string Section::text_or(const std::string& key, const std::string& fallback) {
  return has(key) ? text(key) : (read_.insert(key), fallback);
}

std::string Section::choice(const std::string& key, const std::vector<std::string>& allowed) {
  const std::string value = text(key);
  for (const auto& a : allowed)
    if (value == a) return value;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "expected one of " + list + ", got '" + value + "'");
}

std::string Section::choice_or(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) {
  return has(key) ? choice(key, allowed) : (read_.insert(key), fallback);
}

long Section::integer(const std::string& key) {
  const std::string value = text(key);
  std::size_t used = 0;
  long out = 0;
  try {
    out = std::stol(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || value.empty()) fail(key, "expected a whole number, got '" + value + "'");
  return out;
}

long Section::integer_or(const std::string& key, long fallback) {
  return has(key) ? integer(key) : (read_.insert(key), fallback);
}

bool Section::flag_or(const std::string& key, bool fallback) {
  if (!has(key)) return read_.insert(key), fallback;
  const std::string value = text(key);
  if (value == "true" || value == "yes") return true;
  if (value == "false" || value == "no") return false;
  fail(key, "expected true or false, got '" + value + "'");
}

Section Section::section(const std::string& key) {
  const YAML::Node value = child(key);
  if (!value.IsMap()) fail(key, "expected a mapping of keys to values");
  return Section(value, file_, full(key));
}

std::optional<Section> Section::optional_section(const std::string& key) {
  if (!has(key)) return read_.insert(key), std::nullopt;
  return section(key);
}

std::vector<Section> Section::sections(const std::string& key) {
  const YAML::Node value = child(key);
  if (!value.IsSequence()) fail(key, "expected a list");
  std::vector<Section> out;
  std::size_t index = 0;
  for (const auto& item : value) {
    const std::string path = full(key) + "[" + std::to_string(index++) + "]";
    if (!item.IsMap()) throw ConfigError(file_, item.Mark().line + 1, path, "expected a mapping of keys to values");
    out.emplace_back(item, file_, path);
  }
  if (out.empty()) fail(key, "expected at least one entry");
  return out;
}

void Section::finish() const {
  for (const auto& entry : node_) {
    // YAML allows a list or a mapping as a key ("? [a, b]: c"); no card or manifest has one (a
    // fuzzer finding: tests/fuzz/crashes/complex-key.yaml).
    if (!entry.first.IsScalar())
      throw ConfigError(
          file_, line_of_entry(entry), path_.empty() ? "(top level)" : path_,
          std::string("keys must be plain names, got a ") + (entry.first.IsMap() ? "mapping" : "list") + " as a key");
    const std::string key = entry.first.Scalar();
    if (!read_.count(key)) throw ConfigError(file_, line_of_entry(entry), full(key), "unknown key");
  }
}

bool is_plain_name(std::string_view name) {
  if (name.empty() || name.size() > 100 || name.front() == '.') return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace pendular::config
