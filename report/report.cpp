#include "report/report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "render/image.hpp"
#include "render/plots.hpp"
#include "render/renders.hpp"
#include "render/snapshot_scene.hpp"
#include "report/capillary_reference.hpp"
#include "store/case_layout.hpp"
#include "store/experiment_layouts.hpp"
#include "store/hdf5_file.hpp"
#include "validation/checker.hpp"
#include "validation/cohesion_model.hpp"
#include "validation/fabric.hpp"
#include "validation/force_pdf.hpp"
#include "validation/results_analysis.hpp"
#include "validation/speed_accuracy.hpp"

namespace pendular {

namespace {

namespace fs = std::filesystem;

std::string num(double v, int digits = 4) {
  std::ostringstream out;
  out.precision(digits);
  out << v;
  return out.str();
}

// What the stored files of each experiment directory record of their own cost: the shear cases'
// wall_time_s (any depth: the study keeps a directory a scene) and, under "samples", the samples'
// preparation_wall_time_s.
struct StoredCost {
  std::size_t files = 0;
  double seconds = 0;
};

std::map<std::string, StoredCost> stored_costs(const std::filesystem::path& results) {
  std::map<std::string, StoredCost> costs;
  if (!std::filesystem::is_directory(results)) return costs;
  for (const auto& dir : std::filesystem::directory_iterator(results)) {
    if (!dir.is_directory()) continue;
    const std::string name = dir.path().filename().string();
    const char* attribute = name == "samples" ? "preparation_wall_time_s" : "wall_time_s";
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.path())) {
      if (!entry.is_regular_file() || entry.path().extension() != ".h5") continue;
      try {
        const store::File file = store::File::open(entry.path());
        if (!file.has_attribute(attribute)) continue;
        costs[name].files += 1;
        costs[name].seconds += file.double_attribute(attribute);
      } catch (const std::exception&) {
        // Not a readable result file (a checkpoint being written, a foreign file): it costs nothing here.
      }
    }
  }
  return costs;
}

std::string read_binary(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t k = 0;
  for (; k + 2 < bytes.size(); k += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[k]) << 16) | (static_cast<unsigned char>(bytes[k + 1]) << 8) |
                       static_cast<unsigned char>(bytes[k + 2]);
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], table[v & 63]};
  }
  if (k + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[k]) << 16;
    out += {table[v >> 18], table[(v >> 12) & 63], '=', '='};
  } else if (k + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[k]) << 16) | (static_cast<unsigned char>(bytes[k + 1]) << 8);
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
  }
  return out;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

// A figure of the report: where it is, what it shows, the CSVs it was drawn from.
struct ReportFigure {
  std::string paper, caption;
  fs::path png;
  std::vector<fs::path> data;
  bool has_svg = true;  // gnuplot figures; the OSMesa renders are PNG only
};

// Fig. 11: the compressive and tensile networks of a case's last snapshot in a thin vertical layer
// (two mean diameters around the cell's axis), with the bonds drawn listed beside them.
void render_fig11(const CaseStrength& c, const fs::path& dir, std::vector<ReportFigure>& figures,
                  const AnalysisSpec& spec) {
  const render::SnapshotScene scene = store::load_snapshot_scene(c.file);
  double mean_radius = 0;
  for (const double r : scene.radius) mean_radius += r;
  mean_radius /= double(std::max<std::size_t>(scene.radius.size(), 1));
  render::ViewOptions view;
  view.slab = render::Slab{0.0, 2 * spec.slab_diameters * mean_radius};
  std::vector<std::vector<double>> rows;
  for (std::size_t q = 0; q < scene.pairs.size(); ++q) {
    const auto& a = scene.position[std::size_t(scene.pairs[q][0])];
    const auto& b = scene.position[std::size_t(scene.pairs[q][1])];
    if (view.slab->contains(0.5 * (a.y() + b.y())))
      rows.push_back({a.x() * 1e3, a.z() * 1e3, b.x() * 1e3, b.z() * 1e3, scene.normal_force[q]});
  }
  const fs::path csv = dir / "fig11_slab_bonds.csv";
  plots::write_csv(csv, "x1_mm,z1_mm,x2_mm,z2_mm,normal_force_N", rows);
  const std::pair<render::NetworkKind, const char*> kinds[2] = {{render::NetworkKind::compressive, "a"},
                                                                {render::NetworkKind::tensile, "b"}};
  for (const auto& [kind, letter] : kinds) {
    render::NetworkOptions network;
    network.kind = kind;
    network.weak_fraction = spec.weak_fraction;
    render::RenderStats stats;
    const fs::path png = dir / (std::string("fig11") + letter + ".png");
    render::write_png(png, render::render_network(scene, network, view, &stats));
    const std::string what = kind == render::NetworkKind::compressive ? "Compressive" : "Tensile";
    figures.push_back({std::string("Fig. 11(") + letter + ")",
                       what + " force network of " + c.id + " at the end of shearing (" +
                           num(scene.shear_distance * 1e3, 3) + " mm), in a vertical layer " +
                           num(2e3 * spec.slab_diameters * mean_radius, 2) +
                           " mm thick around the cell's axis; bonds below " + num(spec.weak_fraction, 3) +
                           " x the mean force of their kind are left out, as the paper leaves out the weak forces (" +
                           std::to_string(stats.bonds_drawn) + " drawn, " + std::to_string(stats.bonds_left_out) +
                           " left out). Off-screen OSMesa render.",
                       png,
                       {csv},
                       false});
  }
}

// The paper's value of a check, from references.yaml (no number of the paper is repeated here).
std::optional<double> reference_of(const std::vector<CheckResult>& checks, const std::string& id) {
  for (const auto& c : checks)
    if (c.id == id) return c.reference;
  return std::nullopt;
}

// A figure's annotation line at the paper's value of a check, labelled "paper: <what> = <value>";
// none when references.yaml has no such check.
std::vector<plots::ReferenceLine> paper_lines(const std::vector<CheckResult>& checks,
                                              std::initializer_list<std::pair<const char*, const char*>> id_and_what,
                                              const std::string& unit = "") {
  std::vector<plots::ReferenceLine> lines;
  for (const auto& [id, what] : id_and_what)
    if (const auto value = reference_of(checks, id))
      lines.push_back({*value, std::string("paper: ") + what + " = " + num(*value, 3) + unit});
  return lines;
}

// "name = value" of the paper, for captions; "?" when references.yaml has no such check.
std::string paper_value(const std::vector<CheckResult>& checks, const std::string& id, const std::string& unit = "") {
  const auto value = reference_of(checks, id);
  return value ? num(*value, 3) + unit : std::string("?");
}

// Series of one case file as CSV rows: shear distance over <d>, then the given columns under their
// layout names.
using SeriesColumn = std::vector<double> store::SeriesColumns::*;
fs::path case_series_csv(const fs::path& case_file, const fs::path& out, const std::vector<SeriesColumn>& columns) {
  const store::File f = store::File::open(case_file);
  const double d = f.double_attribute("mean_diameter_m");
  const store::Group s = f.open_group(store::series_group);
  const auto distance = store::read_column(s, &store::SeriesColumns::shear_distance);
  std::vector<std::vector<double>> data;
  for (const auto& c : columns) data.push_back(store::read_column(s, c));
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < distance.size(); ++k) {
    std::vector<double> row{distance[k] / d};
    for (const auto& column : data) row.push_back(column[k]);
    rows.push_back(row);
  }
  std::string header = "shear_distance_over_d";
  for (const auto& c : columns)
    for (const auto& column : store::SeriesColumns::columns())
      if (column.values == c) header += std::string(",") + column.name;
  plots::write_csv(out, header, rows);
  return out;
}

