#include "report/annotations.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "validation/fits.hpp"

namespace pendular::report {

std::string num(double v, int digits) {
  std::ostringstream out;
  out.precision(digits);
  out << v;
  return out.str();
}

std::string with_error(double v, double standard_error, double dof, int digits) {
  if (!(dof > 0) || !std::isfinite(standard_error)) return num(v, digits) + " (no error)";
  return num(v, digits) + " +- " + num(t_factor_95(dof) * standard_error, 2);
}

std::string percent(double change) {
  char text[32];
  std::snprintf(text, sizeof text, std::abs(change) >= 0.1 ? "%+.0f %%" : "%+.1f %%", 100 * change);
  return text;
}

std::string signed_fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.*f", decimals, value);
  return text;
}

std::optional<double> reference_of(const std::vector<CheckResult>& checks, const std::string& id) {
  for (const auto& c : checks)
    if (c.id == id) return c.reference;
  return std::nullopt;
}

std::string paper_value(const std::vector<CheckResult>& checks, const std::string& id, const std::string& unit) {
  const auto value = reference_of(checks, id);
  return value ? num(*value, 3) + unit : std::string("?");
}

std::vector<plots::ReferenceLine> paper_lines(const std::vector<CheckResult>& checks,
                                              std::initializer_list<std::pair<const char*, const char*>> id_and_what,
                                              const std::string& unit) {
  std::vector<plots::ReferenceLine> lines;
  for (const auto& [id, what] : id_and_what)
    if (const auto value = reference_of(checks, id))
      lines.push_back({*value, std::string("paper: ") + what + " = " + num(*value, 3) + unit});
  return lines;
}

}  // namespace pendular::report
