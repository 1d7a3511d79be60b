#include "report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <tuple>

#include "render/image.hpp"
#include "render/renders.hpp"
#include "render/snapshot_scene.hpp"
#include "report/annotations.hpp"
#include "store/case_layout.hpp"
#include "store/experiment_layouts.hpp"
#include "store/hdf5_file.hpp"
#include "validation/fabric.hpp"
#include "validation/fits.hpp"
#include "validation/force_pdf.hpp"

namespace pendular::report {

namespace fs = std::filesystem;

PlannedFigure planned(plots::Figure plot, std::string label, std::string caption, std::vector<fs::path> data) {
  PlannedFigure p;
  p.shown.label = std::move(label);
  p.shown.caption = std::move(caption);
  p.shown.png = plot.output.string() + ".png";
  p.shown.data = std::move(data);
  p.plot = std::move(plot);
  return p;
}

PlannedFigure planned_missing(std::string label, std::string why) {
  return {missing_figure(std::move(label), std::move(why)), std::nullopt};
}

std::vector<Figure> draw_all(std::vector<PlannedFigure> figures) {
  std::vector<Figure> shown;
  for (auto& f : figures) {
    if (f.plot) try {
        plots::draw(*f.plot);
      } catch (const std::exception& e) {  // one figure gnuplot cannot draw does not take the report down
        f.shown = missing_figure(f.shown.label, std::string("gnuplot could not draw it: ") + e.what());
      }
    shown.push_back(std::move(f.shown));
  }
  return shown;
}

namespace {

const ExperimentAnalysis* analysis_of(const FigureInputs& in, const std::string& experiment) {
  for (const auto& a : in.analyses)
    if (a.experiment == experiment && !a.cases.empty()) return &a;
  return nullptr;
}

// Why a figure drawn from one file of an experiment is missing.
std::string not_written(const fs::path& file, const std::string& experiment) {
  return "no " + file.string() + " (experiments/" + experiment + ".yaml has not run into this directory)";
}

std::string not_run(const std::string& experiment) {
  return "no case of " + experiment + " is in this results directory (experiments/" + experiment +
         ".yaml has not run into it)";
}

// The run an analysis manifest names, or why there is none.
struct Chosen {
  const CaseStrength* run = nullptr;
  const AnalysisSpec* spec = nullptr;
  std::string why_none;
};
Chosen chosen_case(const FigureInputs& in, const std::string& manifest) {
  const auto spec = in.specs.find(manifest);
  if (spec == in.specs.end())
    return {nullptr, nullptr,
            "experiments/" + manifest + ".yaml, which names the run this figure draws, was not loaded"};
  if (const CaseStrength* c = analysed_case(in.analyses, spec->second)) return {c, &spec->second, ""};
  return {nullptr, &spec->second,
          "the case experiments/" + manifest + ".yaml names (of " + spec->second.of +
              ", w = " + num(spec->second.water_content) + ", " +
              (std::isnan(spec->second.confining_stress) ? std::string("any stress")
                                                         : num(spec->second.confining_stress) + " Pa") +
              ") is not among this directory's results: " + not_run(spec->second.of)};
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

plots::Figure plot_of(fs::path output, std::string title, std::string x, std::string y, bool log_x = false) {
  plots::Figure f;
  f.output = std::move(output), f.title = std::move(title), f.x_label = std::move(x), f.y_label = std::move(y);
  f.log_x = log_x;
  return f;
}

// Fig. 8: capillary force against the gap.
std::vector<PlannedFigure> capillary_force_figure(const FigureInputs& in) {
  const fs::path file = in.results / "capillary-law" / store::CapillaryCurveTable::file;
  if (!fs::exists(file)) return {planned_missing("Fig. 8", not_written(file, "capillary-law"))};
  store::CapillaryCurveTable curves;
  curves.read(store::File::open(file));
  const auto &gap = curves.gap, &volume = curves.volume, &force = curves.force;
  plots::Figure fig =
      plot_of(in.dir / "fig8", "Fig. 8: capillary force against the gap (R = 1 mm)", "gap (mm)", "f_n^c (mN)");
  std::vector<fs::path> data;
  for (std::size_t v = 0; v < volume.size(); ++v) {
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < gap.size(); ++k)
      if (force[v * gap.size() + k] != 0.0) rows.push_back({gap[k] * 1e3, force[v * gap.size() + k] * 1e3});
    const fs::path csv = in.dir / ("fig8_volume" + std::to_string(v) + ".csv");
    plots::write_csv(csv, "gap_mm,force_mN", rows);
    fig.curves.push_back({csv, 1, 2, "V_b = " + num(volume[v] * 1e9, 3) + " mm^3", "lines"});
    data.push_back(csv);
  }
  return {planned(std::move(fig), "Fig. 8",
                  "Eq. cohesion-law for increasing bridge volumes; each curve stops at its rupture distance.", data)};
}

// Figs. 9 and 17: tau against the shear distance, one curve per case of the experiment.
PlannedFigure shear_curves(const FigureInputs& in, const std::string& experiment, const std::string& label,
                           const std::string& stem, const std::string& caption,
                           std::vector<plots::ReferenceLine> references) {
  const ExperimentAnalysis* a = analysis_of(in, experiment);
  if (!a) return planned_missing(label, not_run(experiment));
  plots::Figure fig =
      plot_of(in.dir / stem, label + ": shear stress against shear distance", "delta_l / <d>", "tau (Pa)");
  std::vector<fs::path> data;
  for (const auto& c : a->cases) {
    const fs::path csv =
        case_series_csv(c.file, fig.output.string() + "_" + c.id + ".csv", {&store::SeriesColumns::tau});
    fig.curves.push_back({csv, 1, 2, c.id, "lines"});
    data.push_back(csv);
  }
  fig.references = std::move(references);
  return planned(std::move(fig), label, caption, data);
}

std::vector<PlannedFigure> stress_strain_figure(const FigureInputs& in) {
  return {shear_curves(in, "stress-strain", "Fig. 9", "fig9",
                       "tau against delta_l / <d> at 300 Pa, dry and wet (paper: common initial rise to about " +
                           paper_value(in.checks, "fig9.common_rise", " Pa") + ", steady state by <d>, no wet peak).",
                       paper_lines(in.checks, {{"fig9.common_rise", "end of the initial rise"}}, " Pa"))};
}

// A check's measured value with its 95 % interval as the checks judged it, for a caption.
std::string judged_value(const std::vector<CheckResult>& checks, const std::string& id) {
  for (const auto& c : checks)
    if (c.id == id && c.verdict != Verdict::not_run)
      return num(c.measured, 3) +
             (c.low && c.high ? " (95 %: " + num(*c.low, 3) + " to " + num(*c.high, 3) + ")"
                              : std::string(" (no error)")) +
             ", " + verdict_name(c.verdict);
  return "not measured";
}

std::vector<PlannedFigure> half_bonds_figure(const FigureInputs& in) {
  // The records carry no error of their own; the shares the checks read from them do (block averaging).
  return {shear_curves(in, "half-bonds", "Fig. 17", "fig17",
                       "tau against delta_l / <d>: dry, wet, and wet with half the bonds removed (method 2). The "
                       "half-bonds sample's early share of the full cohesion: " +
                           judged_value(in.checks, "fig17.initial_half") +
                           "; its rise to the steady share: " + judged_value(in.checks, "fig17.recovers") + ".",
                       {})};
}

// Fig. 10: yield loci (a) and c(w) (b).
std::vector<PlannedFigure> yield_loci_figures(const FigureInputs& in) {
  const ExperimentAnalysis* a = analysis_of(in, "yield-loci");
  if (!a) return {planned_missing("Fig. 10", not_run("yield-loci"))};
  if (a->cohesion.empty())
    return {planned_missing("Fig. 10", "the yield loci have no fit: no water content of the " +
                                           std::to_string(a->cases.size()) +
                                           " yield-loci cases here has two or more confining stresses")};
  plots::Figure loci = plot_of(in.dir / "fig10a", "Fig. 10(a): yield loci", "sigma (Pa)", "tau_m (Pa)");
  std::vector<fs::path> loci_data;
  for (const auto& p : a->cohesion) {
    std::vector<std::vector<double>> rows;
    for (const auto& c : a->cases)
      if (c.water_content == p.water_content && c.method == p.method)
        rows.push_back({c.sigma, c.tau.mean, c.tau.standard_deviation, c.tau.standard_error, c.tau.error_dof,
                        c.tau.error_converged ? 1.0 : 0.0});
    const fs::path csv = in.dir / ("fig10a_w" + num(p.water_content) + ".csv");
    // tau_m's standard error over the steady window, corrected for the records' correlation by block
    // averaging (fits.hpp, block_standard_error), with its dof and whether the blocks outgrew the
    // correlation (0: too few records, a lower bound); the bars are one standard error.
    plots::write_csv(csv, "sigma_Pa,tau_m_Pa,tau_sd_Pa,tau_m_error_Pa,tau_m_error_dof,tau_m_error_converged", rows);
    const fs::path line = in.dir / ("fig10a_w" + num(p.water_content) + "_fit.csv");
    plots::write_csv(
        line, "sigma_Pa,tau_fit_Pa",
        {{0.0, p.fit.intercept}, {rows.back()[0] * 1.1, p.fit.intercept + p.fit.slope * rows.back()[0] * 1.1}});
    const bool bars = std::all_of(rows.begin(), rows.end(), [](const auto& row) { return std::isfinite(row[3]); });
    loci.curves.push_back({csv, 1, 2, "w = " + num(p.water_content) + (bars ? "" : " (no error: a single record)"),
                           bars ? "yerrorbars pointsize 1.5" : "points pointsize 1.5", 0, bars ? 4 : 0});
    const double dof = static_cast<double>(p.fit.points) - 2;
    loci.curves.push_back({line, 1, 2,
                           "fit: mu = " + with_error(p.fit.slope, p.fit.slope_error, dof, 3) +
                               ", c = " + with_error(p.fit.intercept, p.fit.intercept_error, dof, 3) + " Pa" +
                               (dof > 0 ? " (95 %)" : ""),
                           "lines"});
    loci_data.push_back(csv);
  }
  // The paper's slope, as the dry locus it implies (tau = mu sigma, no cohesion without liquid).
  if (const auto mu = reference_of(in.checks, "fig10.mu")) {
    double widest = 0;
    for (const auto& c : a->cases) widest = std::max(widest, c.sigma);
    const fs::path line = in.dir / "fig10a_paper_slope.csv";
    plots::write_csv(line, "sigma_Pa,tau_Pa", {{0.0, 0.0}, {widest * 1.1, *mu * widest * 1.1}});
    loci.curves.push_back({line, 1, 2, "paper: mu = " + num(*mu, 3) + " (a dry locus through 0)",
                           "lines dashtype 2 linewidth 2 linecolor rgb 'black'"});
    loci_data.push_back(line);
  }
  std::vector<std::vector<double>> rows;
  for (const auto& p : a->cohesion)
    rows.push_back({p.water_content, p.fit.intercept, p.fit.intercept_error, p.load_fit.intercept,
                    p.load_fit.intercept_error, p.fit.slope, p.load_fit.slope});
  const fs::path csv = in.dir / "fig10b.csv";
  plots::write_csv(csv, "water_content,c_Pa,c_error_Pa,c_load_only_Pa,c_load_only_error_Pa,mu,mu_load_only", rows);
  plots::Figure cw =
      plot_of(in.dir / "fig10b", "Fig. 10(b): Coulomb cohesion against water content", "w", "c (Pa)", true);
  // Bars: each intercept's standard error; a line through two stresses has none, and gnuplot would
  // leave out a point whose bar is NaN, so such a curve is drawn without bars and says so.
  const auto bars = [&](std::size_t column) {
    return std::all_of(rows.begin(), rows.end(), [&](const auto& row) { return std::isfinite(row[column]); });
  };
  const std::string no_bars = ", no bars (2 stresses)";
  cw.curves = {
      {csv, 1, 2, "c(w), sigma at the shear plane (the checks')" + (bars(2) ? "" : no_bars),
       bars(2) ? "yerrorlines pointsize 1.5" : "linespoints pointsize 1.5", 0, bars(2) ? 3 : 0},
      {csv, 1, 4, "c(w), sigma = N/S (the load on top)" + (bars(4) ? "" : no_bars),
       bars(4) ? "yerrorlines pointsize 1.2 dashtype 3" : "linespoints pointsize 1.2 dashtype 3", 0, bars(4) ? 5 : 0}};
  std::vector<fs::path> cw_data{csv};
  {  // c_m as measured: the plateau over its water contents, with its 95 % interval beside it.
    const Plateau& plateau = a->plateau;
    double wettest = plateau.from_water;
    for (const auto& p : a->cohesion) wettest = std::max(wettest, p.water_content);
    const bool has_error = plateau.dof > 0 && std::isfinite(plateau.standard_error);
    const double half = has_error ? t_factor_95(plateau.dof) * plateau.standard_error : 0.0;
    const fs::path plateau_csv = in.dir / "fig10b_plateau.csv";
    plots::write_csv(plateau_csv, "water_content,c_m_Pa,c_m_low_Pa,c_m_high_Pa",
                     {{plateau.from_water, plateau.value, plateau.value - half, plateau.value + half},
                      {wettest, plateau.value, plateau.value - half, plateau.value + half}});
    cw.curves.push_back(
        {plateau_csv, 1, 2,
         "c_m, the plateau (w >= " + num(plateau.from_water) + "): " +
             with_error(plateau.value, plateau.standard_error, plateau.dof, 3) + " Pa" + (has_error ? " (95 %)" : ""),
         "linespoints pointtype 7 linewidth 3 linecolor rgb 'dark-green'"});  // one water content: a point
    if (has_error)
      for (const int column : {3, 4})
        cw.curves.push_back({plateau_csv, 1, column, column == 3 ? "its 95 % interval" : "",
                             "lines dashtype 3 linewidth 2 linecolor rgb 'dark-green'"});
    cw_data.push_back(plateau_csv);
  }
  cw.references = paper_lines(in.checks, {{"fig10.c_m", "c_m"}}, " Pa");
  cw.extra = "set key bottom right box opaque";  // c rises with w: the top left holds the saturated points
  return {planned(std::move(loci), "Fig. 10(a)",
                  "Steady shear strength against the normal stress at the walls, one line per water content (least "
                  "squares; the paper's slope mu = " +
                      paper_value(in.checks, "fig10.mu") +
                      "). Bars: tau_m's standard error over the steady state, corrected for the records' correlation "
                      "by block averaging; the fits' mu and c with their 95 % intervals.",
                  loci_data),
          planned(std::move(cw), "Fig. 10(b)",
                  "Coulomb cohesion c(w); the paper saturates at c_m = " + paper_value(in.checks, "fig10.c_m", " Pa") +
                      " by w_m < " + paper_value(in.checks, "fig10.w_m") +
                      " (check fig10.w_m). Bars: one standard error of each intercept; the green line is our c_m, "
                      "the inverse-variance-weighted plateau of c at and beyond its w_m, with its 95 % interval "
                      "(check fig10.c_m). Two readings of sigma: the experiments' N/S + rho g h (at the shear plane, "
                      "which the checks use, since Table II judges simulations and experiments by one model) and N/S "
                      "alone (the paper's words for its simulations, a constant load on top); they differ by about mu "
                      "times the weight above the plane over S. Both fits are in fig10b.csv and in `pendular analyze`.",
                  cw_data)};
}

// Fig. 11: the compressive and tensile networks of a case's last snapshot in a thin vertical layer
// (two mean diameters around the cell's axis), with the bonds drawn listed beside them.
std::vector<PlannedFigure> force_network_figures(const FigureInputs& in) {
  const Chosen chosen = chosen_case(in, "force-network");
  if (!chosen.run) return {planned_missing("Fig. 11", chosen.why_none)};
  const CaseStrength& c = *chosen.run;
  const AnalysisSpec& spec = *chosen.spec;
  render::SnapshotScene scene;
  try {
    scene = store::load_snapshot_scene(c.file);
  } catch (const std::exception& e) {
    return {planned_missing("Fig. 11", "the last snapshot of " + c.id + " could not be read: " + e.what())};
  }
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
  const fs::path csv = in.dir / "fig11_slab_bonds.csv";
  plots::write_csv(csv, "x1_mm,z1_mm,x2_mm,z2_mm,normal_force_N", rows);
  std::vector<PlannedFigure> figures;
  const std::pair<render::NetworkKind, const char*> kinds[2] = {{render::NetworkKind::compressive, "a"},
                                                                {render::NetworkKind::tensile, "b"}};
  for (const auto& [kind, letter] : kinds) {
    const std::string label = std::string("Fig. 11(") + letter + ")";
    render::NetworkOptions network;
    network.kind = kind;
    network.weak_fraction = spec.weak_fraction;
    render::RenderStats stats;
    const fs::path png = in.dir / (std::string("fig11") + letter + ".png");
    try {
      render::write_png(png, render::render_network(scene, network, view, &stats));
    } catch (const std::exception& e) {  // a render is an illustration: its failure is shown, not fatal
      figures.push_back(planned_missing(label, std::string("the OSMesa render failed: ") + e.what()));
      continue;
    }
    const std::string what = kind == render::NetworkKind::compressive ? "Compressive" : "Tensile";
    PlannedFigure f;
    f.shown.label = label;
    f.shown.caption = what + " force network of " + c.id + " at the end of shearing (" +
                      num(scene.shear_distance * 1e3, 3) + " mm), in a vertical layer " +
                      num(2e3 * spec.slab_diameters * mean_radius, 2) +
                      " mm thick around the cell's axis; bonds below " + num(spec.weak_fraction, 3) +
                      " x the mean force of their kind are left out, as the paper leaves out the weak forces (" +
                      std::to_string(stats.bonds_drawn) + " drawn, " + std::to_string(stats.bonds_left_out) +
                      " left out). Off-screen OSMesa render.";
    f.shown.png = png;
    f.shown.data = {csv};
    f.shown.has_svg = false;
    figures.push_back(std::move(f));
  }
  return figures;
}

// Fig. 12: partial coordination numbers of the case coordination.yaml names.
std::vector<PlannedFigure> coordination_figure(const FigureInputs& in) {
  const Chosen chosen = chosen_case(in, "coordination");
  if (!chosen.run) return {planned_missing("Fig. 12", chosen.why_none)};
  const fs::path z = case_series_csv(chosen.run->file, in.dir / "fig12.csv",
                                     {&store::SeriesColumns::z_contact_compressive,
                                      &store::SeriesColumns::z_contact_tensile, &store::SeriesColumns::z_gap});
  plots::Figure fig = plot_of(in.dir / "fig12", "Fig. 12: partial coordination numbers (" + chosen.run->id + ")",
                              "delta_l / <d>", "bonds per grain");
  fig.curves = {{z, 1, 2, "z c+ (contact, compressive)", "lines"},
                {z, 1, 3, "z c- (contact, tensile)", "lines"},
                {z, 1, 4, "z- (across a gap)", "lines"}};
  fig.references = paper_lines(in.checks, {{"fig12.z_gap", "z^-"}});
  return {planned(std::move(fig), "Fig. 12",
                  "z^{c+}, z^{c-}, z^- during shear (paper: z^- about 1, z^{c-} falls, z^{c+} about constant).", {z})};
}

// A snapshot holds too few forces for a distribution below this many.
constexpr std::size_t fewest_forces = 100;

// The last snapshot of the run an analysis manifest names, or why there is none to draw from.
struct LastSnapshot {
  const CaseStrength* run = nullptr;
  SnapshotForces forces;
  std::string why_none;
};
LastSnapshot last_snapshot_of(const FigureInputs& in, const std::string& manifest, const std::string& what,
                              const std::string& drawn) {
  const Chosen chosen = chosen_case(in, manifest);
  if (!chosen.run) return {nullptr, {}, chosen.why_none};
  SnapshotForces forces = last_snapshot_forces(chosen.run->file);
  if (forces.normal_force.size() < fewest_forces)
    return {nullptr,
            {},
            "the last snapshot of " + chosen.run->id + " holds " + std::to_string(forces.normal_force.size()) + " " +
                what + ", fewer than the " + std::to_string(fewest_forces) + " a " + drawn + " is drawn from"};
  return {chosen.run, std::move(forces), ""};
}

// Fig. 13: the normal force distribution of the last snapshot on three scales, and its exponents
// at every snapshot.
std::vector<PlannedFigure> force_pdf_figures(const FigureInputs& in) {
  const LastSnapshot last = last_snapshot_of(in, "force-pdf", "forces", "distribution");
  if (!last.run) return {planned_missing("Fig. 13", last.why_none)};
  const CaseStrength* c = last.run;
  const SnapshotForces& s = last.forces;
  double mean = 0, lowest = 0, highest = 0;
  for (double f : s.normal_force) mean += f, lowest = std::min(lowest, f), highest = std::max(highest, f);
  mean /= static_cast<double>(s.normal_force.size());
  const Histogram linear = force_histogram(s.normal_force, mean, lowest / mean, highest / mean, 40, false);
  const Histogram logarithmic = force_histogram(s.normal_force, mean, 0.01, std::max(1.1, highest / mean), 30, true);
  std::vector<std::vector<double>> pdf_rows, log_rows;
  for (std::size_t k = 0; k < linear.center.size(); ++k)
    if (linear.count[k] > 0) pdf_rows.push_back({linear.center[k], linear.density[k]});
  for (std::size_t k = 0; k < logarithmic.center.size(); ++k)
    if (logarithmic.count[k] > 0) log_rows.push_back({logarithmic.center[k], logarithmic.density[k]});
  const fs::path pdf_csv = in.dir / "fig13.csv", log_csv = in.dir / "fig13_logbins.csv";
  plots::write_csv(pdf_csv, "f_over_mean,P", pdf_rows);
  plots::write_csv(log_csv, "f_over_mean,P", log_rows);
  const auto& snapshot_fits = snapshot_pdf_fits(c->file);  // the fits the checks judge
  const ForcePdfFit fit = snapshot_fits.back().fit;
  const std::string fits = "alpha = " + num(fit.alpha.value, 3) + ", beta = " + num(fit.beta.value, 3) +
                           ", gamma = " + num(fit.gamma.value, 3);
  plots::Figure lin =
      plot_of(in.dir / "fig13a", "Fig. 13(a): P(f_n / <f_n>), linear (" + c->id + ")", "f_n / <f_n>", "P");
  lin.curves = {{pdf_csv, 1, 2, "P, " + std::to_string(s.normal_force.size()) + " forces", "linespoints"}};
  plots::Figure loglin = lin;
  loglin.output = in.dir / "fig13b";
  loglin.title = "Fig. 13(b): log-linear (" + fits + ")";
  loglin.log_y = true;
  plots::Figure loglog = plot_of(in.dir / "fig13c", "Fig. 13(c): log-log, f_n > 0", "f_n / <f_n>", "P", true);
  loglog.curves = {{log_csv, 1, 2, "P over log bins", "linespoints"}};
  loglog.log_y = true;
  std::vector<PlannedFigure> figures;
  figures.push_back(planned(std::move(lin), "Fig. 13",
                            "Normal force distribution of the last snapshot of " + c->id + " (" + fits +
                                "; paper: alpha ~ " + paper_value(in.checks, "fig13.alpha") + ", beta ~ " +
                                paper_value(in.checks, "fig13.beta") + ", gamma ~ " +
                                paper_value(in.checks, "fig13.gamma") + ").",
                            {pdf_csv, log_csv}));
  figures.push_back(planned(std::move(loglin), "Fig. 13 (log-linear)",
                            "The same distribution on a log-linear scale: the exponential tail for f_n > <f_n>.",
                            {pdf_csv}));
  figures.push_back(planned(std::move(loglog), "Fig. 13 (log-log)",
                            "The same distribution over log-spaced bins, positive forces: the power law below <f_n>.",
                            {log_csv}));
  // The exponents at every snapshot: "robust during shear".
  if (snapshot_fits.size() < 2) {
    figures.push_back(planned_missing("Fig. 13 (over the run)",
                                      c->id + " has " + std::to_string(snapshot_fits.size()) +
                                          " snapshot with a fit; the exponents over the run need two or more"));
    return figures;
  }
  std::vector<std::vector<double>> exponent_rows;
  for (const auto& snap : snapshot_fits) {
    const ForcePdfFit& f = snap.fit;
    exponent_rows.push_back({snap.shear_distance / c->mean_diameter, f.alpha.value, f.alpha.error, f.beta.value,
                             f.beta.error, f.gamma.value, f.gamma.error, static_cast<double>(snap.forces)});
  }
  const fs::path exponents_csv = in.dir / "fig13_exponents.csv";
  plots::write_csv(exponents_csv, "shear_distance_over_d,alpha,alpha_error,beta,beta_error,gamma,gamma_error,forces",
                   exponent_rows);
  plots::Figure ex =
      plot_of(in.dir / "fig13d", "Fig. 13: the exponents of Eq. force_pdf at every snapshot (" + c->id + ")",
              "delta_l / <d>", "exponent");
  ex.curves = {{exponents_csv, 1, 2, "alpha", "linespoints pointsize 1.5"},
               {exponents_csv, 1, 4, "beta", "linespoints pointsize 1.5"},
               {exponents_csv, 1, 6, "gamma", "linespoints pointsize 1.5"}};
  ex.references = paper_lines(in.checks, {{"fig13.alpha", "alpha"}, {"fig13.beta", "beta"}, {"fig13.gamma", "gamma"}});
  figures.push_back(planned(std::move(ex), "Fig. 13 (over the run)",
                            "alpha, beta and gamma fitted at every stored snapshot of " + c->id +
                                "; the paper finds them robust during shear.",
                            {exponents_csv}));
  return figures;
}

// Fig. 14: polar diagrams of bond directions at the end of the run fabric.yaml names.
std::vector<PlannedFigure> fabric_figures(const FigureInputs& in) {
  const LastSnapshot last = last_snapshot_of(in, "fabric", "bonds", "fabric");
  if (!last.run) return {planned_missing("Fig. 14", last.why_none)};
  const CaseStrength* c = last.run;
  const SnapshotForces& s = last.forces;
  const auto classes = bond_fabric(s.branch, s.normal_force);
  auto polar_csv = [&](const std::string& name, const std::vector<double>& h) {
    std::vector<std::vector<double>> turn_rows;  // a direction histogram over [0, 180), drawn over the full turn
    const double width = 180.0 / static_cast<double>(h.size());
    for (int turn = 0; turn < 2; ++turn)
      for (std::size_t k = 0; k < h.size(); ++k)
        turn_rows.push_back({turn * 180.0 + (static_cast<double>(k) + 0.5) * width, h[k]});
    turn_rows.push_back(turn_rows.front());
    const fs::path path = in.dir / ("fig14_" + name + ".csv");
    plots::write_csv(path, "angle_deg,probability_over_mean", turn_rows);
    return path;
  };
  plots::Figure vertical = plot_of(
      in.dir / "fig14b", "Fig. 14(b): bond directions in the vertical plane along the shear (x right, z up)", "", "");
  vertical.polar = true;
  std::vector<fs::path> vertical_data;
  std::string angles;
  for (const auto& k : classes) {
    if (k.name == "all") continue;
    const fs::path class_csv = polar_csv("vertical_" + k.name, k.vertical_histogram);
    vertical.curves.push_back({class_csv, 1, 2, k.name + " (" + std::to_string(k.bonds) + ")", "lines linewidth 2"});
    vertical_data.push_back(class_csv);
    angles += (angles.empty() ? "" : "; ") + k.name + ": axis " + num(k.vertical_angle, 3) + " deg, anisotropy " +
              num(k.vertical_anisotropy, 2);
  }
  const fs::path shear_plane = polar_csv("horizontal_all", classes[0].horizontal_histogram);
  const fs::path vertical_all = polar_csv("vertical_all", classes[0].vertical_histogram);
  plots::Figure all =
      plot_of(in.dir / "fig14a", "Fig. 14(a): all bond directions, vertical plane and shear plane", "", "");
  all.curves = {{vertical_all, 1, 2, "vertical plane (xz)", "lines linewidth 2"},
                {shear_plane, 1, 2, "shear plane (xy)", "lines linewidth 2"}};
  all.polar = true;
  return {planned(std::move(all), "Fig. 14(a)",
                  "All bonds: anisotropic in the vertical plane (anisotropy " + num(classes[0].vertical_anisotropy, 2) +
                      "), nearly isotropic in the shear plane (" + num(classes[0].horizontal_anisotropy, 2) + ").",
                  {vertical_all, shear_plane}),
          planned(std::move(vertical), "Fig. 14(b)",
                  "Strong, weak and tensile bonds at the end of " + c->id + " (" + angles +
                      "; paper: strong at 45 deg, tensile perpendicular, weak nearly isotropic).",
                  vertical_data)};
}

// Fig. 16: z(w) from the attribution alone.
std::vector<PlannedFigure> wet_coordination_figure(const FigureInputs& in) {
  const fs::path file = in.results / "bond-attribution" / store::AttributionTable::file;
  if (!fs::exists(file)) return {planned_missing("Fig. 16", not_written(file, "bond-attribution"))};
  store::AttributionTable table;
  table.read(store::File::open(file));
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < table.water_content.size(); ++k)
    rows.push_back({table.water_content[k], table.coordination[k]});
  const fs::path csv = in.dir / "fig16.csv";
  plots::write_csv(csv, "water_content,z", rows);
  plots::Figure fig = plot_of(in.dir / "fig16", "Fig. 16: initial wet coordination number", "w", "z", true);
  fig.curves = {{csv, 1, 2, "z(w) after attribution", "linespoints pointsize 1.5"}};
  fig.references = paper_lines(in.checks, {{"fig16.z_at_0.01", "z at w = 0.01"}});
  return {planned(std::move(fig), "Fig. 16",
                  "Wet coordination number after the attribution alone (paper: rises and saturates; 8 at w = 0.01).",
                  {csv})};
}

// The stability map (experiments/stability.yaml): each run's class against dt / guide, per method.
std::vector<PlannedFigure> stability_figure(const FigureInputs& in) {
  const fs::path map = in.results / "stability" / store::StabilityMap::file;
  if (!fs::exists(map)) return {planned_missing("Stability map", not_written(map, "stability"))};
  const store::File h5 = store::File::open(map);
  store::StabilityMap table;
  table.read(h5);
  const auto &factor = table.time_step_factor, &method = table.method, &cls = table.verdict, &tau = table.tau_mean;
  const char* names[3] = {"stable", "inaccurate", "failed"};
  const char* point_types[3] = {"7", "9", "2"};
  std::vector<plots::Curve> curves;
  std::vector<fs::path> data;
  std::vector<std::vector<double>> all;
  for (std::size_t k = 0; k < factor.size(); ++k) all.push_back({factor[k], method[k], cls[k], tau[k]});
  const fs::path all_csv = in.dir / "stability_map.csv";
  plots::write_csv(all_csv, "time_step_over_guide,method,class,tau_mean_Pa", all);
  data.push_back(all_csv);
  for (int c = 0; c < 3; ++c) {
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < factor.size(); ++k)
      if (int(cls[k]) == c) rows.push_back({factor[k], method[k]});
    if (rows.empty()) continue;
    const fs::path csv = in.dir / (std::string("stability_") + names[c] + ".csv");
    plots::write_csv(csv, "time_step_over_guide,method", rows);
    curves.push_back({csv, 1, 2, names[c], std::string("points pointsize 2.5 pointtype ") + point_types[c]});
  }
  plots::Figure fig =
      plot_of(in.dir / "stability", "Stability map: shear time step over the guide of docs/physics.md (1 = the guide)",
              "dt / guide", "redistribution method");
  fig.curves = curves;
  fig.extra = "set yrange [0.5:2.5]\nset ytics 1\nset xrange [0:*]\nset offsets 0, 0.25, 0, 0";
  return {planned(std::move(fig), "Stability map",
                  "The short wet shear of experiments/stability.yaml at each time step and method: stable, "
                  "inaccurate (mean tau more than " +
                      num(100 * h5.double_attribute("tau_bound"), 2) +
                      " % off the smallest step's, or kinetic energy " + num(h5.double_attribute("energy_bound"), 2) +
                      " times it) or failed (the engine's stop). Manifests are refused above the guide unless "
                      "shear.force_time_step is set.",
                  data)};
}