std::vector<ReportFigure> draw_figures(const fs::path& results, const fs::path& dir,
                                       const std::vector<ExperimentAnalysis>& analyses,
                                       const std::vector<CheckResult>& checks,
                                       const std::map<std::string, AnalysisSpec>& specs) {
  std::vector<ReportFigure> figures;
  // The run an analysis manifest names; none without its manifest.
  auto pick = [&](const std::string& manifest) -> const CaseStrength* {
    const auto it = specs.find(manifest);
    return it == specs.end() ? nullptr : analysed_case(analyses, it->second);
  };
  auto analysis_of = [&](const std::string& name) -> const ExperimentAnalysis* {
    for (const auto& a : analyses)
      if (a.experiment == name) return &a;
    return nullptr;
  };
  // Fig. 8: capillary force against the gap.
  if (fs::exists(results / "capillary-law" / store::CapillaryCurveTable::file)) {
    store::CapillaryCurveTable curves;
    curves.read(store::File::open(results / "capillary-law" / store::CapillaryCurveTable::file));
    const auto &gap = curves.gap, &volume = curves.volume, &force = curves.force;
    plots::Figure fig{
        dir / "fig8", "Fig. 8: capillary force against the gap (R = 1 mm)", "gap (mm)", "f_n^c (mN)", false, {}, {}};
    ReportFigure rf{"Fig. 8",
                    "Eq. cohesion-law for increasing bridge volumes; each curve stops at its rupture distance.",
                    dir / "fig8.png",
                    {}};
    for (std::size_t v = 0; v < volume.size(); ++v) {
      std::vector<std::vector<double>> rows;
      for (std::size_t k = 0; k < gap.size(); ++k)
        if (force[v * gap.size() + k] != 0.0) rows.push_back({gap[k] * 1e3, force[v * gap.size() + k] * 1e3});
      const fs::path csv = dir / ("fig8_volume" + std::to_string(v) + ".csv");
      plots::write_csv(csv, "gap_mm,force_mN", rows);
      fig.curves.push_back({csv, 1, 2, "V_b = " + num(volume[v] * 1e9, 3) + " mm^3", "lines"});
      rf.data.push_back(csv);
    }
    plots::draw(fig);
    figures.push_back(rf);
  }
  // Fig. 9 and Fig. 17: tau against the shear distance.
  const std::string fig9_caption =
      "tau against delta_l / <d> at 300 Pa, dry and wet (paper: common initial rise to about " +
      paper_value(checks, "fig9.common_rise", " Pa") + ", steady state by <d>, no wet peak).";
  for (const auto& [name, paper, caption] :
       {std::tuple{"stress-strain", "Fig. 9", fig9_caption},
        std::tuple{
            "half-bonds", "Fig. 17",
            std::string("tau against delta_l / <d>: dry, wet, and wet with half the bonds removed (method 2).")}}) {
    const ExperimentAnalysis* a = analysis_of(name);
    if (!a || a->cases.empty()) continue;
    plots::Figure fig{dir / (name == std::string("stress-strain") ? "fig9" : "fig17"),
                      std::string(paper) + ": shear stress against shear distance",
                      "delta_l / <d>",
                      "tau (Pa)",
                      false,
                      {},
                      {}};
    ReportFigure rf{paper, caption, fig.output.string() + ".png", {}};
    for (const auto& c : a->cases) {
      const fs::path csv =
          case_series_csv(c.file, fig.output.string() + "_" + c.id + ".csv", {&store::SeriesColumns::tau});
      fig.curves.push_back({csv, 1, 2, c.id, "lines"});
      rf.data.push_back(csv);
    }
    if (name == std::string("stress-strain"))
      fig.references = paper_lines(checks, {{"fig9.common_rise", "end of the initial rise"}}, " Pa");
    plots::draw(fig);
    figures.push_back(rf);
  }
  // Fig. 10: yield loci and c(w).
  if (const ExperimentAnalysis* a = analysis_of("yield-loci"); a && !a->cohesion.empty()) {
    plots::Figure loci{dir / "fig10a", "Fig. 10(a): yield loci", "sigma (Pa)", "tau_m (Pa)", false, {}, {}};
    ReportFigure ra{
        "Fig. 10(a)",
        "Steady shear strength against the normal stress at the walls, one line per water content (least squares; "
        "the paper's slope mu = " +
            paper_value(checks, "fig10.mu") + ").",
        dir / "fig10a.png",
        {}};
    for (const auto& p : a->cohesion) {
      std::vector<std::vector<double>> rows;
      for (const auto& c : a->cases)
        if (c.water_content == p.water_content && c.method == p.method)
          rows.push_back({c.sigma, c.tau.mean, c.tau.standard_deviation});
      const fs::path csv = dir / ("fig10a_w" + num(p.water_content) + ".csv");
      plots::write_csv(csv, "sigma_Pa,tau_m_Pa,tau_sd_Pa", rows);
      const fs::path line = dir / ("fig10a_w" + num(p.water_content) + "_fit.csv");
      plots::write_csv(
          line, "sigma_Pa,tau_fit_Pa",
          {{0.0, p.fit.intercept}, {rows.back()[0] * 1.1, p.fit.intercept + p.fit.slope * rows.back()[0] * 1.1}});
      loci.curves.push_back({csv, 1, 2, "w = " + num(p.water_content), "points pointsize 1.5"});
      loci.curves.push_back(
          {line, 1, 2, "fit: mu = " + num(p.fit.slope, 3) + ", c = " + num(p.fit.intercept, 3) + " Pa", "lines"});
      ra.data.push_back(csv);
    }
    // The paper's slope, as the dry locus it implies (tau = mu sigma, no cohesion without liquid).
    if (const auto mu = reference_of(checks, "fig10.mu")) {
      double widest = 0;
      for (const auto& c : a->cases) widest = std::max(widest, c.sigma);
      const fs::path line = dir / "fig10a_paper_slope.csv";
      plots::write_csv(line, "sigma_Pa,tau_Pa", {{0.0, 0.0}, {widest * 1.1, *mu * widest * 1.1}});
      loci.curves.push_back({line, 1, 2, "paper: mu = " + num(*mu, 3) + " (a dry locus through 0)",
                             "lines dashtype 2 linewidth 2 linecolor rgb 'black'"});
      ra.data.push_back(line);
    }
    plots::draw(loci);
    figures.push_back(ra);
    std::vector<std::vector<double>> rows;
    for (const auto& p : a->cohesion)
      rows.push_back({p.water_content, p.fit.intercept, p.fit.intercept_error, p.load_fit.intercept,
                      p.load_fit.intercept_error, p.fit.slope, p.load_fit.slope});
    const fs::path csv = dir / "fig10b.csv";
    plots::write_csv(csv, "water_content,c_Pa,c_error_Pa,c_load_only_Pa,c_load_only_error_Pa,mu,mu_load_only", rows);
    plots::Figure cw{dir / "fig10b",
                     "Fig. 10(b): Coulomb cohesion against water content",
                     "w",
                     "c (Pa)",
                     true,
                     {{csv, 1, 2, "c(w), sigma at the shear plane (N/S + weight above / S; the checks')",
                       "linespoints pointsize 1.5"},
                      {csv, 1, 4, "c(w), sigma = N/S (the load on top alone)", "linespoints pointsize 1.2 dashtype 3"}},
                     paper_lines(checks, {{"fig10.c_m", "c_m"}}, " Pa")};
    plots::draw(cw);
    figures.push_back({"Fig. 10(b)",
                       "Coulomb cohesion c(w); the paper saturates at c_m = " +
                           paper_value(checks, "fig10.c_m", " Pa") + " by w_m < " + paper_value(checks, "fig10.w_m") +
                           " (check fig10.w_m). Two readings of sigma: "
                           "the experiments' N/S + rho g h (at the shear plane, which the checks use, since Table II "
                           "judges simulations and experiments by one model) and N/S alone (the paper's words for its "
                           "simulations, a constant load on top); they differ by about mu times the weight above the "
                           "plane over S. Both fits are in fig10b.csv and in `pendular analyze`.",
                       dir / "fig10b.png",
                       {csv}});
    // Fig. 13: the normal force distribution of the last snapshot, on three scales.
    if (const CaseStrength* c = pick("force-pdf")) {
      const SnapshotForces s = last_snapshot_forces(c->file);
      if (s.normal_force.size() >= 100) {
        double mean = 0, lowest = 0, highest = 0;
        for (double f : s.normal_force) mean += f, lowest = std::min(lowest, f), highest = std::max(highest, f);
        mean /= static_cast<double>(s.normal_force.size());
        const Histogram linear = force_histogram(s.normal_force, mean, lowest / mean, highest / mean, 40, false);
        const Histogram logarithmic =
            force_histogram(s.normal_force, mean, 0.01, std::max(1.1, highest / mean), 30, true);
        std::vector<std::vector<double>> pdf_rows, log_rows;
        for (std::size_t k = 0; k < linear.center.size(); ++k)
          if (linear.count[k] > 0) pdf_rows.push_back({linear.center[k], linear.density[k]});
        for (std::size_t k = 0; k < logarithmic.center.size(); ++k)
          if (logarithmic.count[k] > 0) log_rows.push_back({logarithmic.center[k], logarithmic.density[k]});
        const fs::path pdf_csv = dir / "fig13.csv", log_csv = dir / "fig13_logbins.csv";
        plots::write_csv(pdf_csv, "f_over_mean,P", pdf_rows);
        plots::write_csv(log_csv, "f_over_mean,P", log_rows);
        const auto& snapshot_fits = snapshot_pdf_fits(c->file);  // the fits the checks judge
        const ForcePdfFit fit = snapshot_fits.back().fit;
        const std::string fits = "alpha = " + num(fit.alpha.value, 3) + ", beta = " + num(fit.beta.value, 3) +
                                 ", gamma = " + num(fit.gamma.value, 3);
        plots::Figure lin{dir / "fig13a",
                          "Fig. 13(a): P(f_n / <f_n>), linear (" + c->id + ")",
                          "f_n / <f_n>",
                          "P",
                          false,
                          {{pdf_csv, 1, 2, "P, " + std::to_string(s.normal_force.size()) + " forces", "linespoints"}},
                          {}};
        plots::draw(lin);
        plots::Figure loglin = lin;
        loglin.output = dir / "fig13b";
        loglin.title = "Fig. 13(b): log-linear (" + fits + ")";
        loglin.log_y = true;
        plots::draw(loglin);
        plots::Figure loglog{dir / "fig13c",
                             "Fig. 13(c): log-log, f_n > 0",
                             "f_n / <f_n>",
                             "P",
                             true,
                             {{log_csv, 1, 2, "P over log bins", "linespoints"}},
                             {},
                             true};
        plots::draw(loglog);
        figures.push_back({"Fig. 13",
                           "Normal force distribution of the last snapshot of " + c->id + " (" + fits +
                               "; paper: alpha ~ " + paper_value(checks, "fig13.alpha") + ", beta ~ " +
                               paper_value(checks, "fig13.beta") + ", gamma ~ " + paper_value(checks, "fig13.gamma") +
                               ").",
                           dir / "fig13a.png",
                           {pdf_csv, log_csv}});
        figures.push_back({"Fig. 13 (log-linear)",
                           "The same distribution on a log-linear scale: the exponential tail for f_n > <f_n>.",
                           dir / "fig13b.png",
                           {pdf_csv}});
        figures.push_back({"Fig. 13 (log-log)",
                           "The same distribution over log-spaced bins, positive forces: the power law below <f_n>.",
                           dir / "fig13c.png",
                           {log_csv}});
        // The exponents at every snapshot: "robust during shear".
        std::vector<std::vector<double>> exponent_rows;
        for (const auto& snap : snapshot_fits) {
          const ForcePdfFit& f = snap.fit;
          exponent_rows.push_back({snap.shear_distance / c->mean_diameter, f.alpha.value, f.alpha.error, f.beta.value,
                                   f.beta.error, f.gamma.value, f.gamma.error, static_cast<double>(snap.forces)});
        }
        if (exponent_rows.size() >= 2) {
          const fs::path exponents_csv = dir / "fig13_exponents.csv";
          plots::write_csv(exponents_csv,
                           "shear_distance_over_d,alpha,alpha_error,beta,beta_error,gamma,gamma_error,forces",
                           exponent_rows);
          plots::Figure ex{
              dir / "fig13d",
              "Fig. 13: the exponents of Eq. force_pdf at every snapshot (" + c->id + ")",
              "delta_l / <d>",
              "exponent",
              false,
              {{exponents_csv, 1, 2, "alpha", "linespoints pointsize 1.5"},
               {exponents_csv, 1, 4, "beta", "linespoints pointsize 1.5"},
               {exponents_csv, 1, 6, "gamma", "linespoints pointsize 1.5"}},
              paper_lines(checks, {{"fig13.alpha", "alpha"}, {"fig13.beta", "beta"}, {"fig13.gamma", "gamma"}})};
          plots::draw(ex);
          figures.push_back({"Fig. 13 (over the run)",
                             "alpha, beta and gamma fitted at every stored snapshot of " + c->id +
                                 "; the paper finds them robust during shear.",
                             dir / "fig13d.png",
                             {exponents_csv}});
        }
      }
    }
    // Fig. 11: the networks of the run force-network.yaml names, in the layer it sets.
    if (const auto spec = specs.find("force-network"); spec != specs.end())
      if (const CaseStrength* c = analysed_case(analyses, spec->second)) {
        try {
          render_fig11(*c, dir, figures, spec->second);
        } catch (const std::exception& e) {  // a render is an illustration: its failure is reported, not fatal
          figures.push_back({"Fig. 11", std::string("not rendered: ") + e.what(), fs::path(), {}, false});
        }
      }
    // Fig. 14: polar diagrams of bond directions at the end of the w = 0.02 run.
    if (const CaseStrength* c = pick("fabric")) {
      const SnapshotForces s = last_snapshot_forces(c->file);
      if (s.normal_force.size() >= 100) {
        const auto classes = bond_fabric(s.branch, s.normal_force);
        auto polar_csv = [&](const std::string& name, const std::vector<double>& h) {
          std::vector<std::vector<double>> turn_rows;  // a direction histogram over [0, 180), drawn over the full turn
          const double width = 180.0 / static_cast<double>(h.size());
          for (int turn = 0; turn < 2; ++turn)
            for (std::size_t k = 0; k < h.size(); ++k)
              turn_rows.push_back({turn * 180.0 + (static_cast<double>(k) + 0.5) * width, h[k]});
          turn_rows.push_back(turn_rows.front());
          const fs::path path = dir / ("fig14_" + name + ".csv");
          plots::write_csv(path, "angle_deg,probability_over_mean", turn_rows);
          return path;
        };
        plots::Figure vertical{dir / "fig14b",
                               "Fig. 14(b): bond directions in the vertical plane along the shear (x right, z up)",
                               "",
                               "",
                               false,
                               {},
                               {}};
        vertical.polar = true;
        ReportFigure rb{"Fig. 14(b)", "", dir / "fig14b.png", {}};
        std::string angles;
        for (const auto& k : classes) {
          if (k.name == "all") continue;
          const fs::path class_csv = polar_csv("vertical_" + k.name, k.vertical_histogram);
          vertical.curves.push_back(
              {class_csv, 1, 2, k.name + " (" + std::to_string(k.bonds) + ")", "lines linewidth 2"});
          rb.data.push_back(class_csv);
          angles += (angles.empty() ? "" : "; ") + k.name + ": axis " + num(k.vertical_angle, 3) + " deg, anisotropy " +
                    num(k.vertical_anisotropy, 2);
        }
        plots::draw(vertical);
        rb.caption = "Strong, weak and tensile bonds at the end of " + c->id + " (" + angles +
                     "; paper: strong at 45 deg, tensile perpendicular, weak nearly isotropic).";
        const fs::path shear_plane = polar_csv("horizontal_all", classes[0].horizontal_histogram);
        const fs::path vertical_all = polar_csv("vertical_all", classes[0].vertical_histogram);
        plots::Figure all{dir / "fig14a",
                          "Fig. 14(a): all bond directions, vertical plane and shear plane",
                          "",
                          "",
                          false,
                          {{vertical_all, 1, 2, "vertical plane (xz)", "lines linewidth 2"},
                           {shear_plane, 1, 2, "shear plane (xy)", "lines linewidth 2"}},
                          {}};
        all.polar = true;
        plots::draw(all);
        figures.push_back({"Fig. 14(a)",
                           "All bonds: anisotropic in the vertical plane (anisotropy " +
                               num(classes[0].vertical_anisotropy, 2) + "), nearly isotropic in the shear plane (" +
                               num(classes[0].horizontal_anisotropy, 2) + ").",
                           dir / "fig14a.png",
                           {vertical_all, shear_plane}});
        figures.push_back(rb);
      }
    }
    // Fig. 12: partial coordination numbers for the w = 0.01 case at the middle stress.
    if (const CaseStrength* chosen = pick("coordination")) {
      const fs::path z = case_series_csv(chosen->file, dir / "fig12.csv",
                                         {&store::SeriesColumns::z_contact_compressive,
                                          &store::SeriesColumns::z_contact_tensile, &store::SeriesColumns::z_gap});
      plots::Figure fig{dir / "fig12",
                        "Fig. 12: partial coordination numbers (" + chosen->id + ")",
                        "delta_l / <d>",
                        "bonds per grain",
                        false,
                        {{z, 1, 2, "z c+ (contact, compressive)", "lines"},
                         {z, 1, 3, "z c- (contact, tensile)", "lines"},
                         {z, 1, 4, "z- (across a gap)", "lines"}},
                        paper_lines(checks, {{"fig12.z_gap", "z^-"}})};
      plots::draw(fig);
      figures.push_back({"Fig. 12",
                         "z^{c+}, z^{c-}, z^- during shear (paper: z^- about 1, z^{c-} falls, z^{c+} about constant).",
                         dir / "fig12.png",
                         {z}});
    }
  }
  // Fig. 16: z(w) from the attribution.
  if (fs::exists(results / "bond-attribution" / store::AttributionTable::file)) {
    store::AttributionTable table;
    table.read(store::File::open(results / "bond-attribution" / store::AttributionTable::file));
    const auto &w = table.water_content, &z = table.coordination;
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < w.size(); ++k) rows.push_back({w[k], z[k]});
    const fs::path csv = dir / "fig16.csv";
    plots::write_csv(csv, "water_content,z", rows);
    plots::Figure fig{dir / "fig16",
                      "Fig. 16: initial wet coordination number",
                      "w",
                      "z",
                      true,
                      {{csv, 1, 2, "z(w) after attribution", "linespoints pointsize 1.5"}},
                      paper_lines(checks, {{"fig16.z_at_0.01", "z at w = 0.01"}})};
    plots::draw(fig);
    figures.push_back(
        {"Fig. 16",
         "Wet coordination number after the attribution alone (paper: rises and saturates; 8 at w = 0.01).",
         dir / "fig16.png",
         {csv}});
  }
  // The stability map (experiments/stability.yaml): each run's class against dt / guide, per method.
  if (const fs::path map = results / "stability" / store::StabilityMap::file; fs::exists(map)) {
    const store::File h5 = store::File::open(map);
    store::StabilityMap table;
    table.read(h5);
    const auto &factor = table.time_step_factor, &method = table.method, &cls = table.verdict, &tau = table.tau_mean;
    const char* names[3] = {"stable", "inaccurate", "failed"};
    std::vector<plots::Curve> curves;
    std::vector<fs::path> data;
    std::vector<std::vector<double>> all;
    for (std::size_t k = 0; k < factor.size(); ++k) all.push_back({factor[k], method[k], cls[k], tau[k]});
    const fs::path all_csv = dir / "stability_map.csv";
    plots::write_csv(all_csv, "time_step_over_guide,method,class,tau_mean_Pa", all);
    data.push_back(all_csv);
    for (int c = 0; c < 3; ++c) {
      std::vector<std::vector<double>> rows;
      for (std::size_t k = 0; k < factor.size(); ++k)
        if (int(cls[k]) == c) rows.push_back({factor[k], method[k]});
      if (rows.empty()) continue;
      const fs::path csv = dir / (std::string("stability_") + names[c] + ".csv");
      plots::write_csv(csv, "time_step_over_guide,method", rows);
      curves.push_back({csv, 1, 2, names[c],
                        std::string("points pointsize 2.5 pointtype ") + (c == 0   ? "7"
                                                                          : c == 1 ? "9"
                                                                                   : "2")});
    }
    plots::Figure fig{dir / "stability",
                      "Stability map: shear time step over the guide of docs/physics.md (1 = the guide)",
                      "dt / guide",
                      "redistribution method",
                      true,
                      curves,
                      {}};
    fig.log_x = false;
    fig.extra = "set yrange [0.5:2.5]\nset ytics 1\nset xrange [0:*]\nset offsets 0, 0.25, 0, 0";
    plots::draw(fig);
    figures.push_back({"Stability map",
                       "The short wet shear of experiments/stability.yaml at each time step and method: stable, "
                       "inaccurate (mean tau more than " +
                           num(100 * h5.double_attribute("tau_bound"), 2) +
                           " % off the smallest step's, or kinetic energy " +
                           num(h5.double_attribute("energy_bound"), 2) +
                           " times it) or failed (the engine's stop). Manifests are refused above the guide unless "
                           "shear.force_time_step is set.",
                       dir / "stability.png", data});
  }
  return figures;
}

