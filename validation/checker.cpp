#include "validation/checker.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "config/config.hpp"
#include "store/experiment_layouts.hpp"
#include "store/hdf5_file.hpp"
#include "validation/cohesion_model.hpp"
#include "validation/fabric.hpp"
#include "validation/force_pdf.hpp"
#include "validation/results_analysis.hpp"
#include "validation/speed_accuracy.hpp"

namespace pendular {

namespace {

struct Measurement {
  Measurement() = default;
  Measurement(double measured, std::vector<double> xs, std::vector<double> ys, std::string text)
      : value(measured), x(std::move(xs)), y(std::move(ys)), detail(std::move(text)) {}
  double value = 0;
  std::vector<double> x, y;  // for trends
  std::string detail;
  std::optional<std::pair<double, double>> interval;  // 95 % two-sided, where the value has an uncertainty
  std::string uncertainty;                            // how the interval was made, or why there is none
};

// Lazily analyzed results, shared by the measurements.
class Results {
 public:
  Results(std::filesystem::path root, std::filesystem::path cards, std::filesystem::path references,
          const std::map<std::string, AnalysisSpec>& specs)
      : root_(std::move(root)), cards_(std::move(cards)), references_(std::move(references)), specs_(specs) {}
  // The run an analysis manifest names; throws (a "not run" with the reason) when there is no manifest.
  const CaseStrength* analysed(const std::string& manifest) {
    const auto it = specs_.find(manifest);
    if (it == specs_.end())
      throw std::runtime_error("no analysis manifest '" + manifest + "' (experiments/" + manifest + ".yaml)");
    experiment(it->second.of);  // analyses the results on first use
    return analysed_case(analyses_, it->second);
  }
  const ExperimentAnalysis* experiment(const std::string& name) {
    if (!analyzed_) {
      analyzed_ = true;
      if (std::filesystem::is_directory(root_))
        for (auto& a : analyze_results(root_)) analyses_.push_back(std::move(a));
    }
    for (const auto& a : analyses_)
      if (a.experiment == name && !a.cases.empty()) return &a;
    return nullptr;
  }
  std::optional<store::File> file(const std::string& relative) const {
    const auto path = root_ / relative;
    if (!std::filesystem::exists(path)) return std::nullopt;
    return store::File::open(path);
  }
  const std::filesystem::path& cards() const { return cards_; }
  const std::filesystem::path& root() const { return root_; }
  const std::filesystem::path& references() const { return references_; }
  // Another check's reference value (the paper's number it holds), by id.
  std::optional<double> reference_value(const std::string& id) const {
    const auto it = reference_values_.find(id);
    return it == reference_values_.end() ? std::nullopt : std::optional<double>(it->second);
  }
  void set_reference_values(std::map<std::string, double> values) { reference_values_ = std::move(values); }

 private:
  std::filesystem::path root_, cards_, references_;
  std::map<std::string, AnalysisSpec> specs_;
  std::map<std::string, double> reference_values_;
  bool analyzed_ = false;
  std::vector<ExperimentAnalysis> analyses_;
};

using Measure = std::function<std::optional<Measurement>(Results&)>;

std::string format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string format_digits(double v, int digits) {
  std::ostringstream out;
  out << std::setprecision(digits) << v;
  return out.str();
}

// "v +- half width" of a 95 % two-sided interval of an estimate with standard error `error` at `dof`
// degrees of freedom, or "v (no standard error)" where it has none (a line through two points).
std::string with_interval_text(double v, double error, double dof) {
  if (!(dof > 0) || !std::isfinite(error)) return format_digits(v, 3) + " (no standard error)";
  return format_digits(v, 3) + " +- " + format_digits(t_factor_95(dof) * error, 2);
}

// Gives `m` the 95 % two-sided interval value +- t x error (Student's t at `dof`), saying how; where
// there is no error (dof < 1) says that the value is compared as is.
void set_interval(Measurement& m, double error, double dof, const std::string& of_what) {
  if (!(dof > 0) || !std::isfinite(error)) {
    m.uncertainty = "no uncertainty (" + of_what + " has no standard error): the value compared as is";
    return;
  }
  const double t = t_factor_95(dof), half = t * error;
  m.interval = std::pair{m.value - half, m.value + half};
  m.uncertainty = "95 % two-sided interval " + format_digits(m.value - half, 3) + " to " +
                  format_digits(m.value + half, 3) + ": t = " + format_digits(t, 4) + " at " + format_digits(dof, 3) +
                  " dof times the standard error " + format_digits(error, 2) + " of " + of_what;
}

// tau of a case at shear distance x, linearly between records.
double tau_at(const CaseStrength& c, double x) {
  const auto& d = c.distance;
  const auto it = std::lower_bound(d.begin(), d.end(), x);
  if (it == d.begin()) return c.tau_series.front();
  if (it == d.end()) return c.tau_series.back();
  const std::size_t k = static_cast<std::size_t>(it - d.begin());
  const double t = (x - d[k - 1]) / (d[k] - d[k - 1]);
  return c.tau_series[k - 1] + t * (c.tau_series[k] - c.tau_series[k - 1]);
}

// Mean tau over a window of shear distance [from, to].
double tau_mean(const CaseStrength& c, double from, double to) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < c.distance.size(); ++k)
    if (c.distance[k] >= from && c.distance[k] <= to) sum += c.tau_series[k], ++n;
  return n ? sum / static_cast<double>(n) : tau_at(c, 0.5 * (from + to));
}

// The dry and the wet (all bonds kept) case of an experiment, and a half-bonds one if there is.
struct DryWet {
  const CaseStrength *dry = nullptr, *wet = nullptr, *half = nullptr;
};
DryWet dry_and_wet(const ExperimentAnalysis& a) {
  DryWet out;
  for (const auto& c : a.cases) {
    if (c.water_content == 0.0)
      out.dry = &c;
    else if (c.bond_removal_fraction == 0.0)
      out.wet = &c;
    else
      out.half = &c;
  }
  return out;
}

// The tau (dry) up to which dry and wet rise together: the last record before |wet - dry| exceeds
// `apart_beyond(tau dry)` for three records running (Fig. 9).
template <class Threshold>
std::optional<Measurement> common_rise(const DryWet& p, Threshold apart_beyond, const std::string& note) {
  if (!p.dry || !p.wet || p.dry->distance.size() < 4) return std::nullopt;
  const auto& d = p.dry->distance;
  std::size_t apart = 0, k = 1;
  for (; k < d.size() && apart < 3; ++k) {
    const double dry = p.dry->tau_series[k], wet = tau_at(*p.wet, d[k]);
    apart = std::abs(wet - dry) > apart_beyond(dry) ? apart + 1 : 0;
  }
  const std::size_t last_common = k >= apart + 1 ? k - apart - 1 : 0;
  return Measurement{p.dry->tau_series[last_common],
                     {},
                     {},
                     "curves part at delta_l = " + format(d[last_common] * 1e3) + " mm" + note};
}

