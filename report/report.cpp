#include "report/report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "render/plots.hpp"
#include "report/annotations.hpp"
#include "report/capillary_reference.hpp"
#include "report/document.hpp"
#include "report/figures.hpp"
#include "store/case_layout.hpp"
#include "store/experiment_layouts.hpp"
#include "store/hdf5_file.hpp"
#include "validation/checker.hpp"
#include "validation/cohesion_model.hpp"
#include "validation/force_pdf.hpp"
#include "validation/results_analysis.hpp"
#include "validation/speed_accuracy.hpp"

namespace pendular {

namespace {

namespace fs = std::filesystem;
using report::Cell;
using report::code;
using report::link;
using report::num;
using report::Paragraph;
using report::plain;
using report::Section;
using report::Shade;
using report::strong;
using report::Table;
using report::with_error;

Paragraph text(std::string words) { return {{plain(std::move(words))}}; }

// What the stored files of each experiment directory record of their own cost: the shear cases'
// wall_time_s (any depth: the study keeps a directory a scene) and, under "samples", the samples'
// preparation_wall_time_s.
struct StoredCost {
  std::size_t files = 0;
  double seconds = 0;
};

std::map<std::string, StoredCost> stored_costs(const fs::path& results) {
  std::map<std::string, StoredCost> costs;
  if (!fs::is_directory(results)) return costs;
  for (const auto& dir : fs::directory_iterator(results)) {
    if (!dir.is_directory()) continue;
    const std::string name = dir.path().filename().string();
    const char* attribute = name == "samples" ? store::preparation_wall_time_attribute : "wall_time_s";
    for (const auto& entry : fs::recursive_directory_iterator(dir.path())) {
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

Shade shade_of(Verdict v) {
  return v == Verdict::pass ? Shade::pass : v == Verdict::fail ? Shade::fail : Shade::neutral;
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

// The report's first screen: one row per figure or table of the paper, with what the paper states,
// what this run measured, the verdicts, and the figure (a thumbnail in HTML).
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

Section paper_summary(const std::vector<CheckResult>& checks, const std::vector<report::Figure>& figures) {
  Table table;
  table.header = {"paper", "what", "the paper says", "this run", "verdict", "figure"};
  for (const PaperItem& item : paper_items) {
    std::vector<const CheckResult*> mine;
    for (const auto& c : checks)
      if (c.id.rfind(item.prefix, 0) == 0) mine.push_back(&c);
    std::size_t passed = 0, failed = 0, unresolved = 0, conflicting = 0;
    std::string says, ours;
    for (const CheckResult* c : mine) {
      passed += c->verdict == Verdict::pass, failed += c->verdict == Verdict::fail;
      unresolved += c->verdict == Verdict::unresolved;
      conflicting += c->verdict == Verdict::conflict;
      const std::string name = c->id.substr(std::string(item.prefix).size());
      says += (says.empty() ? "" : "; ") + name + " " + reference_text(*c);
      ours +=
          (ours.empty() ? "" : "; ") + name + " " +
          (c->verdict == Verdict::not_run
               ? std::string("not run")
               : num(c->measured, 3) +
                     (c->low && c->high ? " (" + num(*c->low, 3) + " to " + num(*c->high, 3) + ")" : std::string()) +
                     (c->one_packing ? ", " + packing_note(*c) : std::string()));
    }
    const std::string verdict =
        mine.empty()
            ? "no check (the paper shows pictures)"
            : std::to_string(passed) + " of " + std::to_string(mine.size()) + " pass" +
                  (unresolved ? ", " + std::to_string(unresolved) + " unresolved" : "") +
                  (conflicting ? ", " + std::to_string(conflicting) + " conflict with the paper's own numbers" : "");
    const Shade shade = mine.empty() || (failed == 0 && passed < mine.size()) ? Shade::neutral
                        : failed > 0                                          ? Shade::fail
                                                                              : Shade::pass;
    const report::Figure* shown = nullptr;
    const report::Figure* missing = nullptr;
    for (const auto& f : figures)
      if (labels_figure(item.label, f.label)) {
        if (f.drawn()) {
          shown = &f;
          break;
        }
        if (!missing) missing = &f;
      }
    Cell figure{mine.empty() ? "not drawn" : "no figure of its own"};
    if (shown)
      figure = {shown->label, Shade::none, report::anchor_of(shown->label), shown->png};
    else if (missing)
      figure = {"not drawn (why: " + missing->label + ")", Shade::none, report::anchor_of(missing->label)};
    else if (std::string(item.label) == "Table II")
      figure = {"the table below", Shade::none, "table-ii"};
    table.add({{item.label}, {item.what}, {says}, {ours}, {verdict}, figure}, shade);
  }
  return {"What reproduces",
          "what-reproduces",
          {table, Paragraph{{plain("Every check, with its tolerance and why: "), link("Verdicts", "#verdicts"),
                             plain(". The figures: "), link("Figures", "#figures"), plain(".")}}}};
}

std::string machine_line(int threads) {
  return std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores, " + std::to_string(threads) + " thread(s) used";
}

// This run's wall time covers only what it ran (a reused case costs nothing); the case files keep
// what each case cost when it ran, so a run finished over several sessions still shows its price.
Section cost_section(const ReportInputs& in) {
  std::map<std::string, StoredCost> stored = stored_costs(in.results);
  std::vector<std::string> experiments;
  for (const auto& t : in.timings) experiments.push_back(t.experiment);
  for (const auto& [name, cost] : stored)
    if (std::find(experiments.begin(), experiments.end(), name) == experiments.end()) experiments.push_back(name);
  Table table;
  table.header = {
      "experiment", "cases", "failed", "this run's wall time (s)", "case files", "their recorded wall time (s)"};
  for (const auto& name : experiments) {
    if (name == "samples") continue;
    const auto t = std::find_if(in.timings.begin(), in.timings.end(),
                                [&](const ExperimentTiming& x) { return x.experiment == name; });
    const bool ran = t != in.timings.end();
    const StoredCost& c = stored[name];
    table.add({{name},
               {ran ? std::to_string(t->cases) : ""},
               {ran ? std::to_string(t->failed) : ""},
               {ran ? num(t->wall_seconds, 4) : ""},
               {c.files ? std::to_string(c.files) : ""},
               {c.files ? num(std::round(c.seconds), 9) : ""}});
  }
  return {"Wall time per experiment",
          "wall-time",
          {text("This run's wall time, and what the stored case files record of their own shears (one thread each; a "
                "case resumed from a checkpoint records only its last part). Samples: " +
                std::to_string(stored["samples"].files) + " stored, " + num(std::round(stored["samples"].seconds), 9) +
                " s of preparation recorded. " +
                (std::isfinite(in.busy_cores)
                     ? "The manifests ran side by side on " + std::to_string(in.cores_available) +
                           " slot(s), the most work first: on average " + num(in.busy_slots, 3) + " of them held and " +
                           num(in.busy_cores, 3) + " cores busy (CPU time over wall time)."
                     : std::string("Nothing ran in this call (a report of stored results): no measure of busy "
                                   "cores."))),
           table}};
}

Section verdict_section(const std::vector<CheckResult>& checks) {
  Table table;
  table.header = {"check",     "verdict", "measured on", "measured",          "95 % interval",
                  "reference", "margin",  "source",      "why this tolerance"};
  for (const auto& c : checks) {
    const std::string verdict =
        c.verdict == Verdict::conflict && c.band_verdict
            ? std::string("conflicts with the paper (the band alone: ") + verdict_name(*c.band_verdict) + ")"
            : std::string(verdict_name(c.verdict));
    // The interval a three-way verdict is judged on, with what the value alone gives where that differs.
    const std::string interval =
        c.low && c.high ? num(*c.low, 4) + " to " + num(*c.high, 4) +
                              (c.point_verdict && *c.point_verdict != c.verdict
                                   ? std::string(" (the value alone: ") + verdict_name(*c.point_verdict) + ")"
                                   : std::string())
                        : std::string("none: compared as is");
    // A changed reading shows the previous one's verdict beside the new, for one release.
    std::string why = c.why;
    if (!c.conflict.empty()) why += " The paper contradicts itself here: " + c.conflict + ".";
    if (!c.previous_reading.empty())
      why += " Reading changed (previous: " + c.previous_reading + ", which gives " +
             (c.previous_verdict ? std::string(verdict_name(*c.previous_verdict)) + " at " + num(c.previous_measured)
                                 : std::string("not run")) +
             "): " + c.changed_because;
    const bool ran = c.verdict != Verdict::not_run;
    if (!why.empty() && why.back() != '.') why += '.';
    if (ran) why += " Uncertainty: " + c.uncertainty + ".";
    table.add({{c.id},
               {verdict},
               {ran ? packing_note(c) : ""},
               {ran ? num(c.measured) : ""},
               {ran ? interval : ""},
               {reference_text(c)},
               {ran ? num(c.margin, 3) : ""},
               {c.source},
               {why}},
              shade_of(c.verdict));
  }
  return {"Verdicts", "verdicts", {table}};
}

Section table2_section(const ReportInputs& in, const std::vector<ExperimentAnalysis>& analyses,
                       const std::vector<CheckResult>& checks) {
  std::vector<CohesionModelRow> rows;
  for (const auto& entry : fs::directory_iterator(in.cards))
    if (entry.path().extension() == ".yaml") rows.push_back(cohesion_model_row(load_material_card(entry.path())));
  std::sort(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.material < b.material; });
  Table table;
  table.header = {"material", "<d> (mm)", "s (paper)", "z", "phi", "mu", "c_th (Pa) (paper)", "c_m paper (Pa)"};
  for (const auto& r : rows) {
    const double d = r.mean_used == "volume" ? r.d_mean_volume : r.d_mean_number;
    const bool s_ok = std::abs(r.s - r.paper_s) / r.paper_s < 0.01,
               c_ok = std::abs(r.c_th - r.paper_c_th) / r.paper_c_th < 0.015;
    table.add({{r.material},
               {num(d * 1e3, 3) + " (" + r.mean_used + " mean)"},
               {num(r.s, 3) + " (" + num(r.paper_s) + ")", s_ok ? Shade::pass : Shade::fail},
               {num(r.z)},
               {num(r.phi)},
               {num(r.mu)},
               {num(r.c_th, 4) + " (" + num(r.paper_c_th) + ")", c_ok ? Shade::pass : Shade::fail},
               {num(r.paper_c_m)}});
  }
  // The simulation column again, with the runs' own z, mu and phi in Eq. cth, against the runs' c_m.
  for (const auto& a : analyses)
    if (a.experiment == "yield-loci")
      if (const auto m = measured_cohesion(a)) {
        bool ok = false;  // coloured by the check that judges it
        for (const auto& c : checks) ok = ok || (c.id == "table2.c_th_measured" && c.verdict == Verdict::pass);
        table.add({{"simulation, measured (" + std::to_string(m->cases) + " saturated runs)"},
                   {num(m->mean_diameter * 1e3, 3) + " (volume mean)"},
                   {num(m->s, 3)},
                   {num(m->z, 3)},
                   {num(m->phi, 3)},
                   {num(m->mu, 3)},
                   {with_error(m->c_th, m->c_th_error, m->c_th_dof), ok ? Shade::pass : Shade::fail},
                   {with_error(m->c_m, m->c_m_error, m->c_m_dof) + " (ours, plateau)"}});
      }
  return {"Table II: the cohesion model (Eq. cth), ours beside the paper's", "table-ii", {table}};
}

// The speed/accuracy study (experiments/speed-accuracy.yaml): change from each knob's reference
// against cost, one point per scene, the Pareto front, the savings the profile's manifests take (its
// chosen values) and what each costs in accuracy, and the table they are chosen from.
std::optional<Section> study_section(const std::optional<StudyAnalysis>& study, const std::string& experiment,
                                     const fs::path& dir, std::vector<report::PlannedFigure>& figures) {
  if (!study || study->points.empty()) return std::nullopt;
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
  curves.push_back({chosen_csv, 1, 2, "chosen: what this profile's manifests use",
                    "points pointsize 3.5 pointtype 6 linewidth 2 linecolor rgb 'red'"});
  data.push_back(chosen_csv);
  const fs::path labels_csv = dir / (stem + "_labels.csv");
  plots::write_text(labels_csv, labels.str());
  curves.push_back({labels_csv, 1, 2, "", "labels offset char 1,0.7 left font ',9' textcolor rgb '#333333'", 3});
  data.push_back(labels_csv);
  plots::Figure fig;
  fig.output = dir / stem;
  fig.title = experiment + ": change of c or tau_m against cost";  // short: the key beside it narrows the plot
  fig.x_label = "cost of the dry and the wet shear (s, wall time)";
  fig.y_label = "max(|change of c|, |change of tau_m|) (%)";
  fig.curves = curves;
  fig.references = {
      {100 * study->tolerances.cohesion, "tolerance of c (" + num(100 * study->tolerances.cohesion) + " %)"}};
  // The x range hugs the points (log scale: a factor of 1.5 each side), so they do not crowd one corner.
  fig.extra = "set yrange [0:*]\nset offsets 0, 0, graph 0.08, 0\nset key outside right";
  if (dearest > 0 && std::isfinite(cheapest))
    fig.extra += "\nset xrange [" + num(cheapest / 1.5) + ":" + num(dearest * 1.5) + "]";
  fig.log_x = dearest > 10 * cheapest;  // within a decade a log axis would show no tic at all
  figures.push_back(report::planned(
      std::move(fig), experiment == "speed-accuracy" ? std::string("Speed against accuracy") : "Study " + experiment,
      "One point per scene of the " + experiment +
          " study (one knob changed from the base scene); the change is taken against the knob's reference (its most "
          "expensive value); each point is labelled with its value, the red circles are the values this profile's "
          "manifests use (the study's chosen values). c = tau_m(w = 0.01) - tau_m(dry) at 300 Pa. The check "
          "speed.chosen_within says whether every chosen value is within the tolerances (table below the verdicts).",
      data));

  Section section{experiment == "speed-accuracy"
                      ? std::string("Speed against accuracy (experiments/speed-accuracy.yaml)")
                      : "Study " + experiment,
                  "study-" + report::anchor_of(experiment),
                  {}};
  section.blocks.push_back(
      text("Each knob alone, against its reference (first row of the knob). A value is within tolerance when it moves "
           "c by less than " +
           num(100 * study->tolerances.cohesion) + " % and mu by less than " + num(study->tolerances.friction) +
           " (the tolerances of fig10.c_m and fig10.mu). Cost: wall time of the dry and the wet shear, one thread "
           "each, or two for the part of a run where a core was idle (reproduce lends it to a running case)."));
  // What each saving costs: the chosen values against their knob's reference, in the study's own numbers.
  std::string savings;
  for (const auto& p : study->points) {
    if (!p.chosen || p.reference || std::isnan(p.error)) continue;
    const StudyPoint* ref = knob_reference(study->points, p);
    savings += std::string(savings.empty() ? "" : "; ") + p.knob + " " + p.value + " against " + ref->value + ": c " +
               report::percent(p.cohesion_change) + ", tau_m " + report::percent(p.tau_change) + ", mu " +
               report::signed_fixed(p.friction_change, 3) + ", " + num(ref->cost_seconds / p.cost_seconds, 2) +
               " times cheaper" + (p.within ? "" : " (outside the tolerances)");
  }
  section.blocks.push_back(text(savings.empty() ? "This profile's manifests take none of the study's savings (every "
                                                  "chosen value is its knob's reference, or its scenes did not run)."
                                                : "The savings this profile's manifests take, each against its "
                                                  "knob's reference (the wet case's tau_m; cost: the two shears' "
                                                  "wall time): " +
                                                      savings + "."));
  Table table;
  table.header = {"knob",   "value",       "cost (s)",    "grains",          "tau_m dry / wet (Pa)",
                  "c (Pa)", "mu (secant)", "change of c", "change of tau_m", "change of mu",
                  "within", "Pareto",      "chosen"};
  for (const auto& p : study->points)
    table.add({{p.knob},
               {p.value + (p.reference ? " (reference)" : "")},
               {num(p.cost_seconds, 3)},
               {num(p.grains, 5)},
               {num(p.tau_dry, 4) + " / " + num(p.tau_wet, 4)},
               {num(p.cohesion, 3)},
               {num(p.friction, 3)},
               {report::percent(p.cohesion_change)},
               {report::percent(p.tau_change)},
               {report::signed_fixed(p.friction_change, 3)},
               {p.within ? "yes" : "no"},
               {p.pareto ? "yes" : ""},
               {p.chosen ? "chosen" : ""}},
              p.within ? Shade::pass : Shade::fail);
  section.blocks.push_back(table);
  for (const auto& s : study->skipped) section.blocks.push_back(text("Not reduced: " + s));
  return section;
}

// Fig. 13's exponents of the force-pdf case and of the yield-loci runs at every confining stress of its
// water content, with their 95 % intervals and the tensile range's scale f_0 / <f_n>, beside the scale
// the paper's own exponents imply.
std::optional<Section> fig13_per_stress(const ReportInputs& in, const std::vector<ExperimentAnalysis>& analyses,
                                        const std::vector<CheckResult>& checks) {
  const auto spec = in.analyses.find("force-pdf");
  if (spec == in.analyses.end()) return std::nullopt;
  const CaseStrength* chosen = analysed_case(analyses, spec->second);
  const ExperimentAnalysis* runs = nullptr;  // the yield-loci runs: every stress
  for (const auto& a : analyses)
    if (a.experiment == "yield-loci") runs = &a;
  if (!chosen) return std::nullopt;
  const auto alpha = report::reference_of(checks, "fig13.alpha"), beta = report::reference_of(checks, "fig13.beta"),
             gamma = report::reference_of(checks, "fig13.gamma");
  const double implied = alpha && beta && gamma ? implied_tensile_extent(*alpha, *beta, *gamma) : NAN;
  Section section{
      "Fig. 13 at every confining stress (w = " + num(chosen->water_content, 3) + ")", "fig13-per-stress", {}};
  std::string words =
      "The exponents of Eq. force_pdf at the last snapshot of the force-pdf case (experiments/force-pdf.yaml) and of "
      "each yield-loci case at its water content, with their 95 % intervals (Student's t at each fit's bins - 2 dof "
      "times its standard error), and the tensile range's extent f_0 / <f_n> (f_0 the mean capillary threshold of "
      "the bonds). The slope gamma of the tensile ramp is set mostly by that extent: the ramp's area is the tensile "
      "share q_t, so gamma ~ 2 q_t (<f_n> / f_0)^2 when P_0 is small. ";
  words +=
      "The paper's text names no stress for Fig. 13; the only stress it names for a simulation is 300 Pa (Figs. 9 "
      "and 17), with w = 0.01 for Fig. 9's wet sample: that run (stress-strain), the force-pdf case, is the one the "
      "checks fig13.alpha, beta and gamma judge, marked below. ";
  if (std::isfinite(implied))
    words +=
        "The paper's own alpha, beta and gamma (with P_0 = 0) make Eq. force_pdf a distribution of mean <f_n> "
        "only for f_0 / <f_n> = " +
        num(implied, 3) +
        " (docs/experiments.md, \"Fig. 13\"); the case nearest that, the previous reading, is marked too: as x0 "
        "falls with sigma it is always the lowest stress.";
  section.blocks.push_back(text(words));
  struct Row {
    const CaseStrength* c;
    ForcePdfFit fit;
    TensileScale scale;
  };
  std::vector<Row> rows;
  std::vector<const CaseStrength*> shown{chosen};
  if (runs)
    for (const CaseStrength* c : cases_like(*runs, *chosen))
      if (c != chosen) shown.push_back(c);
  for (const CaseStrength* c : shown) {
    const auto& fits = snapshot_pdf_fits(c->file);
    const auto scale = tensile_scale(c->file);
    if (fits.empty() || !fits.back().last || !scale || !(scale->mean_force > 0)) continue;
    rows.push_back({c, fits.back().fit, *scale});
  }
  std::sort(rows.begin(), rows.end(),
            [](const Row& a, const Row& b) { return a.c->confining_stress < b.c->confining_stress; });
  const CaseStrength* nearest_extent =
      runs && std::isfinite(implied) ? case_at_tensile_extent(*runs, *chosen, implied) : nullptr;
  const auto piece = [](const PieceFit& f) {  // with its 95 % interval: t at the fit's bins - 2 dof
    return f.bins >= 3 ? num(f.value, 3) + " +- " + num(t_factor_95(static_cast<double>(f.bins) - 2) * f.error, 2)
                       : std::string("too few bins");
  };
  Table table;
  table.header = {
      "case", "alpha", "beta", "gamma", "<f_n> (N)", "f_0 (N)", "f_0 / <f_n>", "q_t", "2 q_t (<f_n>/f_0)^2"};
  for (const auto& r : rows) {
    const double x0 = r.scale.mean_threshold / r.scale.mean_force;
    const bool nearest = r.c == nearest_extent, checked = r.c == chosen;
    table.add({{r.c->experiment + " " + r.c->id + (checked ? " (the force-pdf case, judged)" : "") +
                (nearest ? " (nearest the paper's extent: the previous reading)" : "")},
               {piece(r.fit.alpha)},
               {piece(r.fit.beta)},
               {piece(r.fit.gamma)},
               {num(r.scale.mean_force, 3)},
               {num(r.scale.mean_threshold, 3)},
               {num(x0, 3)},
               {num(r.scale.tensile_fraction, 3)},
               {num(2 * r.scale.tensile_fraction / (x0 * x0), 3)}},
              checked || nearest ? Shade::marked : Shade::none);
  }
  section.blocks.push_back(table);
  return section;
}

// "How good is the capillary law": the closed form against the Young-Laplace bridge over the
// capillary-reference manifest's grid, with the region the yield-loci runs' bonds visit shaded.
Section capillary_section(const ReportInputs& in, const std::vector<ExperimentAnalysis>& analyses, const fs::path& dir,
                          std::vector<report::PlannedFigure>& figures) {
  Section section{"How good is the capillary law", "capillary-law", {}};
  const auto spec = in.analyses.find("capillary-reference");
  if (spec == in.analyses.end() || spec->second.radius_ratios.empty()) {
    section.blocks.push_back(
        text("Not drawn: experiments/capillary-reference.yaml (the grid of the map) is missing or has no young_laplace "
             "section."));
    return section;
  }
  const CapillaryMap map = capillary_error_map(spec->second, dir, std::max(1, in.threads));
  std::optional<VisitedBonds> visited;
  for (const auto& a : analyses)
    if (a.experiment == spec->second.of) visited = visited_bonds(a);
  const double degree = 3.14159265358979323846 / 180;
  std::ostringstream words;
  words << "The engine's law is the closed form of Eq. cohesion-law; here it is set against the numerical "
           "Young-Laplace bridge of the same volume (docs/capillary-reference.md, which says how the reference is "
           "solved and checked). Relative error = closed form / Young-Laplace - 1, the force scaled by pi gamma "
           "sqrt(R1 R2); gaps as fractions of the Young-Laplace rupture distance; the law's own rupture distance is "
           "Lian et al.'s (1 + theta/2) V^(1/3). Grid of experiments/capillary-reference.yaml (profile "
        << in.profile << "): " << map.points.size() << " points, "
        << (map.reused ? std::string("read back from the stored map of the same grid")
                       : "computed in " + num(map.seconds, 3) + " s on " + std::to_string(std::max(1, in.threads)) +
                             " threads")
        << "; every point in capillary_error_map.csv. ";
  if (visited && visited->bonds > 0)
    words << "The " << spec->second.of << " runs' bonds (last snapshot of " << visited->cases
          << " cases: " << visited->bonds << " bonds, " << visited->apart << " of them apart) span R2/R1 "
          << num(visited->ratio_low, 3) << " to " << num(visited->ratio_high, 3) << ", V* "
          << num(visited->volume_low, 3) << " to " << num(visited->volume_high, 3) << " and, apart, gaps of "
          << num(visited->gap_low, 3) << " to " << num(visited->gap_high, 3)
          << " of the law's rupture distance (5th to 95th percentiles): shaded in the figures, and the table's rows "
             "in that range are marked.";
  else
    words << "No " << spec->second.of
          << " run with snapshots of its bonds is in this results directory, so the region the runs visit is not "
             "marked.";
  section.blocks.push_back(text(words.str()));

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
  const auto pct = [](double v) {
    return std::isfinite(v) ? report::signed_fixed(100 * v, 1) + " %" : std::string("no bridge");
  };
  Table table;
  table.header = {"R2/R1",
                  "theta (deg)",
                  "V*",
                  "error at contact",
                  "largest error to 0.75 of rupture",
                  "error at the largest gap",
                  "law's rupture / Young-Laplace's - 1",
                  "visited"};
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
    table.add({{num(l.ratio, 3)},
               {num(l.theta / degree, 3)},
               {num(l.volume, 3)},
               {pct(contact)},
               {pct(worst)},
               {pct(last)},
               {pct(rupture)},
               {in_range ? "yes" : ""}},
              in_range ? Shade::marked : Shade::none);
  }
  section.blocks.push_back(table);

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
       {std::tuple{&gap_figure, &gap_data,
                   std::string("The closed form's relative error against the gap, theta = 0 (the cards' contact "
                               "angle), for the smallest (solid) and largest (dashed) radius ratio of the grid and "
                               "each volume; past the law's rupture distance its force is 0 (-100 %). The shaded gaps "
                               "are fractions of the law's rupture distance, within 5 % of the reference's at theta = "
                               "0.")},
        std::tuple{&contact_figure, &contact_data,
                   std::string("The closed form's relative error at contact against the volume, for each radius ratio "
                               "and contact angle (theta > 0 dashed).")},
        std::tuple{&rupture_figure, &rupture_data,
                   std::string("Lian et al.'s rupture distance (the law's) against the Young-Laplace bridge's, for "
                               "each radius ratio and contact angle (theta > 0 dashed).")}}) {
    if (figure->curves.empty()) {
      figures.push_back(
          report::planned_missing(figure->title, "no point of the map has a Young-Laplace bridge to compare with"));
      continue;
    }
    figure->extra += (figure->extra.empty() ? "" : "\n") +
                     std::string("set key outside right top");  // a key beside the curves, not on them
    const std::string label = figure->title;
    figures.push_back(report::planned(std::move(*figure), label, caption + shade, *data));
  }
  return section;
}

// Which tangential law the cases ran (docs/physics.md, "Tangential force"), counted over every case.
Section tangential_law_section(const std::vector<ExperimentAnalysis>& analyses) {
  std::map<std::string, std::size_t> laws;
  for (const auto& experiment : analyses)
    for (const auto& c : experiment.cases) ++laws[c.tangential_law];
  std::string laws_used;
  for (const auto& [law, count] : laws)
    laws_used += (laws_used.empty() ? "" : ", ") + law + " (" + std::to_string(count) + " cases)";
  return {"Tangential contact law",
          "tangential-law",
          {Paragraph{
              {plain("This run's shear cases used: " + (laws_used.empty() ? std::string("none ran") : laws_used) +
                     ". The default is the spring law (Cundall-Strack with the Coulomb cap): it gives static "
                     "friction, which a rate-independent quasi-static shear with a cohesionless dry yield locus needs. "
                     "The viscous law (the paper's sentence read literally: no spring, viscous up to the Coulomb cap) "
                     "remains selectable with "),
               code("contact.tangential: viscous"),
               plain("; without static friction the friction a contact mobilizes depends on its sliding speed, so "
                     "tau_m depends on the shear velocity and a dry locus gains a false intercept. The two laws side "
                     "by side at five shear velocities: tests/bench/README.md, \"Tangential law against shear "
                     "velocity\".")}}}};
}

std::vector<Section> replication_notes() {
  report::List notes;
  notes.items = {
      {strong("s and <d> of the simulation mix."),
       plain(" Table II's s = 0.79 is what the number distribution of 50/30/20 % by volume of 2/1.5/1 mm gives "
             "(0.796), while its <d> = 1.65 mm is the volume-weighted mean; with the number mean (1.30 mm) c_th would "
             "be 151 Pa instead of 119 Pa.")},
      {strong("z = 8 versus 9."),
       plain(" The text gives z = 8 at w = 0.01 after attribution, Table II z = 9; c_th scales with z, so 8 would give "
             "106 Pa.")},
      {strong("The sand gradation is reconstructed."),
       plain(" No smooth distribution on 0.1-0.4 mm gives both <d> = 0.16 mm and s = 0.50; the card's three-class "
             "gradation does (materials/cards/sand.yaml).")},
      {strong("kappa."),
       plain(" Eq. cohesion-law gives kappa = 0.393 to 0.413 N/m over V* = 1e-1 .. 1e-4; Table II's column uses "
             "0.4.")},
      {strong("Where the liquid bonds sit."),
       plain(" The paper has few bonds across a gap during shear (z^- about one, below 15 %) and c saturating by "
             "w ~ 0.001. At its scale, over two packings and under both readings of method 1's \"contact list\" "
             "(every pair within its de-bonding distance, or the contacts and the bonds they leave), the gap share "
             "is 0.21 to 0.24 at w = 0.001, 0.32 to 0.36 at 0.01 and 0.42 to 0.45 at 0.049, with 4.9 bonded "
             "contacts per grain, and c(0.001) is 0.57 to 0.61 of c(0.049): out of reach under every reading "
             "tried, since the contacts are fewer than the paper's numbers need (5.7 per grain). The table and "
             "its commands: docs/experiments.md, \"Where the liquid bonds sit\".")},
      {strong("The walls' friction is a free choice."),
       plain(" The paper gives none; the manifests use smooth walls. At the paper's scale (one packing, w = 0.001, "
             "0.01, 0.049): smooth walls give mu = 0.47-0.49, c = 81, 89, 115 Pa, c_m = 115 Pa with w_m = 0.049; "
             "walls with the grains' 0.4 give mu = 0.59-0.62, c = 88, 118, 118 Pa, c_m = 118 Pa with w_m = 0.01. "
             "Neither gives both the paper's slope and its saturation (tests/bench/README.md, \"The walls' "
             "friction\").")}};
  return {
      {"Replication notes", "replication-notes", {notes}},
      {"Parameters the paper leaves open, and the values used",
       "parameters",
       {text(
           "Shear velocity 20 mm/s in the manifests' base (inertial number 4e-3 to 7e-3 with gamma_dot = v / (10 "
           "<d>)); restitution e_n = "
           "0.3; tangential spring k_t = 2/7 k_n with damping gamma_t = gamma_n; smooth walls (wall friction 0: with "
           "0.4 the slope at the paper's scale was 0.62 against its 0.48, docs/physics.md); a Newtonian lid of a tenth "
           "of the grains' mass under the constant load, free to ride sideways on the grains (only the upper ring is "
           "pulled; tau is its pull over the section); consolidation at 300 Pa, frictionless until phi = 0.6; before "
           "shearing, 2 ms under the case's load and then on until at rest (the lid's push within 2 % of the load and "
           "the lid sinking slower than v/4 over two 1 ms windows, at most 0.2 s); glass density 2500 kg/m^3; the "
           "three confining stresses 200, 400, 600 Pa and the water contents of Fig. 10 (see "
           "experiments/yield-loci.yaml). The quick profile shrinks the cell to 20 mm (6 + 4 mm high, about 1,270 "
           "grains), prepares with dt = 2 us and shears 4 mm with dt = 4 us and records every 0.1 mm (Fig. 9 and Fig. "
           "17 keep finer records): the time step, records and distance are the speed/accuracy study's choice, the "
           "diameter is the time budget's (speed.chosen_within says how far it is from the paper's 46 mm). The paper "
           "profile keeps the paper's cell and law but prepares with dt = 2 us and shears with dt = 4 us at 40 mm/s "
           "(the paper: dt = 1 us, no velocity given): the savings its speed/accuracy study measures at the paper's "
           "scale against dt = 1 us and 20 mm/s (what each costs: that study's section).")}}};
}

}  // namespace

ReportSummary write_report(const ReportInputs& in) {
  const fs::path dir = in.results / "report";
  fs::create_directories(dir);
  const auto checks = check_results(in.results, in.references, in.cards, in.analyses);
  const auto analyses = analyze_results(in.results);
  std::vector<report::PlannedFigure> planned = report::paper_figures({in.results, dir, analyses, checks, in.analyses});

  // Every study under the results (the speed/accuracy study, and any other of its kind run there).
  std::vector<std::pair<std::string, std::optional<StudyAnalysis>>> studies;
  if (fs::is_directory(in.results))
    for (const auto& entry : fs::directory_iterator(in.results))
      if (fs::exists(entry.path() / store::study_index_file))
        studies.emplace_back(entry.path().filename().string(),
                             analyze_study(entry.path(), study_tolerances(in.references)));
  std::sort(studies.begin(), studies.end(), [](const auto& a, const auto& b) {
    return std::pair(a.first != "speed-accuracy", a.first) < std::pair(b.first != "speed-accuracy", b.first);
  });
  std::vector<Section> middle;
  for (const auto& [id, study] : studies)
    if (auto s = study_section(study, id, dir, planned)) middle.push_back(std::move(*s));
  if (auto s = fig13_per_stress(in, analyses, checks)) middle.push_back(std::move(*s));
  middle.push_back(capillary_section(in, analyses, dir, planned));
  const std::vector<report::Figure> figures = report::draw_all(std::move(planned));

  ReportSummary summary;
  for (const auto& c : checks)
    (c.verdict == Verdict::pass         ? summary.passed
     : c.verdict == Verdict::fail       ? summary.failed
     : c.verdict == Verdict::unresolved ? summary.unresolved
     : c.verdict == Verdict::conflict   ? summary.conflicts
                                        : summary.not_run)++;
  for (const auto& f : figures) (f.drawn() ? summary.figures : summary.missing_figures)++;

  report::Document doc{"pendular: reproduction of Richefeu, El Youssoufi & Radjai, PRE 73, 051304 (2006)", {}};
  Section head{"", "", {}};
  head.blocks.push_back(Paragraph{
      {plain("Profile "), strong(in.profile), plain("; checks: "),
       strong(std::to_string(summary.passed) + " passed, " + std::to_string(summary.failed) + " failed, " +
              std::to_string(summary.unresolved) + " unresolved, " + std::to_string(summary.not_run) + " not run"),
       plain(" (unresolved: the measured value's 95 % interval straddles its band's edge)"),
       plain(", " + std::to_string(summary.conflicts) + " where the paper's own numbers conflict; figures: " +
             std::to_string(summary.figures) + " drawn, " + std::to_string(summary.missing_figures) +
             " missing (each says why); machine: " + machine_line(in.threads) + ".")}});
  std::size_t stopped = 0;
  for (const auto& t : in.timings) stopped += t.failed;
  if (stopped > 0)
    head.blocks.push_back(
        Paragraph{{strong(std::to_string(stopped) + " case(s) stopped on the engine's fault checks"),
                   plain(" (overlap bound or non-finite state); their files are missing and the checks that need them "
                         "are not run or use fewer points. The run log names them.")},
                  Shade::fail});
  doc.sections.push_back(std::move(head));
  doc.sections.push_back(paper_summary(checks, figures));
  doc.sections.push_back(cost_section(in));
  doc.sections.push_back(verdict_section(checks));
  doc.sections.push_back(table2_section(in, analyses, checks));
  for (auto& s : middle) doc.sections.push_back(std::move(s));
  Section shown{"Figures", "figures", {}};
  for (const auto& f : figures) shown.blocks.push_back(f);
  doc.sections.push_back(std::move(shown));
  doc.sections.push_back(tangential_law_section(analyses));
  for (auto& s : replication_notes()) doc.sections.push_back(std::move(s));

  summary.markdown = dir / "report.md";
  summary.html = dir / "report.html";
  plots::write_text(summary.markdown, report::to_markdown(doc));
  plots::write_text(summary.html, report::to_html(doc));
  return summary;
}

}  // namespace pendular