// A check's reference as the tables show it: the value and its band.
std::string reference_text(const CheckResult& c) {
  return c.compare == "relative"   ? num(c.reference) + " +- " + num(100 * c.tolerance) + " %"
         : c.compare == "absolute" ? num(c.reference) + " +- " + num(c.tolerance)
         : c.compare == "below"    ? "< " + num(c.reference)
         : c.compare == "above"    ? "> " + num(c.reference)
         : c.compare == "card"     ? "Table II, " + num(100 * c.tolerance) + " %"
                                   : "rises then saturates";
}

// The anchor of a figure's heading, from its label ("Fig. 10(a)" -> "fig-10-a").
std::string anchor_of(const std::string& label) {
  std::string out;
  for (const char c : label) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

// The report's first screen: one row per figure or table of the paper, with what the paper states,
// what this run measured, the verdicts, and a thumbnail linking to the figure.
struct PaperItem {
  const char* label;   // as the paper names it, and as the figures are labelled
  const char* prefix;  // of the ids of its checks in references.yaml
  const char* what;
};
constexpr PaperItem paper_items[] = {
    {"Fig. 8", "fig8.", "capillary force of one bridge"},
    {"Fig. 9", "fig9.", "shear stress against displacement"},
    {"Fig. 10", "fig10.", "yield loci and cohesion c(w)"},
    {"Fig. 11", "fig11.", "compressive and tensile force networks"},
    {"Fig. 12", "fig12.", "coordination during shear"},
    {"Fig. 13", "fig13.", "normal force distribution"},
    {"Fig. 14", "fig14.", "fabric: bond directions"},
    {"Fig. 16", "fig16.", "wet coordination z(w)"},
    {"Fig. 17", "fig17.", "half of the bonds removed"},
    {"Table II", "table2.", "the cohesion model, Eq. cth"},
    {"text", "text.", "the two liquid redistribution methods"},
};

bool labels_figure(const std::string& item, const std::string& figure) {  // "Fig. 1" is not "Fig. 10(a)"
  return figure.rfind(item, 0) == 0 &&
         (figure.size() == item.size() || figure[item.size()] == '(' || figure[item.size()] == ' ');
}

void paper_summary(const std::vector<CheckResult>& checks, const std::vector<ReportFigure>& figures, std::ostream& md,
                   std::ostream& html, const char* colour_pass, const char* colour_fail, const char* colour_none) {
  md << "## What reproduces\n\n| paper | what | the paper says | this run | verdict |\n| --- | --- | --- | --- | --- "
        "|\n";
  html << "<h2>What reproduces</h2><table><tr><th>paper</th><th>what</th><th>the paper says</th><th>this "
          "run</th><th>verdict</th>"
          "<th>figure</th></tr>";
  for (const PaperItem& item : paper_items) {
    std::vector<const CheckResult*> mine;
    for (const auto& c : checks)
      if (c.id.rfind(item.prefix, 0) == 0) mine.push_back(&c);
    std::size_t passed = 0, failed = 0;
    std::string says, ours;
    for (const CheckResult* c : mine) {
      passed += c->verdict == Verdict::pass, failed += c->verdict == Verdict::fail;
      const std::string name = c->id.substr(std::string(item.prefix).size());
      says += (says.empty() ? "" : "; ") + name + " " + reference_text(*c);
      ours += (ours.empty() ? "" : "; ") + name + " " +
              (c->verdict == Verdict::not_run ? std::string("not run") : num(c->measured, 3));
    }
    std::size_t conflicting = 0;
    for (const CheckResult* c : mine) conflicting += c->verdict == Verdict::conflict;
    const std::string verdict =
        mine.empty()
            ? "no check (the paper shows pictures)"
            : std::to_string(passed) + " of " + std::to_string(mine.size()) + " pass" +
                  (conflicting ? ", " + std::to_string(conflicting) + " conflict with the paper's own numbers" : "");
    const char* colour = mine.empty()            ? colour_none
                         : failed > 0            ? colour_fail
                         : passed == mine.size() ? colour_pass
                                                 : colour_none;
    const ReportFigure* shown = nullptr;
    for (const auto& f : figures)
      if (labels_figure(item.label, f.paper) && !f.png.empty()) {
        shown = &f;
        break;
      }
    md << "| " << item.label << " | " << item.what << " | " << says << " | " << ours << " | " << verdict << " |\n";
    html << "<tr style='background:" << colour << "'><td>" << item.label << "</td><td>" << item.what << "</td><td>"
         << escape(says) << "</td><td>" << escape(ours) << "</td><td>" << verdict << "</td><td>";
    if (shown)
      html << "<a href='#" << anchor_of(shown->paper) << "'><img alt='" << shown->paper
           << " (thumbnail)' width='160' src='data:image/png;base64," << base64(read_binary(shown->png)) << "'></a>";
    else if (std::string(item.label) == "Table II")
      html << "<a href='#table-ii'>the table below</a>";
    else
      html << (mine.empty() ? "not drawn" : "no figure of its own");
    html << "</td></tr>";
  }
  md << "\nEvery check, with its tolerance and why: [Verdicts](#verdicts). The figures: [Figures](#figures).\n\n";
  html << "</table><p>Every check, with its tolerance and why: <a href='#verdicts'>Verdicts</a>. The figures: "
          "<a href='#figures'>Figures</a>.</p>";
}

std::string machine_line(int threads) {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores, " + std::to_string(threads) + " thread(s) used";
}

// A relative change as a percentage: whole percents from 10 % up, one decimal below.
std::string percent(double change) {
  char text[32];
  std::snprintf(text, sizeof text, std::abs(change) >= 0.1 ? "%+.0f %%" : "%+.1f %%", 100 * change);
  return text;
}
std::string fmt_fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.*f", decimals, value);
  return text;
}