// The mean of the five records ending at k.
double moving_mean(const std::vector<double>& t, std::size_t k) {
  return (t[k] + t[k - 1] + t[k - 2] + t[k - 3] + t[k - 4]) / 5;
}

// The later, over <d>, of the stress-strain cases' onsets of the steady state (Fig. 9).
template <class Onset>
std::optional<Measurement> latest_onset(Results& r, const std::string& note, Onset onset_of) {
  const ExperimentAnalysis* a = r.experiment("stress-strain");
  if (!a || a->cases.empty()) return std::nullopt;
  double latest = 0;
  std::string detail;
  for (const auto& c : a->cases) {
    const std::optional<double> onset = onset_of(c);
    if (!onset) return std::nullopt;
    latest = std::max(latest, *onset / c.mean_diameter);
    detail +=
        (detail.empty() ? "" : ", ") + c.id + " " + format(std::round(100 * *onset / c.mean_diameter) / 100) + " <d>";
  }
  return Measurement{latest, {}, {}, detail + note};
}

// Fig. 17: the half-bonds sample's cohesion (tau above dry) as a share of the full one's, early on
// (0.05 to 0.3 <d>, after the first elastic jump).
double early_share(const DryWet& p) {
  const double from = 0.05 * p.dry->mean_diameter, to = 0.3 * p.dry->mean_diameter;
  const double dry = tau_mean(*p.dry, from, to);
  return (tau_mean(*p.half, from, to) - dry) / (tau_mean(*p.wet, from, to) - dry);
}

// The window of shear distance over which Fig. 9's peak and onset smooth tau: 0.1 <d>, a tenth of the
// distance the paper's steady state is reached at ("delta_l ~ <d>"), so any rise and fall the figure
// could show as a peak before it spans two or more windows, while each window averages the records'
// noise (references.yaml, fig9.no_wet_peak and fig9.steady_onset).
constexpr double smoothing_diameters = 0.1;

// The mean of tau over [from, to] with its block-averaged standard error (fits.hpp).
BlockError window_error(const CaseStrength& c, double from, double to) {
  std::vector<double> window;
  for (std::size_t k = 0; k < c.distance.size(); ++k)
    if (c.distance[k] >= from && c.distance[k] <= to) window.push_back(c.tau_series[k]);
  return block_standard_error(window);
}

// A share (h - d) / (f - d) of means with independent standard errors and dofs, and its error's parts.
struct Share {
  double value = 0;
  std::vector<double> parts, dofs;  // the linearised error's independent parts and their dofs
};
Share share_of(double h, double f, double d, const double (&errors)[3], const double (&dofs)[3]) {
  const double span = f - d;
  return {(h - d) / span,
          {errors[0] / std::abs(span), errors[1] * std::abs(h - d) / (span * span),
           errors[2] * std::abs(h - f) / (span * span)},
          {dofs[0], dofs[1], dofs[2]}};
}

// Fig. 17's early share with its error (each window mean's block-averaged standard error);
// `converged` false where a window held too few records for the blocks to outgrow the correlation.
Share early_share_with_error(const DryWet& p, bool* converged = nullptr) {
  const double from = 0.05 * p.dry->mean_diameter, to = 0.3 * p.dry->mean_diameter;
  const BlockError h = window_error(*p.half, from, to), f = window_error(*p.wet, from, to),
                   d = window_error(*p.dry, from, to);
  if (converged) *converged = h.converged && f.converged && d.converged;
  return share_of(h.mean, f.mean, d.mean, {h.standard_error, f.standard_error, d.standard_error},
                  {h.dof, f.dof, d.dof});
}

// Said after an error whose block averaging did not converge.
std::string lower_bound_note(bool converged) {
  return converged ? "" : " (too few records for the blocks to outgrow their correlation: a lower bound)";
}

// Sets `m`'s interval from a sum of independent error parts (Welch-Satterthwaite dof over them).
void set_interval_from_parts(Measurement& m, const std::vector<double>& parts, const std::vector<double>& dofs,
                             const std::string& of_what) {
  double variance = 0;
  bool every = true;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    variance += parts[k] * parts[k];
    every = every && std::isfinite(parts[k]) && dofs[k] > 0;
  }
  set_interval(m, every ? std::sqrt(variance) : NAN, every ? welch_satterthwaite_dof(parts, dofs) : 0.0, of_what);
}

// One exponent of Eq. force_pdf from the last snapshot of a case, with its fit's 95 % interval (a line
// over `bins` bins: bins - 2 dof); `which` names the case in the detail.
std::optional<Measurement> pdf_piece_of(const CaseStrength* c, PieceFit ForcePdfFit::*piece, const std::string& which) {
  if (!c) return std::nullopt;
  const auto& fits = snapshot_pdf_fits(c->file);
  if (fits.empty() || !fits.back().last) return std::nullopt;
  const PieceFit fit = fits.back().fit.*piece;
  if (fit.bins < 3) return std::nullopt;
  Measurement m{fit.value,
                {},
                {},
                which + " at " + format(fits.back().shear_distance * 1e3) + " mm, " +
                    std::to_string(fits.back().forces) + " forces, " +
                    with_interval_text(fit.value, fit.error, static_cast<double>(fit.bins) - 2)};
  set_interval(m, fit.error, static_cast<double>(fit.bins) - 2,
               "the fit over " + std::to_string(fit.bins) + " bins of the last snapshot");
  return m;
}

// Fig. 13's case, the run force-pdf.yaml names: the wet stress-strain run, w = 0.01 at 300 Pa. The text
// names no stress for Fig. 13; the only one it names for a simulation is 300 Pa (Figs. 9 and 17).
const CaseStrength* fig13_case(Results& r) { return r.analysed("force-pdf"); }

// The exponent at every stress at that water content (the yield-loci runs' and the stress-strain
// run's), with its 95 % interval: the outcome beside the one case judged.
std::string piece_at_every_stress(Results& r, const CaseStrength& like, PieceFit ForcePdfFit::*piece) {
  std::vector<const CaseStrength*> cases{&like};
  if (const ExperimentAnalysis* runs = r.experiment("yield-loci"))
    for (const CaseStrength* c : cases_like(*runs, like)) cases.push_back(c);
  std::sort(cases.begin(), cases.end(),
            [](const CaseStrength* a, const CaseStrength* b) { return a->confining_stress < b->confining_stress; });
  std::string out;
  for (const CaseStrength* c : cases) {
    const auto& fits = snapshot_pdf_fits(c->file);
    if (fits.empty() || !fits.back().last) continue;
    const PieceFit fit = fits.back().fit.*piece;
    out += (out.empty() ? "" : ", ") + c->experiment + " " + format(c->confining_stress) + " Pa " +
           (fit.bins < 3 ? std::string("too few bins")
                         : with_interval_text(fit.value, fit.error, static_cast<double>(fit.bins) - 2));
  }
  return "; at every stress of w = " + format(like.water_content) + ": " + out;
}

