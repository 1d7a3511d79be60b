#include "render/plots.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "render/program.hpp"
#include "store/safe_files.hpp"

namespace pendular::plots {

namespace {
// A gnuplot single-quoted string: gnuplot expands nothing inside one (no backquote command, no @macro,
// no escape); its one special character, the quote, is doubled. A control character (a newline would
// end the command) becomes a space.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

// A data file as gnuplot's plot command names it: "./" first, so a name beginning with '<' (which
// gnuplot would run as a shell pipe) or '$' (a datablock) is only ever a file in the figure's folder.
std::string data_file(const std::filesystem::path& file) { return quoted("./" + file.filename().string()); }

// One line of a script comment: no character that could start a new line of the script.
std::string comment_text(const std::string& text) {
  std::string out;
  for (char c : text) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
  return out;
}

}  // namespace

void write_text(const std::filesystem::path& path, const std::string& text) {
  try {
    store::write_file_atomically(path, text);
  } catch (const store::UnsafePath& e) {
    throw std::runtime_error(e.what());
  }
}

void write_csv(const std::filesystem::path& path, const std::string& header,
               const std::vector<std::vector<double>>& rows) {
  std::ostringstream out;
  out.precision(10);
  out << header << "\n";
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < row.size(); ++k) out << (k ? "," : "") << row[k];
    out << "\n";
  }
  write_text(path, out.str());
}

void draw(const Figure& f) {
  std::ostringstream body;
  body << "set datafile separator ','\nset key top left box opaque\nset grid\n";
  body << "set title " << quoted(f.title) << " noenhanced\nset xlabel " << quoted(f.x_label) << "\nset ylabel "
       << quoted(f.y_label) << "\n";
  if (f.log_x) body << "set logscale x\nset format x '10^{%L}'\n";
  if (f.log_y) body << "set logscale y\nset format y '10^{%L}'\n";
  if (!f.extra.empty()) body << f.extra << "\n";
  if (f.polar)
    body << "set polar\nset angles degrees\nset size square\nset grid polar 30\nunset border\nset xtics axis\nset "
            "ytics axis\n";
  body << "plot ";
  bool first = true;
  for (const auto& c : f.curves) {
    body << (first ? "" : ", \\\n     ") << data_file(c.data) << " every ::1 using " << c.x_column << ":" << c.y_column;
    if (c.y_error_column > 0) body << ":" << c.y_error_column;
    if (c.label_column > 0) body << ":(stringcolumn(" << c.label_column << "))";
    body << " with " << c.style << " title " << quoted(c.title) << " noenhanced";
    first = false;
  }
  for (const auto& r : f.references) {
    body << (first ? "" : ", \\\n     ") << r.y << " with lines dashtype 2 linewidth 2 title " << quoted(r.title)
         << " noenhanced";
    first = false;
  }
  body << "\n";
  const std::string name = f.output.filename().string();
  std::ostringstream script;
  script << "# " << comment_text(f.title) << ": run `gnuplot " << name << ".gp` in this folder to redraw.\n";
  script << "set terminal pngcairo size 900,600 enhanced font 'DejaVu Sans,11'\nset output " << quoted(name + ".png")
         << "\n"
         << body.str();
  script << "set terminal svg size 900,600 enhanced font 'DejaVu Sans,11'\nset output " << quoted(name + ".svg")
         << "\nreplot\n";
  write_text(f.output.string() + ".gp", script.str());
  // gnuplot runs in the figure's folder so the script and its CSVs refer to each other by name.
  const std::string log = name + ".gnuplot.log";
  const int status = programs::run({"gnuplot", "./" + name + ".gp"}, f.output.parent_path(), log);
  if (status != 0)
    throw std::runtime_error("gnuplot failed on " + f.output.string() + ".gp (exit " + std::to_string(status) +
                             ", see " + log + "); is gnuplot-nox installed?");
  std::filesystem::remove(f.output.parent_path() / (name + ".gnuplot.log"));
}

}  // namespace pendular::plots