// The speed/accuracy study (experiments/speed-accuracy.yaml): change from each knob's reference
// against cost, one point per scene, the Pareto front, and the table the quick profile is chosen from.
void study_section(const std::optional<StudyAnalysis>& study, const std::string& experiment, const fs::path& dir,
                   std::vector<ReportFigure>& figures, std::ostream& md, std::ostream& html, const char* colour_pass,
                   const char* colour_fail) {
  if (!study || study->points.empty()) return;
  std::string stem = experiment;
  std::replace(stem.begin(), stem.end(), '-', '_');
  std::ostringstream csv;
  csv << "knob,value,scene,reference,chosen,cost_s,grains,steps,tau_dry_Pa,tau_wet_Pa,c_Pa,mu,c_change_percent,"
         "tau_change_percent,mu_change,error_percent,within_tolerance,pareto\n";
  std::map<std::size_t, std::vector<std::vector<double>>> per_knob;
  std::map<std::size_t, std::string> knob_names;
  std::vector<std::vector<double>> front, chosen;
  std::ostringstream labels;  // each point's knob value, drawn beside it
  labels << "cost_s,error_percent,value\n";
  double cheapest = INFINITY, dearest = 0;
  for (const auto& p : study->points) {
    csv << '"' << p.knob << "\",\"" << p.value << "\"," << p.scene << "," << p.reference << "," << p.chosen << ","
        << p.cost_seconds << "," << p.grains << "," << p.steps << "," << p.tau_dry << "," << p.tau_wet << ","
        << p.cohesion << "," << p.friction << "," << 100 * p.cohesion_change << "," << 100 * p.tau_change << ","
        << p.friction_change << "," << 100 * p.error << "," << p.within << "," << p.pareto << "\n";
    if (std::isnan(p.error)) continue;
    per_knob[p.knob_index].push_back({p.cost_seconds, 100 * p.error});
    knob_names[p.knob_index] = p.knob;
    if (p.pareto) front.push_back({p.cost_seconds, 100 * p.error});
    if (p.chosen) chosen.push_back({p.cost_seconds, 100 * p.error});
    std::string value = p.value;
    std::replace(value.begin(), value.end(), ',', ' ');
    labels << p.cost_seconds << "," << 100 * p.error << ",\"" << value << "\"\n";
    cheapest = std::min(cheapest, p.cost_seconds), dearest = std::max(dearest, p.cost_seconds);
  }
  const fs::path all = dir / (stem + ".csv");
  plots::write_text(all, csv.str());
  std::sort(front.begin(), front.end());
  std::vector<plots::Curve> curves;
  std::vector<fs::path> data{all};
  for (const auto& [k, rows] : per_knob) {
    const fs::path f = dir / (stem + "_knob" + std::to_string(k) + ".csv");
    plots::write_csv(f, "cost_s,error_percent", rows);
    curves.push_back(
        {f, 1, 2, knob_names[k], "points pointsize 1.8 pointtype " + std::to_string(5 + 2 * static_cast<int>(k % 4))});
    data.push_back(f);
  }
  const fs::path front_csv = dir / (stem + "_pareto.csv");
  plots::write_csv(front_csv, "cost_s,error_percent", front);
  curves.push_back({front_csv, 1, 2, "Pareto front", "lines dashtype 2 linewidth 2 linecolor rgb 'black'"});
  data.push_back(front_csv);
  const fs::path chosen_csv = dir / (stem + "_chosen.csv");
  plots::write_csv(chosen_csv, "cost_s,error_percent", chosen);
  curves.push_back({chosen_csv, 1, 2, "chosen for the quick profile",
                    "points pointsize 3.5 pointtype 6 linewidth 2 linecolor rgb 'red'"});
  data.push_back(chosen_csv);
  const fs::path labels_csv = dir / (stem + "_labels.csv");
  plots::write_text(labels_csv, labels.str());
  curves.push_back({labels_csv, 1, 2, "", "labels offset char 1,0.7 left font ',9' textcolor rgb '#333333'", 3});
  data.push_back(labels_csv);
  plots::Figure fig{
      dir / stem,
      experiment + ": each scene's change of c or tau_m from its knob's reference",
      "cost of the dry and the wet shear (s, wall time)",
      "max(|change of c|, |change of tau_m|) (%)",
      true,
      curves,
      {{100 * study->tolerances.cohesion, "tolerance of c (" + num(100 * study->tolerances.cohesion) + " %)"}}};
  // The x range hugs the points (log scale: a factor of 1.5 each side), so they do not crowd one corner.
  fig.extra = "set yrange [0:*]\nset offsets 0, 0, graph 0.08, 0\nset key outside right";
  if (dearest > 0 && std::isfinite(cheapest))
    fig.extra += "\nset xrange [" + num(cheapest / 1.5) + ":" + num(dearest * 1.5) + "]";
  fig.log_x = dearest > 10 * cheapest;  // within a decade a log axis would show no tic at all
  plots::draw(fig);
  figures.push_back(
      {experiment == "speed-accuracy" ? std::string("Speed against accuracy") : "Study " + experiment,
       "One point per scene of the " + experiment +
           " study (one knob changed from the base scene); "
           "the change is taken against the knob's reference (its most expensive value); each point is labelled with "
           "its value, "
           "the red circles are the values the quick profile uses. c = tau_m(w = 0.01) - tau_m(dry) at "
           "300 Pa. The quick profile uses, for each knob, a value within the tolerances (table below the verdicts).",
       dir / (stem + ".png"), data});

  const std::string heading = experiment == "speed-accuracy"
                                  ? std::string("Speed against accuracy (experiments/speed-accuracy.yaml)")
                                  : "Study " + experiment;
  md << "\n## " << heading
     << "\n\nEach knob alone, against its reference (first row of "
        "the knob). A value is within tolerance when it moves c by less than "
     << num(100 * study->tolerances.cohesion) << " % and mu by less than " << num(study->tolerances.friction)
     << " (the tolerances of fig10.c_m and fig10.mu). Cost: "
        "wall time of the dry and the wet shear, one thread each.\n\n"
        "| knob | value | cost (s) | grains | tau_m dry / wet (Pa) | c (Pa) | mu (secant) | change of c | change of "
        "tau_m | change of mu | within | Pareto | quick |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  html << "<h2>" << escape(heading)
       << "</h2><p>Each knob alone, against its reference (first row of "
          "the knob). A value is within tolerance when it moves c by less than "
       << num(100 * study->tolerances.cohesion) << " % and mu by less than " << num(study->tolerances.friction)
       << " (the tolerances of fig10.c_m and fig10.mu). Cost: "
          "wall time of the dry and the wet shear, one thread each.</p><table><tr><th>knob</th><th>value</th><th>cost "
          "(s)</th>"
          "<th>grains</th><th>tau_m dry / wet (Pa)</th><th>c (Pa)</th><th>mu (secant)</th><th>change of "
          "c</th><th>change of tau_m</th>"
          "<th>change of mu</th><th>within</th><th>Pareto</th><th>quick</th></tr>";
  for (const auto& p : study->points) {
    const std::string value = p.value + (p.reference ? " (reference)" : "");
    const std::string cells[] = {p.knob,
                                 value,
                                 num(p.cost_seconds, 3),
                                 num(p.grains, 5),
                                 num(p.tau_dry, 4) + " / " + num(p.tau_wet, 4),
                                 num(p.cohesion, 3),
                                 num(p.friction, 3),
                                 percent(p.cohesion_change),
                                 percent(p.tau_change),
                                 fmt_fixed(p.friction_change, 3),
                                 p.within ? "yes" : "no",
                                 p.pareto ? "yes" : "",
                                 p.chosen ? "chosen" : ""};
    md << "|";
    html << "<tr style='background:" << (p.within ? colour_pass : colour_fail) << "'>";
    for (const auto& c : cells) md << " " << c << " |", html << "<td>" << escape(c) << "</td>";
    md << "\n";
    html << "</tr>";
  }
  html << "</table>";
  for (const auto& s : study->skipped)
    md << "\nNot reduced: " << s << "\n", html << "<p>Not reduced: " << escape(s) << "</p>";
}

}  // namespace