// One exponent of Fig. 13's case, with the same exponent at every stress of its water content beside it.
std::optional<Measurement> fig13_piece(Results& r, PieceFit ForcePdfFit::*piece) {
  const CaseStrength* c = fig13_case(r);
  auto m = pdf_piece_of(c, piece, c ? c->experiment + " " + c->id : std::string());
  if (m) m->detail += piece_at_every_stress(r, *c, piece);
  return m;
}

// The previous reading: the yield-loci case Fig. 13 most likely shows: among those like the force-pdf case, the one
// whose tensile extent f_0 / <f_n> is nearest the one the paper's exponents imply; with how it was found.
struct PaperExtentCase {
  const CaseStrength* c = nullptr;
  std::string why;
};
std::optional<PaperExtentCase> case_of_paper_extent(Results& r) {
  const CaseStrength* like = r.analysed("force-pdf");
  const auto alpha = r.reference_value("fig13.alpha"), beta = r.reference_value("fig13.beta"),
             gamma = r.reference_value("fig13.gamma");
  if (!like || !alpha || !beta || !gamma) return std::nullopt;
  const double extent = implied_tensile_extent(*alpha, *beta, *gamma);
  const ExperimentAnalysis* runs = r.experiment("yield-loci");
  if (!std::isfinite(extent) || !runs) return std::nullopt;
  const CaseStrength* c = case_at_tensile_extent(*runs, *like, extent);
  if (!c) return std::nullopt;
  const auto scale = tensile_scale(c->file);  // found by its scale, so it has one
  return PaperExtentCase{c, c->id + " (f_0/<f_n> " + format(scale->mean_threshold / scale->mean_force) +
                                ", the paper's " + format(extent) + ")"};
}

std::optional<Measurement> pdf_piece_at_paper_extent(Results& r, PieceFit ForcePdfFit::*piece) {
  const auto found = case_of_paper_extent(r);
  if (!found) return std::nullopt;
  return pdf_piece_of(found->c, piece, found->why);
}

// Fig. 13's "robust during shear": the exponents fitted at every snapshot of case `c` from <d> on,
// and the largest range (max - min) of alpha, beta or gamma over those snapshots.
std::optional<Measurement> exponent_spread(const CaseStrength* c, const std::string& which) {
  if (!c) return std::nullopt;
  std::vector<ForcePdfFit> fits;
  for (const auto& s : snapshot_pdf_fits(c->file))
    if (s.shear_distance >= 0.99 * c->mean_diameter) fits.push_back(s.fit);
  if (fits.size() < 2) return std::nullopt;
  double worst = 0;
  std::string detail;
  for (const auto& [name, piece] : {std::pair{"alpha", &ForcePdfFit::alpha}, std::pair{"beta", &ForcePdfFit::beta},
                                    std::pair{"gamma", &ForcePdfFit::gamma}}) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& f : fits) lo = std::min(lo, (f.*piece).value), hi = std::max(hi, (f.*piece).value);
    worst = std::max(worst, hi - lo);
    detail += (detail.empty() ? "" : ", ") + std::string(name) + " " + format(std::round(1000 * lo) / 1000) + ".." +
              format(std::round(1000 * hi) / 1000);
  }
  return Measurement{worst, {}, {}, which + ", " + std::to_string(fits.size()) + " snapshots: " + detail};
}

// Fig. 14's fabric at the end of the run fabric.yaml names (w = 0.02); `pick` turns the four classes into one number.
std::optional<Measurement> fabric_measure(Results& r,
                                          const std::function<double(const std::vector<FabricClass>&)>& pick) {
  const CaseStrength* c = r.analysed("fabric");
  if (!c) return std::nullopt;
  const SnapshotForces s = last_snapshot_forces(c->file);
  if (s.normal_force.size() < 100) return std::nullopt;
  const auto classes = bond_fabric(s.branch, s.normal_force);
  return Measurement{pick(classes), {}, {}, c->id + " at " + format(s.shear_distance * 1e3) + " mm"};
}

// Fig. 12's cases: every stress at the water content of the run coordination.yaml names, w = 0.01. The
// text names none for Fig. 12; w = 0.01 is the one it names for its sheared wet sample (Fig. 9) and its z = 8.
std::vector<const CaseStrength*> fig12_cases(Results& r) {
  const CaseStrength* named = r.analysed("coordination");
  const ExperimentAnalysis* runs = r.experiment("yield-loci");
  if (!named || !runs) return {};
  return cases_like(*runs, *named);
}

double folded(double degrees) {  // angle between two directions, in [0, 90]
  double d = std::fmod(std::abs(degrees), 180.0);
  return d > 90.0 ? 180.0 - d : d;
}

// Table II's simulation column measured: c_th with the runs' own z, mu, phi over their c_m, with the
// 95 % interval of the ratio from c_th's errors (mu's and z's) and c_m's (Welch-Satterthwaite dof).
std::optional<Measurement> c_th_over_c_m(Results& r, SaturatedBy saturated) {
  const ExperimentAnalysis* a = r.experiment("yield-loci");
  if (!a) return std::nullopt;
  const auto m = measured_cohesion(*a, saturated);
  if (!m || m->c_m <= 0) return std::nullopt;
  const double ratio = m->c_th / m->c_m;
  Measurement out{ratio,
                  {},
                  {},
                  "c_th " + with_interval_text(m->c_th, m->c_th_error, m->c_th_dof) + " Pa (z " +
                      with_interval_text(m->z, m->z_error, m->z_dof) + ", mu " +
                      with_interval_text(m->mu, m->mu_error, m->mu_dof) + ", phi " +
                      format(std::round(1000 * m->phi) / 1000) + ") against c_m " +
                      with_interval_text(m->c_m, m->c_m_error, m->c_m_dof) + " Pa"};
  set_interval_from_parts(out, {ratio * m->mu_error / m->mu, ratio * m->z_error / m->z, ratio * m->c_m_error / m->c_m},
                          {m->mu_dof, m->z_dof, m->c_m_dof}, "c_th / c_m, from the errors of mu, z and c_m");
  return out;
}

