#pragma once
// Numbers as the report prints them, and the paper's values (read from references.yaml through the
// checks, never repeated in code) as captions and reference lines.
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/plots.hpp"
#include "validation/checker.hpp"

namespace pendular::report {

// Significant digits, as a stream prints them.
std::string num(double v, int digits = 4);
// A relative change as a percentage: whole percents from 10 % up, one decimal below.
std::string percent(double change);
// "v +- h" with h the half width of the 95 % two-sided interval (Student's t at `dof` times the
// standard error), two digits; "v (no error)" where there is none (dof <= 0 or a NaN error).
std::string with_error(double v, double standard_error, double dof, int digits = 4);
// A signed value with fixed decimals.
std::string signed_fixed(double value, int decimals);

// The paper's value of a check; none when references.yaml has no such check.
std::optional<double> reference_of(const std::vector<CheckResult>& checks, const std::string& id);
// "value unit" of the paper for a caption; "?" when references.yaml has no such check.
std::string paper_value(const std::vector<CheckResult>& checks, const std::string& id, const std::string& unit = "");
// A figure's horizontal lines at the paper's values, each labelled "paper: <what> = <value>".
std::vector<plots::ReferenceLine> paper_lines(const std::vector<CheckResult>& checks,
                                              std::initializer_list<std::pair<const char*, const char*>> id_and_what,
                                              const std::string& unit = "");

}  // namespace pendular::report