// Fig. 13's exponents at every confining stress of the force-pdf case's water content, with their fit
// errors and the tensile range's scale f_0 / <f_n>, beside the scale the paper's own exponents imply.
void fig13_per_stress(const ReportInputs& in, const std::vector<ExperimentAnalysis>& analyses,
                      const std::vector<CheckResult>& checks, std::ostream& md, std::ostream& html) {
  const auto spec = in.analyses.find("force-pdf");
  if (spec == in.analyses.end()) return;
  const CaseStrength* chosen = analysed_case(analyses, spec->second);
  const ExperimentAnalysis* runs = nullptr;
  for (const auto& a : analyses)
    if (a.experiment == spec->second.of) runs = &a;
  if (!chosen || !runs) return;
  const auto alpha = reference_of(checks, "fig13.alpha"), beta = reference_of(checks, "fig13.beta"),
             gamma = reference_of(checks, "fig13.gamma");
  const double implied = alpha && beta && gamma ? implied_tensile_extent(*alpha, *beta, *gamma) : NAN;
  md << "\n## Fig. 13 at every confining stress (w = " << num(chosen->water_content, 3) << ")\n\n";
  html << "<h2 id='fig13-per-stress'>Fig. 13 at every confining stress (w = " << num(chosen->water_content, 3)
       << ")</h2>";
  std::ostringstream text;
  text << "The exponents of Eq. force_pdf at the last snapshot of each yield-loci case at the force-pdf case's water "
          "content, with "
          "their fit errors, and the tensile range's extent f_0 / <f_n> (f_0 the mean capillary threshold of the "
          "bonds). The slope gamma "
          "of the tensile ramp is set mostly by that extent: the ramp's area is the tensile share q_t, so gamma ~ 2 "
          "q_t (<f_n> / f_0)^2 "
          "when P_0 is small. ";
  if (std::isfinite(implied))
    text << "The paper's own alpha, beta and gamma (with P_0 = 0) make Eq. force_pdf a distribution of mean <f_n> only "
            "for "
            "f_0 / <f_n> = "
         << num(implied, 3)
         << " (docs/experiments.md, \"Fig. 13\"): the case nearest that is the one the paper's "
            "figure most likely shows, marked below, and the one the checks fig13.alpha, beta and gamma judge.";
  md << text.str()
     << "\n\n| case | alpha | beta | gamma | <f_n> (N) | f_0 (N) | f_0 / <f_n> | q_t | 2 q_t (<f_n>/f_0)^2 |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  html << "<p>" << escape(text.str())
       << "</p><table><tr><th>case</th><th>alpha</th><th>beta</th><th>gamma</th><th>&lt;f_n&gt; (N)</th>"
          "<th>f_0 (N)</th><th>f_0 / &lt;f_n&gt;</th><th>q_t</th><th>2 q_t (&lt;f_n&gt;/f_0)^2</th></tr>";
  struct Row {
    const CaseStrength* c;
    ForcePdfFit fit;
    TensileScale scale;
  };
  std::vector<Row> rows;
  for (const CaseStrength* c : cases_like(*runs, *chosen)) {
    const auto& fits = snapshot_pdf_fits(c->file);
    const auto scale = tensile_scale(c->file);
    if (fits.empty() || !fits.back().last || !scale || !(scale->mean_force > 0)) continue;
    rows.push_back({c, fits.back().fit, *scale});
  }
  std::sort(rows.begin(), rows.end(),
            [](const Row& a, const Row& b) { return a.c->confining_stress < b.c->confining_stress; });
  const CaseStrength* judged = std::isfinite(implied) ? case_at_tensile_extent(*runs, *chosen, implied) : nullptr;
  const Row* nearest = nullptr;
  for (const auto& r : rows)
    if (r.c == judged) nearest = &r;
  const auto piece = [](const PieceFit& f) {
    return f.bins >= 3 ? num(f.value, 3) + " +- " + num(f.error, 2) : std::string("too few bins");
  };
  for (const auto& r : rows) {
    const double x0 = r.scale.mean_threshold / r.scale.mean_force;
    const std::string mark = &r == nearest ? " (nearest the paper's extent)" : "";
    md << "| " << r.c->id << mark << " | " << piece(r.fit.alpha) << " | " << piece(r.fit.beta) << " | "
       << piece(r.fit.gamma) << " | " << num(r.scale.mean_force, 3) << " | " << num(r.scale.mean_threshold, 3) << " | "
       << num(x0, 3) << " | " << num(r.scale.tensile_fraction, 3) << " | "
       << num(2 * r.scale.tensile_fraction / (x0 * x0), 3) << " |\n";
    html << "<tr" << (&r == nearest ? " style='background:#fff3c0'" : "") << "><td>" << escape(r.c->id + mark)
         << "</td><td>" << piece(r.fit.alpha) << "</td><td>" << piece(r.fit.beta) << "</td><td>" << piece(r.fit.gamma)
         << "</td><td>" << num(r.scale.mean_force, 3) << "</td><td>" << num(r.scale.mean_threshold, 3) << "</td><td>"
         << num(x0, 3) << "</td><td>" << num(r.scale.tensile_fraction, 3) << "</td><td>"
         << num(2 * r.scale.tensile_fraction / (x0 * x0), 3) << "</td></tr>";
  }
  html << "</table>";
}