// Fig. 10: where c saturates, with 95 % intervals on each c: the smallest w from which every c
// reaches 0.9 c_m, between the w from which every c may (the interval's low end; before the sweep
// where no smaller c lies clearly below) and the one from which every c clearly does (its high end);
// c_m the plateau's (the reading) or the largest c (the previous one).
std::optional<Measurement> saturation_measure(Results& r, SaturatedBy saturated) {
  const ExperimentAnalysis* a = r.experiment("yield-loci");
  if (!a || a->cohesion.size() < 2) return std::nullopt;  // where c saturates needs c at two water contents
  const bool largest = saturated == SaturatedBy::largest_c;
  const double c_m = largest ? a->largest_cohesion : a->saturated_cohesion;
  std::string points;
  std::vector<double> water, cohesion;
  for (const auto& p : a->cohesion) {
    points += (points.empty() ? "" : ", ") + format(p.water_content) + ": " +
              with_interval_text(p.fit.intercept, p.fit.intercept_error, static_cast<double>(p.fit.points) - 2);
    water.push_back(p.water_content);
    cohesion.push_back(p.fit.intercept);
  }
  const std::string detail = std::string(largest ? "the largest c " : "c_m (plateau) ") + format_digits(c_m, 4) +
                             " Pa; c (Pa, 95 %): " + points;
  const auto& range = largest ? a->saturation_interval_largest : a->saturation_interval;
  if (!range) {  // no standard errors: the values alone, from where every c is at or above 0.9 c_m
    Measurement m{largest
                      ? saturation_within_errors(water, cohesion, std::vector<double>(water.size(), 0.0)).water_content
                      : a->plateau.from_water,
                  {},
                  {},
                  detail};
    m.uncertainty = "no uncertainty (lines through two stresses have no standard error): the value compared as is";
    return m;
  }
  Measurement m{range->central, {}, {}, detail};
  const double low = range->resolved ? range->earliest : 0.0;
  m.interval = std::pair{low, range->latest};
  m.uncertainty = "95 % two-sided intervals on each c (Student's t at each fit's dof) less 0.9 c_m" +
                  std::string(largest ? "" : " (its error counted with the c inside the plateau once)") +
                  ": w_m from " +
                  (range->resolved ? format(low) : std::string("before the sweep (no c clearly below)")) + " to " +
                  (std::isfinite(range->latest) ? format(range->latest) : std::string("beyond it")) +
                  (std::isfinite(range->latest) ? "" : " (no c clearly saturated)");
  return m;
}

