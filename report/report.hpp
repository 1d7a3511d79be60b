#pragma once
// The reproduction report: one document (report/document.hpp) written as a Markdown page and a
// self-contained HTML page (figures embedded), with our figures beside the paper's stated values,
// Table II, the verdicts, the replication notes and the parameters the paper leaves open. Every
// figure links to the CSV it was drawn from; a figure without data is shown missing, with why.
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "config/manifest.hpp"

namespace pendular {

struct ExperimentTiming {
  std::string experiment;
  double wall_seconds = 0;
  std::size_t cases = 0, failed = 0;
};

struct ReportInputs {
  std::filesystem::path results;
  std::filesystem::path references;
  std::filesystem::path cards;
  std::string profile;
  int threads = 1;
  std::vector<ExperimentTiming> timings;
  // The run's cores: how many slots it shared among its manifests, how many were held on average
  // (slot-seconds over the wall time) and how many cores were busy (process CPU time over the wall
  // time); NaN when nothing ran (a report of stored results).
  double busy_slots = NAN, busy_cores = NAN;
  int cores_available = 0;
  std::map<std::string, AnalysisSpec> analyses;  // the analysis manifests: which runs Figs. 11-14 draw
};

struct ReportSummary {
  // unresolved: a 95 % interval across the band's edge; conflicts: with the paper's own numbers
  std::size_t passed = 0, failed = 0, unresolved = 0, not_run = 0, conflicts = 0;
  std::size_t figures = 0, missing_figures = 0;  // drawn; shown as missing, each with why
  std::filesystem::path markdown, html;
};

ReportSummary write_report(const ReportInputs& inputs);

}  // namespace pendular