// "How good is the capillary law": the closed form against the Young-Laplace bridge over the
// capillary-reference manifest's grid, with the region the yield-loci runs' bonds visit shaded.
void capillary_section(const ReportInputs& in, const std::vector<ExperimentAnalysis>& analyses, const fs::path& dir,
                       std::vector<ReportFigure>& figures, std::ostream& md, std::ostream& html) {
  md << "\n## How good is the capillary law\n\n";
  html << "<h2 id='capillary-law'>How good is the capillary law</h2>";
  const auto spec = in.analyses.find("capillary-reference");
  if (spec == in.analyses.end() || spec->second.radius_ratios.empty()) {
    const char* why =
        "Not drawn: experiments/capillary-reference.yaml (the grid of the map) is missing or has no young_laplace "
        "section.";
    md << why << "\n\n";
    html << "<p>" << why << "</p>";
    return;
  }
  const CapillaryMap map = capillary_error_map(spec->second, dir, std::max(1, in.threads));
  std::optional<VisitedBonds> visited;
  for (const auto& a : analyses)
    if (a.experiment == spec->second.of) visited = visited_bonds(a);
  const double degree = 3.14159265358979323846 / 180;
  std::ostringstream text;
  text << "The engine's law is the closed form of Eq. cohesion-law; here it is set against the numerical Young-Laplace "
          "bridge of "
          "the same volume (docs/capillary-reference.md, which says how the reference is solved and checked). Relative "
          "error = "
          "closed form / Young-Laplace - 1, the force scaled by pi gamma sqrt(R1 R2); gaps as fractions of the "
          "Young-Laplace rupture "
          "distance; the law's own rupture distance is Lian et al.'s (1 + theta/2) V^(1/3). Grid of "
          "experiments/capillary-reference.yaml "
          "(profile "
       << in.profile << "): " << map.points.size() << " points, "
       << (map.reused
               ? std::string("read back from the stored map of the same grid")
               : "computed in " + num(map.seconds, 3) + " s on " + std::to_string(std::max(1, in.threads)) + " threads")
       << "; every point in capillary_error_map.csv. ";
  if (visited && visited->bonds > 0)
    text << "The " << spec->second.of << " runs' bonds (last snapshot of " << visited->cases
         << " cases: " << visited->bonds << " bonds, " << visited->apart << " of them apart) span R2/R1 "
         << num(visited->ratio_low, 3) << " to " << num(visited->ratio_high, 3) << ", V* "
         << num(visited->volume_low, 3) << " to " << num(visited->volume_high, 3) << " and, apart, gaps of "
         << num(visited->gap_low, 3) << " to " << num(visited->gap_high, 3)
         << " of the law's rupture distance (5th to 95th percentiles): shaded in the figures, and the table's rows in "
            "that range are marked.";
  else
    text
        << "No " << spec->second.of
        << " run with snapshots of its bonds is in this results directory, so the region the runs visit is not marked.";
  md << text.str() << "\n\n";
  html << "<p>" << escape(text.str()) << "</p>";

  // One line of the grid per ratio, angle and volume.
  struct Line {
    double ratio, theta, volume;
    std::vector<const young_laplace::ErrorMapPoint*> points;
  };
  std::vector<Line> lines;
  for (const auto& p : map.points) {
    if (lines.empty() || lines.back().ratio != p.radius_ratio || lines.back().theta != p.contact_angle ||
        lines.back().volume != p.volume)
      lines.push_back({p.radius_ratio, p.contact_angle, p.volume, {}});
    lines.back().points.push_back(&p);
  }
  // A grid value stands for the values nearer it than its neighbours (geometric midpoints: ratios and
  // volumes are spaced by factors); it is visited when that cell meets [low, high].
  const auto near_range = [](const std::vector<double>& grid, double value, double low, double high) {
    std::vector<double> sorted = grid;
    std::sort(sorted.begin(), sorted.end());
    const auto at = static_cast<std::size_t>(std::find(sorted.begin(), sorted.end(), value) - sorted.begin());
    const double below = at > 0 ? std::sqrt(sorted[at - 1] * value) : value;
    const double above = at + 1 < sorted.size() ? std::sqrt(sorted[at + 1] * value) : value;
    return below <= high && above >= low;
  };
  md << "| R2/R1 | theta (deg) | V* | error at contact | largest error to 0.75 of rupture | error at the largest gap | "
        "law's rupture / Young-Laplace's - 1 | visited |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  html << "<table><tr><th>R2/R1</th><th>theta (deg)</th><th>V*</th><th>error at contact</th><th>largest error to 0.75 "
          "of rupture</th>"
          "<th>error at the largest gap</th><th>law's rupture / Young-Laplace's - 1</th><th>visited</th></tr>";
  const auto pct = [](double v) { return std::isfinite(v) ? fmt_fixed(100 * v, 1) + " %" : std::string("no bridge"); };
  for (const auto& l : lines) {
    double contact = NAN, worst = 0, last = NAN;
    for (const auto* p : l.points) {
      if (p->gap_fraction == 0) contact = p->relative_error;
      if (p->gap_fraction <= 0.75 && std::isfinite(p->relative_error) && std::abs(p->relative_error) > std::abs(worst))
        worst = p->relative_error;
      last = p->relative_error;
    }
    const double rupture = l.points.front()->rupture_closed_form / l.points.front()->rupture_reference - 1;
    const bool in_range = visited && visited->bonds > 0 && l.theta == 0 &&
                          near_range(spec->second.radius_ratios, l.ratio, visited->ratio_low, visited->ratio_high) &&
                          near_range(spec->second.volumes, l.volume, visited->volume_low, visited->volume_high);
    md << "| " << num(l.ratio, 3) << " | " << num(l.theta / degree, 3) << " | " << num(l.volume, 3) << " | "
       << pct(contact) << " | " << pct(worst) << " | " << pct(last) << " | " << pct(rupture) << " | "
       << (in_range ? "yes" : "") << " |\n";
    html << "<tr" << (in_range ? " style='background:#fff3c0'" : "") << "><td>" << num(l.ratio, 3) << "</td><td>"
         << num(l.theta / degree, 3) << "</td><td>" << num(l.volume, 3) << "</td><td>" << pct(contact) << "</td><td>"
         << pct(worst) << "</td><td>" << pct(last) << "</td><td>" << pct(rupture) << "</td><td>"
         << (in_range ? "yes" : "") << "</td></tr>";
  }
  html << "</table>";

  // Figures: the error against the gap (the runs' contact angle, the smallest and largest ratio), the
  // error at contact against the volume, and the rupture distances, for every ratio and angle.
  const fs::path all = dir / "capillary_error_map.csv";
  const double runs_theta = 0.0;  // the cards' contact angle (all 0 deg); the table has every angle
  const double ratio_small = *std::min_element(spec->second.radius_ratios.begin(), spec->second.radius_ratios.end());
  const double ratio_large = *std::max_element(spec->second.radius_ratios.begin(), spec->second.radius_ratios.end());
  const auto figure_of = [](fs::path output, std::string title, std::string x, std::string y) {
    plots::Figure f;
    f.output = std::move(output), f.title = std::move(title), f.x_label = std::move(x), f.y_label = std::move(y);
    return f;
  };
  plots::Figure gap_figure = figure_of(dir / "capillary_error_gap",
                                       "Eq. cohesion-law against Young-Laplace: error against the gap (theta = 0)",
                                       "gap / Young-Laplace rupture distance", "closed form / Young-Laplace - 1 (%)");
  std::vector<fs::path> gap_data{all};
  for (const auto& l : lines) {
    if (l.theta != runs_theta || (l.ratio != ratio_small && l.ratio != ratio_large)) continue;
    std::vector<std::vector<double>> rows;
    for (const auto* p : l.points)
      if (std::isfinite(p->relative_error)) rows.push_back({p->gap_fraction, 100 * p->relative_error});
    if (rows.empty()) continue;
    const fs::path f = dir / ("capillary_gap_r" + num(l.ratio, 3) + "_v" + num(l.volume, 3) + ".csv");
    plots::write_csv(f, "gap_fraction,error_percent", rows);
    gap_figure.curves.push_back({f, 1, 2, "R2/R1 = " + num(l.ratio, 3) + ", V* = " + num(l.volume, 3),
                                 l.ratio == ratio_small ? "linespoints" : "linespoints dashtype 2"});
    gap_data.push_back(f);
  }
  gap_figure.references.push_back({0.0, "no error"});
  if (visited && visited->apart > 0)
    gap_figure.extra = "set object 1 rect from " + num(visited->gap_low, 6) + ", graph 0 to " +
                       num(visited->gap_high, 6) + ", graph 1 fc rgb '#e3ecf4' fs solid 1.0 noborder behind";
  plots::Figure contact_figure =
      figure_of(dir / "capillary_error_contact", "Eq. cohesion-law against Young-Laplace: error at contact",
                "V* = V / R2^3", "closed form / Young-Laplace - 1 (%)");
  contact_figure.log_x = true;
  plots::Figure rupture_figure =
      figure_of(dir / "capillary_rupture", "Rupture distance: Lian et al. (the law's) against Young-Laplace",
                "V* = V / R2^3", "law's rupture / Young-Laplace's - 1 (%)");
  rupture_figure.log_x = true;
  std::vector<fs::path> contact_data{all}, rupture_data{all};
  std::map<std::pair<double, double>, std::vector<std::vector<double>>> at_contact, ruptures;
  for (const auto& l : lines) {
    for (const auto* p : l.points)
      if (p->gap_fraction == 0 && std::isfinite(p->relative_error))
        at_contact[{l.ratio, l.theta}].push_back({l.volume, 100 * p->relative_error});
    if (std::isfinite(l.points.front()->rupture_reference))
      ruptures[{l.ratio, l.theta}].push_back(
          {l.volume, 100 * (l.points.front()->rupture_closed_form / l.points.front()->rupture_reference - 1)});
  }
  for (auto [series, figure, data, stem] : {std::tuple{&at_contact, &contact_figure, &contact_data, "contact"},
                                            std::tuple{&ruptures, &rupture_figure, &rupture_data, "rupture"}}) {
    for (auto& [key, rows] : *series) {
      std::sort(rows.begin(), rows.end());
      const fs::path f = dir / ("capillary_" + std::string(stem) + "_r" + num(key.first, 3) + "_t" +
                                num(key.second / degree, 3) + ".csv");
      plots::write_csv(f, "volume,percent", rows);
      figure->curves.push_back({f, 1, 2,
                                "R2/R1 = " + num(key.first, 3) + ", theta = " + num(key.second / degree, 3) + " deg",
                                key.second == runs_theta ? "linespoints" : "linespoints dashtype 2"});
      data->push_back(f);
    }
    figure->references.push_back({0.0, "no error"});
    if (visited && visited->bonds > 0)
      figure->extra = "set object 1 rect from " + num(visited->volume_low, 6) + ", graph 0 to " +
                      num(visited->volume_high, 6) + ", graph 1 fc rgb '#e3ecf4' fs solid 1.0 noborder behind";
  }
  const std::string shade =
      visited && visited->bonds > 0 ? " Shaded: the range the runs' bonds visit (5th to 95th percentiles)." : "";
  for (auto [figure, data, caption] :
       {std::tuple{
            &gap_figure, &gap_data,
            std::string(
                "The closed form's relative error against the gap, theta = 0 (the cards' contact angle), for the "
                "smallest "
                "(solid) and largest (dashed) radius ratio of the grid and each volume; past the law's rupture "
                "distance its "
                "force is 0 (-100 %). The shaded gaps are fractions of the law's rupture distance, within 5 % of the "
                "reference's at theta = 0.")},
        std::tuple{&contact_figure, &contact_data,
                   std::string("The closed form's relative error at contact against the volume, for each radius ratio "
                               "and contact angle "
                               "(theta > 0 dashed).")},
        std::tuple{&rupture_figure, &rupture_data,
                   std::string("Lian et al.'s rupture distance (the law's) against the Young-Laplace bridge's, for "
                               "each radius ratio and "
                               "contact angle (theta > 0 dashed).")}}) {
    if (figure->curves.empty()) {
      figures.push_back({figure->title, "Not drawn: no point of the map has a Young-Laplace bridge.", {}, {}});
      continue;
    }
    figure->extra += (figure->extra.empty() ? "" : "\n") +
                     std::string("set key outside right top");  // a key beside the curves, not on them
    plots::draw(*figure);
    figures.push_back({figure->title, caption + shade, fs::path(figure->output.string() + ".png"), *data});
  }
}