const std::map<std::string, Measure>& measures() {
  static const std::map<std::string, Measure> table{
      {"capillary-law.kappa_mean",
       [](Results& r) -> std::optional<Measurement> {
         auto f = r.file("capillary-law/curves.h5");
         if (!f) return std::nullopt;
         const auto kappa = store::read_column(*f, &store::CapillaryCurveTable::kappa);
         double sum = 0;
         for (double k : kappa) sum += k;
         return Measurement{sum / static_cast<double>(kappa.size()),
                            {},
                            {},
                            "capillary-law/curves.h5, " + std::to_string(kappa.size()) + " volumes"};
       }},
      {"capillary-law.rupture_error",
       [](Results& r) -> std::optional<Measurement> {
         auto f = r.file("capillary-law/curves.h5");
         if (!f) return std::nullopt;
         const auto volume = store::read_column(*f, &store::CapillaryCurveTable::volume),
                    rupture = store::read_column(*f, &store::CapillaryCurveTable::rupture_gap);
         double worst = 0;
         for (std::size_t k = 0; k < volume.size(); ++k)
           worst = std::max(worst, std::abs(rupture[k] - std::cbrt(volume[k])) / std::cbrt(volume[k]));
         return Measurement{worst, {}, {}, "capillary-law/curves.h5"};
       }},
      {"bond-attribution.z_curve",
       [](Results& r) -> std::optional<Measurement> {
         auto f = r.file("bond-attribution/attribution.h5");
         if (!f) return std::nullopt;
         return Measurement{0, store::read_column(*f, &store::AttributionTable::water_content),
                            store::read_column(*f, &store::AttributionTable::coordination),
                            "bond-attribution/attribution.h5"};
       }},
      {"bond-attribution.z_rise_beyond_0.01",
       // Fig. 16's saturation as the paper's own numbers allow it: z's relative rise from w = 0.01 to
       // the sweep's last water content (interpolated in log w); a curve that does not rise at all fails.
       [](Results& r) -> std::optional<Measurement> {
         auto f = r.file("bond-attribution/attribution.h5");
         if (!f) return std::nullopt;
         const auto w = store::read_column(*f, &store::AttributionTable::water_content),
                    z = store::read_column(*f, &store::AttributionTable::coordination);
         if (w.size() < 2 || !(w.back() > 0.01)) return std::nullopt;
         if (!(z.back() > z.front())) return Measurement{INFINITY, {}, {}, "z does not rise with w"};
         for (std::size_t k = 1; k < w.size(); ++k)
           if (w[k - 1] <= 0.01 && w[k] >= 0.01) {
             const double t = (std::log(0.01) - std::log(w[k - 1])) / (std::log(w[k]) - std::log(w[k - 1]));
             const double at = z[k - 1] + t * (z[k] - z[k - 1]);
             return Measurement{z.back() / at - 1,
                                {},
                                {},
                                "z(0.01) = " + format(at) + ", z(" + format(w.back()) + ") = " + format(z.back())};
           }
         return std::nullopt;
       }},
      {"bond-attribution.z_at_0.01",
       [](Results& r) -> std::optional<Measurement> {
         auto f = r.file("bond-attribution/attribution.h5");
         if (!f) return std::nullopt;
         const auto w = store::read_column(*f, &store::AttributionTable::water_content),
                    z = store::read_column(*f, &store::AttributionTable::coordination);
         for (std::size_t k = 1; k < w.size(); ++k)
           if (w[k - 1] <= 0.01 && w[k] >= 0.01) {  // interpolated in log w
             const double t = (std::log(0.01) - std::log(w[k - 1])) / (std::log(w[k]) - std::log(w[k - 1]));
             return Measurement{z[k - 1] + t * (z[k] - z[k - 1]), {}, {}, "bond-attribution/attribution.h5"};
           }
         return std::nullopt;
       }},
      {"stress-strain.wet_peak_ratio",
       // Fig. 9, "no stress peak in the wet case": the largest mean of tau over blocks of 0.1 <d> against
       // tau_m, with one block mean's steady scatter as its error (fits.hpp, largest_block_mean).
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("stress-strain");
         if (!a) return std::nullopt;
         for (const auto& c : a->cases) {
           if (!(c.water_content > 0)) continue;
           const BlockPeak p =
               largest_block_mean(c.distance, c.tau_series, smoothing_diameters * c.mean_diameter, c.mean_diameter);
           Measurement m{p.ratio,
                         {},
                         {},
                         c.id + ": largest of " + std::to_string(p.blocks) + " block means of " +
                             format(smoothing_diameters) + " <d> (" + std::to_string(p.records_per_block) +
                             " records each) " + format_digits(p.peak, 4) + " Pa at " +
                             format_digits(p.at / c.mean_diameter, 3) + " <d>, tau_m " +
                             format_digits(p.steady_mean, 4) + " Pa; one steady block scatters by " +
                             format_digits(p.block_noise, 3) + " Pa (" + std::to_string(p.steady_blocks) +
                             " blocks); the largest record " + format_digits(c.tau.peak / c.tau.mean, 3) + " tau_m"};
           set_interval(m, p.ratio_error, p.noise_dof,
                        "the largest block mean (one steady block's scatter) over tau_m (its block-averaged error)");
           return m;
         }
         return std::nullopt;
       }},
      {"stress-strain.wet_peak_record_ratio",
       // The previous reading: the largest single record of tau over tau_m.
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("stress-strain");
         if (!a) return std::nullopt;
         for (const auto& c : a->cases)
           if (c.water_content > 0) return Measurement{c.tau.peak / c.tau.mean, {}, {}, c.id};
         return std::nullopt;
       }},
      {"stress-strain.common_rise",
       // Fig. 9: dry and wet rise together at first. The tau (dry) up to which the two curves agree,
       // parting judged against the steady wet-dry difference (the cohesion the wet case gains): the
       // last record before |wet - dry| exceeds half of |tau_m wet - tau_m dry| for three records running.
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("stress-strain");
         if (!a) return std::nullopt;
         const DryWet p = dry_and_wet(*a);
         if (!p.dry || !p.wet) return std::nullopt;
         const double steady_difference = std::abs(p.wet->tau.mean - p.dry->tau.mean);
         if (!(steady_difference > 0)) return std::nullopt;
         return common_rise(
             p, [&](double) { return 0.5 * steady_difference; },
             " (half the steady difference, " + format(steady_difference) + " Pa)");
       }},
      {"stress-strain.common_rise_quarter",
       // The previous reading: part when they differ by more than a quarter of tau (dry) or 10 Pa.
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("stress-strain");
         if (!a) return std::nullopt;
         return common_rise(
             dry_and_wet(*a), [](double dry) { return std::max(0.25 * std::abs(dry), 10.0); }, "");
       }},
      {"stress-strain.steady_onset",
       // Fig. 9: "the steady state is reached at delta_l ~ <d>": reached means stays. The first
       // distance from which the mean of tau over a window of 0.1 <d> of shear distance (centred)
       // stays within tau_m +- its standard deviation to the end of the run, over <d>, the later of
       // the dry and the wet case: a window in distance, so the reading does not change with the
       // recording interval.
       [](Results& r) -> std::optional<Measurement> {
         return latest_onset(
             r, " (mean over " + format(smoothing_diameters) + " <d> stays within tau_m +- sd; resolution a record)",
             [](const CaseStrength& c) -> std::optional<double> {
               const auto mean =
                   moving_mean_over_distance(c.distance, c.tau_series, smoothing_diameters * c.mean_diameter);
               const double low = c.tau.mean - c.tau.standard_deviation, high = c.tau.mean + c.tau.standard_deviation;
               std::optional<std::size_t> first_inside;  // scanning back from the last full window
               for (std::size_t k = mean.size(); k-- > 0;) {
                 if (std::isnan(mean[k])) {
                   if (first_inside) break;  // the window runs past the start
                   continue;                 // past the end: not yet a full window
                 }
                 if (mean[k] < low || mean[k] > high) break;
                 first_inside = k;
               }
               if (!std::any_of(mean.begin(), mean.end(), [](double v) { return !std::isnan(v); })) return std::nullopt;
               return first_inside ? c.distance[*first_inside] : c.distance.back();
             });
       }},
      {"stress-strain.steady_onset_records",
       // The previous reading: the same with a moving mean over 5 records, whatever distance they span.
       [](Results& r) -> std::optional<Measurement> {
         return latest_onset(r, " (stays within tau_m +- sd)", [](const CaseStrength& c) -> std::optional<double> {
           const auto& t = c.tau_series;
           if (t.size() < 5) return std::nullopt;
           const double low = c.tau.mean - c.tau.standard_deviation, high = c.tau.mean + c.tau.standard_deviation;
           std::size_t first_inside = t.size();  // of the moving means' centres, scanning back from the end
           for (std::size_t k = t.size() - 1; k >= 4; --k) {
             if (const double mean = moving_mean(t, k); mean < low || mean > high) break;
             first_inside = k - 2;
           }
           return first_inside < t.size() ? c.distance[first_inside] : c.distance.back();
         });
       }},
      {"half-bonds.initial_ratio",
       // Fig. 17: early on (0.05 to 0.3 <d>, after the first elastic jump) the half-bonds sample has about half the
       // full one's cohesion, cohesion read as tau above the dry case at the same load.
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("half-bonds");
         if (!a) return std::nullopt;
         const DryWet p = dry_and_wet(*a);
         if (!p.dry || !p.wet || !p.half) return std::nullopt;
         const double from = 0.05 * p.dry->mean_diameter, to = 0.3 * p.dry->mean_diameter;
         const double dry = tau_mean(*p.dry, from, to), full = tau_mean(*p.wet, from, to),
                      half = tau_mean(*p.half, from, to);
         Measurement m{
             early_share(p),
             {},
             {},
             "tau over 0.05-0.3 <d>: dry " + format(dry) + ", half " + format(half) + ", full " + format(full) + " Pa"};
         bool converged = true;
         const Share early = early_share_with_error(p, &converged);
         set_interval_from_parts(
             m, early.parts, early.dofs,
             "the share, from the three window means' block-averaged errors" + lower_bound_note(converged));
         return m;
       }},
      {"half-bonds.cohesion_recovers",
       // Fig. 17: that share grows with deformation (as the wet coordination grows): steady-state share
       // less the initial share.
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("half-bonds");
         if (!a) return std::nullopt;
         const DryWet p = dry_and_wet(*a);
         if (!p.dry || !p.wet || !p.half) return std::nullopt;
         const double initial = early_share(p);
         bool converged = true;
         const Share early = early_share_with_error(p, &converged);
         for (const CaseStrength* c : {p.half, p.wet, p.dry}) converged = converged && c->tau.error_converged;
         const Share steady =
             share_of(p.half->tau.mean, p.wet->tau.mean, p.dry->tau.mean,
                      {p.half->tau.standard_error, p.wet->tau.standard_error, p.dry->tau.standard_error},
                      {p.half->tau.error_dof, p.wet->tau.error_dof, p.dry->tau.error_dof});
         Measurement m{
             steady.value - initial,
             {},
             {},
             "share of the full cohesion: " + format(initial) + " early, " + format(steady.value) + " steady"};
         std::vector<double> parts = steady.parts, dofs = steady.dofs;
         parts.insert(parts.end(), early.parts.begin(), early.parts.end());
         dofs.insert(dofs.end(), early.dofs.begin(), early.dofs.end());
         set_interval_from_parts(m, parts, dofs,
                                 "the difference of shares, from the six means' block-averaged errors (the early "
                                 "window's include its rise, which widens them)" +
                                     lower_bound_note(converged));
         return m;
       }},
      {"yield-loci.c_th_measured_over_c_m",
       // Table II for the simulations, with our runs' own z, mu, phi in Eq. cth, against our c_m (the plateau).
       [](Results& r) { return c_th_over_c_m(r, SaturatedBy::plateau); }},
      {"yield-loci.c_th_measured_over_largest_c",
       // The previous reading: against the largest c, z over the cases from the point w_m against it.
       [](Results& r) { return c_th_over_c_m(r, SaturatedBy::largest_c); }},
      {"yield-loci.c_m",
       // The plateau c saturates at (fits.hpp, saturation_plateau), with its 95 % interval.
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("yield-loci");
         if (!a || a->cohesion.empty()) return std::nullopt;
         const Plateau& p = a->plateau;
         std::string members;
         for (const std::size_t k : p.members) {
           const LineFit& fit = a->cohesion[k].fit;
           members += (members.empty() ? "" : ", ") + format(a->cohesion[k].water_content) + ": " +
                      with_interval_text(fit.intercept, fit.intercept_error, static_cast<double>(fit.points) - 2);
         }
         Measurement m{p.value,
                       {},
                       {},
                       std::string(p.weighted ? "inverse-variance-weighted" : "plain") + " mean of " +
                           std::to_string(p.members.size()) + " of " + std::to_string(a->cohesion.size()) +
                           " Mohr-Coulomb intercepts, w >= " + format(p.from_water) + " (c, Pa, 95 %: " + members +
                           "); the largest c " + format_digits(a->largest_cohesion, 4) + " Pa"};
         set_interval(m, p.standard_error, p.dof,
                      "the plateau's mean of " + std::to_string(p.members.size()) + " intercepts" +
                          (p.weighted ? " (Welch-Satterthwaite dof)" : " (their scatter)"));
         return m;
       }},
      {"yield-loci.c_m_largest",
       // The previous reading: the largest Mohr-Coulomb intercept, with its own fit's interval (points - 2 dof).
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("yield-loci");
         if (!a || a->cohesion.empty()) return std::nullopt;
         const CohesionPoint* largest = &a->cohesion.front();
         for (const auto& p : a->cohesion)
           if (p.fit.intercept > largest->fit.intercept) largest = &p;
         const double dof = static_cast<double>(largest->fit.points) - 2;
         Measurement m{a->largest_cohesion,
                       {},
                       {},
                       std::to_string(a->cohesion.size()) +
                           " Mohr-Coulomb lines; the largest c at w = " + format(largest->water_content) + ": " +
                           with_interval_text(largest->fit.intercept, largest->fit.intercept_error, dof) + " Pa"};
         set_interval(m, largest->fit.intercept_error, dof,
                      "the intercept through " + std::to_string(largest->fit.points) + " stresses");
         return m;
       }},
      {"yield-loci.mu_mean",
       // The mean slope; its standard error from the slopes' own (independent fits), with the
       // Welch-Satterthwaite degrees of freedom of their sum.
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("yield-loci");
         if (!a || a->cohesion.empty()) return std::nullopt;
         const double n = static_cast<double>(a->cohesion.size());
         double sum = 0, variance = 0;
         std::vector<double> errors, dofs;
         for (const auto& p : a->cohesion) {
           sum += p.fit.slope;
           variance += p.fit.slope_error * p.fit.slope_error;
           errors.push_back(p.fit.slope_error / n);
           dofs.push_back(static_cast<double>(p.fit.points) - 2);
         }
         Measurement m{sum / n, {}, {}, std::to_string(a->cohesion.size()) + " lines"};
         const bool every_error =
             std::all_of(dofs.begin(), dofs.end(), [](double d) { return d > 0; }) && std::isfinite(variance);
         set_interval(m, every_error ? std::sqrt(variance) / n : NAN,
                      every_error ? welch_satterthwaite_dof(errors, dofs) : 0.0,
                      "the mean of " + std::to_string(a->cohesion.size()) + " slopes");
         return m;
       }},
      {"yield-loci.w_m",
       // Fig. 10: where c saturates, against 0.9 x the plateau's c_m (fits.hpp, saturation_interval).
       [](Results& r) { return saturation_measure(r, SaturatedBy::plateau); }},
      {"yield-loci.w_m_largest_c",
       // The previous reading: the same against 0.9 x the largest c.
       [](Results& r) { return saturation_measure(r, SaturatedBy::largest_c); }},
      {"yield-loci.gap_fraction_max",
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("yield-loci");
         if (!a) return std::nullopt;
         double worst = 0;
         std::string where;
         for (const auto& c : a->cases)
           if (c.gap_fraction > worst) worst = c.gap_fraction, where = c.id;
         return Measurement{worst, {}, {}, "largest in " + where};
       }},
      {"yield-loci.z_gap_mean",
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("yield-loci");
         if (!a) return std::nullopt;
         double sum = 0;
         for (const auto& c : a->cases) sum += c.z_gap;
         return Measurement{
             sum / static_cast<double>(a->cases.size()), {}, {}, std::to_string(a->cases.size()) + " cases"};
       }},
      {"coordination.gap_fraction_max",
       // Fig. 12 at its water content: the largest steady gap-bond fraction over its stresses.
       [](Results& r) -> std::optional<Measurement> {
         const auto cases = fig12_cases(r);
         if (cases.empty()) return std::nullopt;
         const CaseStrength* worst = cases.front();
         std::string each;
         for (const CaseStrength* c : cases) {
           if (c->gap_fraction > worst->gap_fraction) worst = c;
           each += (each.empty() ? "" : ", ") + c->id + " " + format_digits(c->gap_fraction, 3);
         }
         return Measurement{worst->gap_fraction,
                            {},
                            {},
                            "w = " + format(worst->water_content) + ", largest in " + worst->id + " (" + each + ")"};
       }},
      {"coordination.z_gap_mean",
       // Fig. 12 at its water content: the steady z^- averaged over its stresses.
       [](Results& r) -> std::optional<Measurement> {
         const auto cases = fig12_cases(r);
         if (cases.empty()) return std::nullopt;
         double sum = 0;
         std::string each;
         for (const CaseStrength* c : cases) {
           sum += c->z_gap;
           each += (each.empty() ? "" : ", ") + c->id + " " + format_digits(c->z_gap, 3);
         }
         return Measurement{sum / static_cast<double>(cases.size()),
                            {},
                            {},
                            "w = " + format(cases.front()->water_content) + ", " + std::to_string(cases.size()) +
                                " stresses (" + each + ")"};
       }},
      {"method-compare.relative_difference",
       [](Results& r) -> std::optional<Measurement> {
         const ExperimentAnalysis* a = r.experiment("method-compare");
         if (!a) return std::nullopt;
         const CaseStrength *one = nullptr, *two = nullptr;
         for (const auto& c : a->cases) (c.method == 1 ? one : two) = &c;
         if (!one || !two) return std::nullopt;
         return Measurement{std::abs(one->tau.mean - two->tau.mean) / one->tau.mean,
                            {},
                            {},
                            "tau_m " + format(one->tau.mean) + " and " + format(two->tau.mean) + " Pa"};
       }},
      {"yield-loci.exponent_spread_at_paper_extent",
       [](Results& r) -> std::optional<Measurement> {
         const auto found = case_of_paper_extent(r);
         return found ? exponent_spread(found->c, found->why) : std::nullopt;
       }},
      {"force-pdf.alpha", [](Results& r) { return fig13_piece(r, &ForcePdfFit::alpha); }},
      {"force-pdf.beta", [](Results& r) { return fig13_piece(r, &ForcePdfFit::beta); }},
      {"force-pdf.gamma", [](Results& r) { return fig13_piece(r, &ForcePdfFit::gamma); }},
      {"force-pdf.exponent_spread",
       [](Results& r) -> std::optional<Measurement> {
         const CaseStrength* c = fig13_case(r);
         return c ? exponent_spread(c, c->experiment + " " + c->id) : std::nullopt;
       }},
      {"yield-loci.pdf_alpha_at_paper_extent",
       [](Results& r) { return pdf_piece_at_paper_extent(r, &ForcePdfFit::alpha); }},
      {"yield-loci.pdf_beta_at_paper_extent",
       [](Results& r) { return pdf_piece_at_paper_extent(r, &ForcePdfFit::beta); }},
      {"yield-loci.pdf_gamma_at_paper_extent",
       [](Results& r) { return pdf_piece_at_paper_extent(r, &ForcePdfFit::gamma); }},
      {"yield-loci.fabric_strong_axis",
       [](Results& r) { return fabric_measure(r, [](const auto& k) { return folded(k[1].vertical_angle); }); }},
      {"yield-loci.fabric_tensile_to_strong",
       [](Results& r) {
         return fabric_measure(r, [](const auto& k) { return folded(k[3].vertical_angle - k[1].vertical_angle); });
       }},
      {"yield-loci.fabric_weak_over_strong",
       [](Results& r) {
         return fabric_measure(r, [](const auto& k) { return k[2].vertical_anisotropy / k[1].vertical_anisotropy; });
       }},
      {"yield-loci.fabric_shear_plane_over_vertical",
       [](Results& r) {
         return fabric_measure(r, [](const auto& k) { return k[0].horizontal_anisotropy / k[0].vertical_anisotropy; });
       }},
      {"speed-accuracy.chosen_over_tolerance",
       // The chosen value of each knob (what the profile's manifests use) moves c and mu by how much of validation's
       // tolerances: the worst of |change of c| / tol_c and |change of mu| / tol_mu over the chosen values.
       [](Results& r) -> std::optional<Measurement> {
         const auto study = analyze_study(r.root() / "speed-accuracy", study_tolerances(r.references()));
         if (!study) return std::nullopt;
         double worst = -1;
         std::string detail;
         for (const auto& p : study->points) {
           if (!p.chosen || p.reference) continue;
           const double ratio = std::max(std::abs(p.cohesion_change) / study->tolerances.cohesion,
                                         std::abs(p.friction_change) / study->tolerances.friction);
           if (ratio > worst)
             worst = ratio, detail = p.knob + " = " + p.value + ": c " +
                                     format(std::round(1000 * p.cohesion_change) / 10) + " %, mu " +
                                     format(std::round(1000 * p.friction_change) / 1000);
         }
         if (worst < 0) return Measurement{0, {}, {}, "every chosen value is its knob's reference"};
         return Measurement{worst, {}, {}, "worst: " + detail};
       }},
      {"theory.c_th",
       [](Results& r) -> std::optional<Measurement> {
         double worst = 0;
         std::string detail;
         for (const auto& entry : std::filesystem::directory_iterator(r.cards())) {
           if (entry.path().extension() != ".yaml") continue;
           const CohesionModelRow row = cohesion_model_row(load_material_card(entry.path()));
           const double deviation = std::abs(row.c_th - row.paper_c_th) / row.paper_c_th;
           worst = std::max(worst, deviation);
           detail += (detail.empty() ? "" : ", ") + row.material + " " + format(std::round(row.c_th * 10) / 10) + "/" +
                     format(row.paper_c_th);
         }
         return Measurement{worst, {}, {}, detail};
       }},
  };
  return table;
}

}  // namespace

