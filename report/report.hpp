#pragma once
// The reproduction report: one document (report/document.hpp) written as a Markdown page and a
// self-contained HTML page (figures embedded), with our figures beside the paper's stated values,
// Table II, the verdicts, the replication notes and the parameters the paper leaves open. Every
// figure links to the CSV it was drawn from; a figure without data is shown missing, with why.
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
  std::map<std::string, AnalysisSpec> analyses;  // the analysis manifests: which runs Figs. 11-14 draw
};

struct ReportSummary {
  std::size_t passed = 0, failed = 0, not_run = 0, conflicts = 0;  // conflicts: with the paper's own numbers
  std::size_t figures = 0, missing_figures = 0;                    // drawn; shown as missing, each with why
  std::filesystem::path markdown, html;
};

ReportSummary write_report(const ReportInputs& inputs);

}  // namespace pendular