ReportSummary write_report(const ReportInputs& in) {
  const fs::path dir = in.results / "report";
  fs::create_directories(dir);
  const auto checks = check_results(in.results, in.references, in.cards, in.analyses);
  const auto analyses = analyze_results(in.results);
  auto figures = draw_figures(in.results, dir, analyses, checks, in.analyses);
  // Every study under the results (the speed/accuracy study, and any other of its kind run there).
  std::vector<std::pair<std::string, std::optional<StudyAnalysis>>> studies;
  if (fs::is_directory(in.results))
    for (const auto& entry : fs::directory_iterator(in.results))
      if (fs::exists(entry.path() / store::study_index_file))
        studies.emplace_back(entry.path().filename().string(),
                             analyze_study(entry.path(), study_tolerances(in.references)));
  std::sort(studies.begin(), studies.end(), [](const auto& a, const auto& b) {
    return (a.first != "speed-accuracy") < (b.first != "speed-accuracy") ||
           ((a.first != "speed-accuracy") == (b.first != "speed-accuracy") && a.first < b.first);
  });
  std::vector<CohesionModelRow> table;
  for (const auto& entry : fs::directory_iterator(in.cards))
    if (entry.path().extension() == ".yaml") table.push_back(cohesion_model_row(load_material_card(entry.path())));
  std::sort(table.begin(), table.end(), [](auto& a, auto& b) { return a.material < b.material; });

  ReportSummary summary;
  for (const auto& c : checks)
    (c.verdict == Verdict::pass       ? summary.passed
     : c.verdict == Verdict::fail     ? summary.failed
     : c.verdict == Verdict::conflict ? summary.conflicts
                                      : summary.not_run)++;
  summary.figures = figures.size();
  for (const auto& [id, study] : studies) summary.figures += study && !study->points.empty() ? 1 : 0;

  // Markdown and HTML are built side by side from the same pieces.
  std::ostringstream md, html;
  const char* colour_pass = "#c8f0c8";
  const char* colour_fail = "#f5c0c0";
  const char* colour_none = "#e8e8e8";
  html << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>pendular: reproduction report</title><style>"
          "body{font-family:sans-serif;max-width:1100px;margin:2em "
          "auto;line-height:1.4}table{border-collapse:collapse;margin:1em 0}"
          "td,th{border:1px solid #999;padding:3px 8px;font-size:90%}img{max-width:100%;border:1px solid "
          "#ccc}</style></head><body>";
  md << "# pendular: reproduction of Richefeu, El Youssoufi & Radjai, PRE 73, 051304 (2006)\n\n";
  html << "<h1>pendular: reproduction of Richefeu, El Youssoufi &amp; Radjai, PRE 73, 051304 (2006)</h1>";
  std::ostringstream head;
  head << "Profile **" << in.profile << "**; checks: **" << summary.passed << " passed, " << summary.failed
       << " failed, " << summary.not_run << " not run**, " << summary.conflicts
       << " where the paper's own numbers conflict; machine: " << machine_line(in.threads) << ".";
  md << head.str() << "\n\n";
  html << "<p>Profile <b>" << in.profile << "</b>; checks: <b>" << summary.passed << " passed, " << summary.failed
       << " failed, " << summary.not_run << " not run</b>, " << summary.conflicts
       << " where the paper's own numbers conflict; machine: " << machine_line(in.threads) << ".</p>";

  std::size_t stopped = 0;
  for (const auto& t : in.timings) stopped += t.failed;
  if (stopped > 0) {
    md << "**" << stopped << " case(s) stopped on the engine's fault checks** (overlap bound or non-finite state); "
       << "their files are missing and the checks that need them are not run or use fewer points. The run log names "
          "them.\n\n";
    html << "<p style='background:" << colour_fail << "'><b>" << stopped
         << " case(s) stopped on the engine's fault checks</b> "
         << "(overlap bound or non-finite state); their files are missing and the checks that need them are not run or "
            "use "
         << "fewer points. The run log names them.</p>";
  }
  paper_summary(checks, figures, md, html, colour_pass, colour_fail, colour_none);

  // This run's wall time covers only what it ran (a reused case costs nothing); the case files keep
  // what each case cost when it ran, so a run finished over several sessions still shows its price.
  std::map<std::string, StoredCost> stored = stored_costs(in.results);
  std::vector<std::string> experiments;
  for (const auto& t : in.timings) experiments.push_back(t.experiment);
  for (const auto& [name, cost] : stored)
    if (std::find(experiments.begin(), experiments.end(), name) == experiments.end()) experiments.push_back(name);
  md << "## Wall time per experiment\n\nThis run's wall time, and what the stored case files record of their own "
        "shears (one "
        "thread each; a case resumed from a checkpoint records only its last part). Samples: "
     << stored["samples"].files << " stored, " << num(std::round(stored["samples"].seconds), 9)
     << " s of preparation recorded.\n\n"
     << "| experiment | cases | failed | this run's wall time (s) | case files | their recorded wall time (s) |\n"
        "| --- | --- | --- | --- | --- | --- |\n";
  html
      << "<h2>Wall time per experiment</h2><p>This run's wall time, and what the stored case files record of their own "
         "shears (one thread each; a case resumed from a checkpoint records only its last part). Samples: "
      << stored["samples"].files << " stored, " << num(std::round(stored["samples"].seconds), 9)
      << " s of preparation recorded.</p>"
      << "<table><tr><th>experiment</th><th>cases</th><th>failed</th><th>this run's wall time (s)</th><th>case "
         "files</th>"
         "<th>their recorded wall time (s)</th></tr>";
  for (const auto& name : experiments) {
    if (name == "samples") continue;
    const auto t = std::find_if(in.timings.begin(), in.timings.end(),
                                [&](const ExperimentTiming& x) { return x.experiment == name; });
    const bool ran = t != in.timings.end();
    const std::string cases = ran ? std::to_string(t->cases) : "", failed = ran ? std::to_string(t->failed) : "",
                      wall = ran ? num(t->wall_seconds, 4) : "";
    const StoredCost& c = stored[name];
    const std::string files = c.files ? std::to_string(c.files) : "",
                      recorded = c.files ? num(std::round(c.seconds), 9) : "";
    md << "| " << name << " | " << cases << " | " << failed << " | " << wall << " | " << files << " | " << recorded
       << " |\n";
    html << "<tr><td>" << name << "</td><td>" << cases << "</td><td>" << failed << "</td><td>" << wall << "</td><td>"
         << files << "</td><td>" << recorded << "</td></tr>";
  }
  html << "</table>";

  md << "\n## Verdicts\n\n| check | verdict | measured | reference | margin | source | why this tolerance |\n| --- | "
        "--- | --- | --- | --- | --- | --- |\n";
  html << "<h2 "
          "id='verdicts'>Verdicts</h2><table><tr><th>check</th><th>verdict</th><th>measured</th><th>reference</"
          "th><th>margin</th><th>source</th><th>why this tolerance</th></tr>";
  for (const auto& c : checks) {
    const std::string reference = reference_text(c);
    const std::string measured = c.verdict == Verdict::not_run ? "" : num(c.measured);
    const std::string verdict =
        c.verdict == Verdict::conflict && c.band_verdict
            ? std::string("conflicts with the paper (the band alone: ") + verdict_name(*c.band_verdict) + ")"
            : std::string(verdict_name(c.verdict));
    const std::string margin = c.verdict == Verdict::not_run ? "" : num(c.margin, 3);
    // A changed reading shows the previous one's verdict beside the new, for one release.
    std::string why = c.why;
    if (!c.conflict.empty()) why += " The paper contradicts itself here: " + c.conflict + ".";
    if (!c.previous_reading.empty())
      why += " Reading changed (previous: " + c.previous_reading + ", which gives " +
             (c.previous_verdict ? std::string(verdict_name(*c.previous_verdict)) + " at " + num(c.previous_measured)
                                 : std::string("not run")) +
             "): " + c.changed_because;
    md << "| " << c.id << " | " << verdict << " | " << measured << " | " << reference << " | " << margin << " | "
       << c.source << " | " << why << " |\n";
    html << "<tr style='background:"
         << (c.verdict == Verdict::pass   ? colour_pass
             : c.verdict == Verdict::fail ? colour_fail
                                          : colour_none)
         << "'><td>" << c.id << "</td><td>" << escape(verdict) << "</td><td>" << measured << "</td><td>"
         << escape(reference) << "</td><td>" << margin << "</td><td>" << escape(c.source) << "</td><td>" << escape(why)
         << "</td></tr>";
  }
  html << "</table>";

  md << "\n## Table II: the cohesion model (Eq. cth), ours beside the paper's\n\n| material | <d> (mm) | s (paper) | z "
        "| phi | mu | c_th (Pa) (paper) | c_m paper (Pa) |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  html << "<h2 id='table-ii'>Table II: the cohesion model (Eq. cth), ours beside the "
          "paper's</h2><table><tr><th>material</th><th>&lt;d&gt; (mm)</th><th>s "
          "(paper)</th><th>z</th><th>phi</th><th>mu</th><th>c_th (Pa) (paper)</th><th>c_m paper (Pa)</th></tr>";
  for (const auto& r : table) {
    const double d = r.mean_used == "volume" ? r.d_mean_volume : r.d_mean_number;
    const bool s_ok = std::abs(r.s - r.paper_s) / r.paper_s < 0.01,
               c_ok = std::abs(r.c_th - r.paper_c_th) / r.paper_c_th < 0.015;
    md << "| " << r.material << " | " << num(d * 1e3, 3) << " (" << r.mean_used << " mean) | " << num(r.s, 3) << " ("
       << r.paper_s << ") | " << r.z << " | " << r.phi << " | " << r.mu << " | " << num(r.c_th, 4) << " ("
       << r.paper_c_th << ") | " << r.paper_c_m << " |\n";
    html << "<tr><td>" << r.material << "</td><td>" << num(d * 1e3, 3) << " (" << r.mean_used
         << " mean)</td><td style='background:" << (s_ok ? colour_pass : colour_fail) << "'>" << num(r.s, 3) << " ("
         << r.paper_s << ")</td><td>" << r.z << "</td><td>" << r.phi << "</td><td>" << r.mu
         << "</td><td style='background:" << (c_ok ? colour_pass : colour_fail) << "'>" << num(r.c_th, 4) << " ("
         << r.paper_c_th << ")</td><td>" << r.paper_c_m << "</td></tr>";
  }
  // The simulation column again, with the runs' own z, mu and phi in Eq. cth, against the runs' c_m.
  for (const auto& a : analyses)
    if (a.experiment == "yield-loci")
      if (const auto m = measured_cohesion(a)) {
        bool ok = false;  // coloured by the check that judges it
        for (const auto& c : checks) ok = ok || (c.id == "table2.c_th_measured" && c.verdict == Verdict::pass);
        md << "| simulation, measured (" << m->cases << " saturated runs) | " << num(m->mean_diameter * 1e3, 3)
           << " (volume mean) | " << num(m->s, 3) << " | " << num(m->z, 3) << " | " << num(m->phi, 3) << " | "
           << num(m->mu, 3) << " | " << num(m->c_th, 4) << " | " << num(m->c_m, 4) << " (ours) |\n";
        html << "<tr><td>simulation, measured (" << m->cases << " saturated runs)</td><td>"
             << num(m->mean_diameter * 1e3, 3) << " (volume mean)</td><td>" << num(m->s, 3) << "</td><td>"
             << num(m->z, 3) << "</td><td>" << num(m->phi, 3) << "</td><td>" << num(m->mu, 3)
             << "</td><td style='background:" << (ok ? colour_pass : colour_fail) << "'>" << num(m->c_th, 4)
             << "</td><td>" << num(m->c_m, 4) << " (ours)</td></tr>";
      }
  html << "</table>";
  for (const auto& [id, study] : studies) study_section(study, id, dir, figures, md, html, colour_pass, colour_fail);
  fig13_per_stress(in, analyses, checks, md, html);
  const std::size_t before_capillary = figures.size();
  capillary_section(in, analyses, dir, figures, md, html);
  summary.figures += figures.size() - before_capillary;

  md << "\n## Figures\n\n";
  html << "<h2 id='figures'>Figures</h2>";
  for (const auto& f : figures) {
    if (f.png.empty()) {  // a figure that could not be drawn says why
      md << "### " << f.paper << "\n\n" << f.caption << "\n\n";
      html << "<h3 id='" << anchor_of(f.paper) << "'>" << f.paper << "</h3><p>" << escape(f.caption) << "</p>";
      continue;
    }
    md << "### " << f.paper << "\n\n![" << f.paper << "](" << f.png.filename().string() << ")\n\n"
       << f.caption << " Data:";
    html << "<h3 id='" << anchor_of(f.paper) << "'>" << f.paper << "</h3><img alt='" << f.paper
         << "' src='data:image/png;base64," << base64(read_binary(f.png)) << "'><p>" << escape(f.caption) << " Data:";
    for (const auto& d : f.data) {
      md << " [" << d.filename().string() << "](" << d.filename().string() << ")";
      html << " <a href='" << d.filename().string() << "'>" << d.filename().string() << "</a>";
    }
    if (f.has_svg) md << " (SVG: [" << f.png.stem().string() << ".svg](" << f.png.stem().string() << ".svg))";
    md << "\n\n";
    html << "</p>";
  }

  // Which tangential law the cases ran (docs/physics.md, "Tangential force"), counted over every case.
  std::map<std::string, std::size_t> laws;
  for (const auto& experiment : analyses)
    for (const auto& c : experiment.cases) ++laws[c.tangential_law];
  std::string laws_used;
  for (const auto& [law, count] : laws)
    laws_used += (laws_used.empty() ? "" : ", ") + law + " (" + std::to_string(count) + " cases)";
  md << "## Tangential contact law\n\nThis run's shear cases used: " << (laws_used.empty() ? "none ran" : laws_used)
     << ". The default is the spring law (Cundall-Strack with the Coulomb cap): it gives static friction, "
        "which a rate-independent quasi-static shear with a cohesionless dry yield locus needs. The viscous law "
        "(the paper's sentence read literally: no spring, viscous up to the Coulomb cap) remains selectable with "
        "`contact.tangential: viscous`; without static friction the friction a contact mobilizes depends on its "
        "sliding speed, so tau_m depends on the shear velocity and a dry locus gains a false intercept. The two laws "
        "side by side at five shear velocities: tests/bench/README.md, \"Tangential law against shear velocity\".\n\n";
  html << "<h2>Tangential contact law</h2><p>This run's shear cases used: "
       << escape(laws_used.empty() ? "none ran" : laws_used)
       << ". The default is the spring law (Cundall-Strack with the Coulomb cap): it gives static friction, which a "
          "rate-independent quasi-static shear with a cohesionless dry yield locus needs. The viscous law (the paper's "
          "sentence read literally) remains selectable with <code>contact.tangential: viscous</code>; the two side by "
          "side "
          "at five shear velocities are in tests/bench/README.md.</p>";

  const std::string notes = R"(## Replication notes
- **s and <d> of the simulation mix.** Table II's s = 0.79 is what the number distribution of 50/30/20 % by volume of 2/1.5/1 mm gives (0.796), while its <d> = 1.65 mm is the volume-weighted mean; with the number mean (1.30 mm) c_th would be 151 Pa instead of 119 Pa.
- **z = 8 versus 9.** The text gives z = 8 at w = 0.01 after attribution, Table II z = 9; c_th scales with z, so 8 would give 106 Pa.
- **The sand gradation is reconstructed.** No smooth distribution on 0.1-0.4 mm gives both <d> = 0.16 mm and s = 0.50; the card's three-class gradation does (materials/cards/sand.yaml).
- **kappa.** Eq. cohesion-law gives kappa = 0.393 to 0.413 N/m over V* = 1e-1 .. 1e-4; Table II's column uses 0.4.

## Parameters the paper leaves open, and the values used
Shear velocity 20 mm/s (inertial number 4e-3 to 7e-3 with gamma_dot = v / (10 <d>)); restitution e_n = 0.3; tangential spring k_t = 2/7 k_n with damping gamma_t = gamma_n; smooth walls (wall friction 0: with 0.4 the slope at the paper's scale was 0.62 against its 0.48, docs/physics.md); a Newtonian lid of a tenth of the grains' mass under the constant load, free to ride sideways on the grains (only the upper ring is pulled; tau is its pull over the section); consolidation at 300 Pa, frictionless until phi = 0.6; before shearing, 2 ms under the case's load and then on until at rest (the lid's push within 2 % of the load and the lid sinking slower than v/4 over two 1 ms windows, at most 0.2 s); glass density 2500 kg/m^3; the three confining stresses 200, 400, 600 Pa and the water contents of Fig. 10 (see experiments/yield-loci.yaml). The quick profile shrinks the cell to 20 mm (6 + 4 mm high, about 1,270 grains), prepares with dt = 2 us and shears 4 mm with dt = 4 us and records every 0.1 mm (Fig. 9 and Fig. 17 keep finer records): the time step, records and distance are the speed/accuracy study's choice, the diameter is the time budget's (speed.chosen_within says how far it is from the paper's 46 mm).
)";
  md << notes;
  std::string notes_html = escape(notes);
  html << "<pre style='white-space:pre-wrap'>" << notes_html << "</pre></body></html>\n";

  summary.markdown = dir / "report.md";
  summary.html = dir / "report.html";
  plots::write_text(summary.markdown, md.str());
  plots::write_text(summary.html, html.str());
  return summary;
}

}  // namespace pendular