const char* verdict_name(Verdict verdict) {
  return verdict == Verdict::pass         ? "pass"
         : verdict == Verdict::fail       ? "fail"
         : verdict == Verdict::unresolved ? "unresolved"
         : verdict == Verdict::conflict   ? "conflicts with the paper"
                                          : "not run";
}

std::string packing_note(const CheckResult& check) { return check.one_packing ? "one packing" : ""; }

ExitStatus verdicts_exit_status(const std::vector<CheckResult>& judged, bool ci_stage, std::size_t result_files) {
  if (judged.empty())
    return {1, ci_stage ? "no check is marked for the CI stage (references.yaml, ci: true): nothing was judged"
                        : "references.yaml holds no check: nothing was judged"};
  for (const auto& c : judged)
    if (c.verdict == Verdict::fail) return {1, "check " + c.id + " fails"};
  if (ci_stage)
    for (const auto& c : judged)
      if (c.verdict == Verdict::unresolved || c.verdict == Verdict::not_run)
        return {1, "check " + c.id + " is " + verdict_name(c.verdict) + ", which fails the CI stage"};
  if (result_files == 0)
    return {1, "the directory holds no result file: no check judged any result (only the cards' could run)"};
  return {};
}

std::size_t count_result_files(const std::filesystem::path& results) {
  std::size_t count = 0;
  std::error_code ec;
  for (const auto& dir : std::filesystem::directory_iterator(results, ec)) {
    if (!dir.is_directory(ec) || dir.is_symlink(ec) || dir.path().filename() == "samples") continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path(), ec))
      if (entry.path().extension() == ".h5" && entry.is_regular_file(ec) && !entry.is_symlink(ec)) ++count;
  }
  return count;
}

