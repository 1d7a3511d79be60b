#pragma once
// Figures drawn with gnuplot (Debian's gnuplot-nox): each figure is a CSV per curve, a gnuplot
// script beside it, and the PNG and SVG it draws, so a reader can redraw or restyle any of them.
#include <filesystem>
#include <string>
#include <vector>

namespace pendular::plots {

struct Curve {
  std::filesystem::path data;      // CSV with a header line
  int x_column = 1, y_column = 2;  // 1-based
  std::string title;
  std::string style = "linespoints";  // gnuplot "with" clause: lines, points, linespoints
  int label_column = 0;               // > 0: a text column drawn beside each point (style "labels ...")
  int y_error_column = 0;             // > 0: the column of each y's error (style "yerrorbars" or "yerrorlines")
};

struct ReferenceLine {  // a horizontal line for a value the paper states
  double y = 0;
  std::string title;
};

struct Figure {
  std::filesystem::path output;  // without extension: .png, .svg and .gp are written
  std::string title, x_label, y_label;
  bool log_x = false;
  std::vector<Curve> curves;
  std::vector<ReferenceLine> references;
  bool log_y = false;
  bool polar = false;      // x column: angle in degrees, y column: radius
  std::string extra = {};  // further gnuplot settings, e.g. "set yrange [0.5:2.5]"
};

// Writes the script and runs gnuplot; throws with gnuplot's exit status if it fails.
void draw(const Figure& figure);

// Writes a text file under a temporary name and renames it: a file with its final name is whole.
void write_text(const std::filesystem::path& path, const std::string& text);

// Writes a CSV (header + rows) atomically.
void write_csv(const std::filesystem::path& path, const std::string& header,
               const std::vector<std::vector<double>>& rows);

}  // namespace pendular::plots
