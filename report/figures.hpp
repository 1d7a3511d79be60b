#pragma once
// The paper's figures, one function each: the data it draws (CSVs beside the report), its curves
// and the paper's values as reference lines, and its caption, written once; or why it is missing.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/manifest.hpp"
#include "render/plots.hpp"
#include "report/document.hpp"
#include "validation/checker.hpp"
#include "validation/results_analysis.hpp"

namespace pendular::report {

struct FigureInputs {
  const std::filesystem::path& results;  // the results directory
  const std::filesystem::path& dir;      // the report's directory: CSVs, scripts and images go here
  const std::vector<ExperimentAnalysis>& analyses;
  const std::vector<CheckResult>& checks;            // the paper's values, for captions and lines
  const std::map<std::string, AnalysisSpec>& specs;  // the analysis manifests: which run a figure draws
};

// A figure before it is drawn: how the report shows it, and the gnuplot figure that draws its PNG
// (none for an OSMesa render, which its function draws, or for a missing figure).
struct PlannedFigure {
  Figure shown;
  std::optional<plots::Figure> plot;
};
// A gnuplot figure with its label, caption and data; its PNG is the plot's output + ".png".
PlannedFigure planned(plots::Figure plot, std::string label, std::string caption,
                      std::vector<std::filesystem::path> data);
PlannedFigure planned_missing(std::string label, std::string why);

// Draws every planned figure; one that gnuplot cannot draw is shown missing with gnuplot's error.
std::vector<Figure> draw_all(std::vector<PlannedFigure> figures);

// Figs. 8 to 17 in the paper's order, then the stability map: each of them, drawn or missing.
std::vector<PlannedFigure> paper_figures(const FigureInputs& in);

// The labels paper_figures gives, one per function (a function may give several figures, e.g.
// "Fig. 10(a)" and "Fig. 10(b)", each labelled from this one).
std::vector<std::string> paper_figure_labels();

}  // namespace pendular::report