namespace {
// The measurements of the capillary law alone and of the material cards: no packing behind them.
bool reads_packings(const std::string& measure) {
  static const std::set<std::string> without{"capillary-law.kappa_mean", "capillary-law.rupture_error", "theory.c_th"};
  return without.count(measure) == 0;
}

// The band a value passes in, where the comparison has one (relative, absolute, below, above).
std::optional<std::pair<double, double>> band_of(const CheckResult& c) {
  if (c.compare == "relative")
    return std::pair{c.reference - c.tolerance * std::abs(c.reference),
                     c.reference + c.tolerance * std::abs(c.reference)};
  if (c.compare == "absolute") return std::pair{c.reference - c.tolerance, c.reference + c.tolerance};
  if (c.compare == "below") return std::pair{-INFINITY, c.reference};
  if (c.compare == "above") return std::pair{c.reference, INFINITY};
  return std::nullopt;
}
}  // namespace

// The verdict of one measurement against a check's reference and band.
void judge(CheckResult& c, const Measurement& measurement) {
  const Measurement* m = &measurement;
  c.detail = m->detail;
  c.measured = m->value;
  if (c.compare == "relative") c.margin = c.tolerance - std::abs(m->value - c.reference) / std::abs(c.reference);
  if (c.compare == "absolute") c.margin = c.tolerance - std::abs(m->value - c.reference);
  if (c.compare == "below") c.margin = c.reference - m->value;
  if (c.compare == "above") c.margin = m->value - c.reference;
  if (c.compare == "card") c.margin = c.tolerance - m->value;
  if (c.compare == "rises-then-saturates") {
    // Rises overall, and the rise over the last decade of w is under the check's fraction of the first decade's.
    const auto& w = m->x;
    const auto& z = m->y;
    auto z_at = [&](double target) {
      for (std::size_t k = 1; k < w.size(); ++k)
        if (w[k] >= target) {
          const double t = (std::log(target) - std::log(w[k - 1])) / (std::log(w[k]) - std::log(w[k - 1]));
          return z[k - 1] + t * (z[k] - z[k - 1]);
        }
      return z.back();
    };
    const double first = z_at(w.front() * 10) - z.front(), last = z.back() - z_at(w.back() / 10);
    c.measured = first > 0 ? last / first : INFINITY;
    c.margin = z.back() > z.front() ? c.reference - c.measured : -1.0;
    c.detail += ", last-decade rise / first-decade rise";
  }
  c.verdict = c.margin >= 0 ? Verdict::pass : Verdict::fail;
  c.uncertainty = m->uncertainty.empty() ? "no uncertainty: the value compared as is" : m->uncertainty;
  const auto band = band_of(c);
  if (m->interval && band) {  // inside: pass; wholly outside: fail; across an edge: unresolved
    c.low = m->interval->first, c.high = m->interval->second;
    c.point_verdict = c.verdict;
    const bool inside = *c.low >= band->first && *c.high <= band->second;
    const bool outside = *c.high < band->first || *c.low > band->second;
    c.verdict = inside ? Verdict::pass : outside ? Verdict::fail : Verdict::unresolved;
  }
}