struct PaperFigure {
  const char* label;
  std::vector<PlannedFigure> (*make)(const FigureInputs&);
};
// The paper's order; a new figure is one function and one row.
constexpr PaperFigure paper_figure_table[] = {
    {"Fig. 8", capillary_force_figure},  {"Fig. 9", stress_strain_figure},     {"Fig. 10", yield_loci_figures},
    {"Fig. 11", force_network_figures},  {"Fig. 12", coordination_figure},     {"Fig. 13", force_pdf_figures},
    {"Fig. 14", fabric_figures},         {"Fig. 16", wet_coordination_figure}, {"Fig. 17", half_bonds_figure},
    {"Stability map", stability_figure},
};

}  // namespace

std::vector<PlannedFigure> paper_figures(const FigureInputs& in) {
  std::vector<PlannedFigure> figures;
  for (const PaperFigure& row : paper_figure_table) {
    try {
      for (auto& f : row.make(in)) figures.push_back(std::move(f));
    } catch (const std::exception& e) {  // a damaged or foreign file: the figure says so and the others are drawn
      figures.push_back(planned_missing(row.label, std::string("its data could not be read: ") + e.what()));
    }
  }
  return figures;
}

std::vector<std::string> paper_figure_labels() {
  std::vector<std::string> labels;
  for (const PaperFigure& row : paper_figure_table) labels.emplace_back(row.label);
  return labels;
}

}  // namespace pendular::report