std::vector<CheckResult> check_results(const std::filesystem::path& results, const std::filesystem::path& references,
                                       const std::filesystem::path& cards,
                                       const std::map<std::string, AnalysisSpec>& analyses) {
  config::Section root = config::Section::load_file(references);
  Results data(results, cards, references, analyses);
  {  // every check's paper value, for the measures that derive a reading from the paper's numbers
    std::map<std::string, double> values;
    config::Section again = config::Section::load_file(references);
    for (config::Section entry : again.sections("references"))
      if (entry.has("value")) values[entry.text("id")] = entry.number("value");
    data.set_reference_values(std::move(values));
  }
  std::vector<CheckResult> out;
  for (config::Section entry : root.sections("references")) {
    CheckResult c;
    c.id = entry.text("id");
    c.quantity = entry.text("quantity");
    c.source = entry.text("source");
    c.why = entry.text("why");
    c.measure = entry.text("measure");
    c.compare = entry.choice("compare", {"relative", "absolute", "below", "above", "rises-then-saturates", "card"});
    const bool needs_value = c.compare != "card";  // rises-then-saturates: the largest last-decade / first-decade rise
    c.reference = needs_value ? entry.number("value") : entry.number_or("value", 0.0);
    const bool needs_tolerance = c.compare == "relative" || c.compare == "absolute" || c.compare == "card";
    c.tolerance = needs_tolerance ? entry.number("tolerance") : entry.number_or("tolerance", 0.0);
    // Every check says whether the CI stage judges it, and why: a silent default would hide the choice.
    std::optional<std::string> previous_measure, previous_compare;
    std::optional<double> previous_value;
    if (auto previous = entry.optional_section("previous")) {
      previous_measure = previous->text("measure");
      // A previous reading that was judged another way says how (else: the same reference and band).
      if (previous->has("compare"))
        previous_compare =
            previous->choice("compare", {"relative", "absolute", "below", "above", "rises-then-saturates"});
      if (previous->has("value")) previous_value = previous->number("value");
      c.previous_reading = previous->text("reading");
      c.changed_because = previous->text("changed_because");
      previous->require(measures().count(*previous_measure) == 1, "measure",
                        "unknown measurement '" + *previous_measure + "'");
      previous->finish();
    }
    if (auto conflict = entry.optional_section("conflict")) {
      // A conflict is arithmetic on the paper's numbers, each named with the state it holds in: numbers
      // of different states (the initial packing against one during shear) contradict nothing.
      c.conflict = conflict->text("arithmetic");
      std::set<std::string> states;
      std::string named;
      auto numbers = conflict->sections("numbers");
      conflict->require(numbers.size() >= 2, "numbers", "a conflict is between two or more of the paper's numbers");
      for (config::Section number : numbers) {
        const double value = number.number("value");
        const std::string what = number.text("what");
        const std::string state = number.choice("state", {"initial", "during shear", "every state"});
        if (state != "every state") states.insert(state);
        named += (named.empty() ? "" : "; ") + what + " = " + format(value) + " (" + state + ")";
        number.finish();
      }
      conflict->require(states.size() <= 1, "numbers",
                        "the conflict mixes numbers of different states (" + named +
                            "): like must be compared with like, or it is no conflict");
      c.conflict += " [" + named + "]";
      conflict->finish();
    }
    const std::string in_ci = entry.choice("ci", {"true", "false"});
    c.ci = in_ci == "true";
    c.ci_why = entry.text("ci_why");
    entry.require(measures().count(c.measure) == 1, "measure", "unknown measurement '" + c.measure + "'");
    entry.finish();
    std::optional<Measurement> m;
    try {
      m = measures().at(c.measure)(data);
    } catch (const std::exception& e) {
      c.detail = std::string("could not measure: ") + e.what();
    }
    if (previous_measure) {  // the previous reading, judged with the same reference and band
      std::optional<Measurement> before;
      try {
        before = measures().at(*previous_measure)(data);
      } catch (const std::exception&) {
      }
      if (before) {
        CheckResult old = c;
        if (previous_compare) old.compare = *previous_compare;
        if (previous_value) old.reference = *previous_value;
        judge(old, *before);
        c.previous_verdict = old.verdict;
        c.previous_measured = old.measured;
      }
    }
    if (!m) {
      c.verdict = Verdict::not_run;
      if (c.detail.empty()) c.detail = "no result for it under " + results.string();
      out.push_back(c);
      continue;
    }
    judge(c, *m);
    c.one_packing = reads_packings(c.measure);
    if (!c.conflict.empty()) {  // judged, but the band is the paper contradicting itself: counted apart
      c.band_verdict = c.verdict;
      c.verdict = Verdict::conflict;
    }
    out.push_back(c);
  }
  root.finish();
  return out;
}

}  // namespace pendular
