#pragma once
// Reads a results directory (the HDF5 store) and reduces each shear case to its shear strength, and
// each water content of a sweep to its Mohr-Coulomb line.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/card.hpp"
#include "config/manifest.hpp"
#include "validation/fits.hpp"
#include "validation/force_pdf.hpp"

namespace pendular {

struct CaseStrength {
  std::string experiment, id;
  std::filesystem::path file;
  double confining_stress = 0;  // Pa, N / S
  double sigma = 0;             // Pa, mean of (N + W_above) / S over the steady state
  double water_content = 0;
  int method = 1;
  double bond_removal_fraction = 0;
  double mean_diameter = 0;    // m, start of the steady state
  std::string tangential_law;  // the contact law's tangential part (docs/physics.md, "Tangential force")
  SteadyState tau;             // tau_m = tau.mean
  double z_gap = 0, z_contact_tensile = 0, z_contact_compressive = 0, gap_fraction = 0;  // steady means
  double solid_fraction = 0;                  // of the prepared sample the case sheared
  double sheared_solid_fraction = 0;          // between floor and lid, steady mean during shear
  std::string bond_candidates = "all-pairs";  // method 1's reading (docs/physics.md), "all-pairs" before 2026-12-24
  std::vector<double> distance, tau_series;   // m and Pa, every record (Figs. 9 and 17)
  // What the case cost (the speed/accuracy study's abscissa).
  double wall_time = 0;  // s
  double grains = 0, steps = 0, threads = 1;
};

struct CohesionPoint {
  double water_content = 0;
  int method = 1;
  LineFit fit;       // slope mu, intercept c (Pa), against sigma at the shear plane: (N + W_above) / S
  LineFit load_fit;  // the same against the load on top alone, N / S (the paper's words for its simulations)
};

struct ExperimentAnalysis {
  std::string experiment;
  std::vector<CaseStrength> cases;
  std::vector<CohesionPoint> cohesion;  // when a water content has 2 or more confining stresses
  // c_m: the plateau c saturates at (fits.hpp, saturation_plateau), with its standard error and dof.
  Plateau plateau;
  double saturated_cohesion = 0;                // c_m = plateau.value
  double largest_cohesion = 0;                  // the largest c (c_m's previous reading)
  double saturation_water_content = 0;          // w_m: smallest w with c >= 0.9 x the largest c, point values
  SaturationEstimate saturation_within_errors;  // w_m from which every c is within 2 standard errors of 0.9 c_m
  std::optional<SaturationInterval> saturation_interval;          // w_m, 95 % intervals on each c, against the plateau
  std::optional<SaturationInterval> saturation_interval_largest;  // the same against the largest c (previous)
  std::vector<std::string> skipped;  // case files that could not be reduced, with the reason
};

// One case file reduced (throws when the run is shorter than <d> and has no steady state).
CaseStrength read_case(const std::filesystem::path& case_file);

// Normal forces (positive in compression) of every touching or bonded pair in the last snapshot of a
// case file, and the snapshot's shear distance; empty when the case has no snapshot.
struct SnapshotForces {
  std::vector<double> normal_force;
  std::vector<double> branch;  // x y z per pair, from the first grain's center to the second's
  double shear_distance = 0;
};
SnapshotForces last_snapshot_forces(const std::filesystem::path& case_file);
// The same for every snapshot of the case, in order of shear distance.
std::vector<SnapshotForces> all_snapshot_forces(const std::filesystem::path& case_file);

// The bonds of a case's last snapshot as stored (pairs as index pairs into radius; volume 0: a contact
// without a bond; gap negative in overlap), with the case's own material card; nothing without one.
struct SnapshotBonds {
  std::vector<double> radius, volume, gap, normal_force;  // m, m^3, m, N (positive in compression)
  std::vector<std::int64_t> pairs;
  MaterialCard card;
};
std::optional<SnapshotBonds> last_snapshot_bonds(const std::filesystem::path& case_file);

// The tensile range's scale at a case's last snapshot: <f_n> over every touching or bonded pair, the
// mean capillary threshold f_0 = |f_c(0)| over the bonded ones (Eq. cohesion-law with the case's own
// liquid), and the share of tensile forces. Nothing when the case has no snapshot. Computed once per
// case file as it is (the checks and the report ask for it several times).
struct TensileScale {
  double mean_force = 0, mean_threshold = 0, tensile_fraction = 0;  // N, N, 1
  std::size_t forces = 0, bonds = 0;
};
std::optional<TensileScale> tensile_scale(const std::filesystem::path& case_file);

// Of the cases at `like`'s water content (same redistribution method and removed bonds), the one whose
// last snapshot's f_0 / <f_n> is nearest `extent`: the case Fig. 13 most likely shows when `extent` is
// the paper's own (implied_tensile_extent of its exponents). Null when none has a snapshot.
const CaseStrength* case_at_tensile_extent(const ExperimentAnalysis& runs, const CaseStrength& like, double extent);
// The cases of `runs` at `like`'s water content, redistribution method and removed bonds (every stress).
std::vector<const CaseStrength*> cases_like(const ExperimentAnalysis& runs, const CaseStrength& like);

// Eq. force_pdf fitted at one snapshot, relative to its own <f_n> (Fig. 13).
struct SnapshotPdfFit {
  double shear_distance = 0;  // m
  std::size_t forces = 0;
  bool last = false;  // the case's last snapshot
  ForcePdfFit fit;
};
// Every snapshot with at least 100 forces, fitted once per case file and process: the checks and the
// report read the same fits (one measurement, one place).
const std::vector<SnapshotPdfFit>& snapshot_pdf_fits(const std::filesystem::path& case_file);

// The case used for the force distribution (Fig. 13): w nearest 0.01 at the stress nearest 400 Pa; and
// for the fabric (Fig. 14, "at the end of shearing for w = 0.02"): w nearest 0.02, same stress rule.
const CaseStrength* force_pdf_case(const ExperimentAnalysis& yield_loci, double water_content = 0.01,
                                   double confining_stress = 400.0);
// The run an analysis manifest names (its case), from its `of` experiment; null when there is none.
const CaseStrength* analysed_case(const std::vector<ExperimentAnalysis>& analyses, const AnalysisSpec& spec);

// Eq. cth with the runs' own z, mu and phi (Table II's "Simulations" column, measured): z is the
// steady wet coordination z^- + z^{c-} + z^{c+} averaged over the saturated cases (the plateau's
// water contents, w >= its w_m), mu the mean Mohr-Coulomb slope, phi the prepared samples' mean
// solid fraction; s, kappa and <d> (volume mean, as Table II) from the card. Standard errors: mu's
// from the slopes' own (Welch-Satterthwaite dof), z's from its scatter over the cases (n - 1 dof),
// c_th's from those two (c_th is proportional to mu z; phi, s, kappa and <d> are the packing's and
// the card's, not estimates), c_m's the plateau's. NaN and 0 dof where there is none.
struct MeasuredCohesion {
  double z = 0, mu = 0, phi = 0, s = 0, kappa = 0, mean_diameter = 0;
  double c_th = 0;  // Pa
  double c_m = 0;   // Pa, the runs' saturated cohesion (the plateau)
  double z_error = NAN, z_dof = 0, mu_error = NAN, mu_dof = 0;
  double c_th_error = NAN, c_th_dof = 0, c_m_error = NAN, c_m_dof = 0;
  std::size_t cases = 0;
};
// `saturated`: c_m and the saturated cases read by the plateau (the reading), or by the largest c
// and the point w_m against it (the previous reading, kept beside it).
enum class SaturatedBy { plateau, largest_c };
std::optional<MeasuredCohesion> measured_cohesion(const ExperimentAnalysis& yield_loci, const MaterialCard& card,
                                                  SaturatedBy saturated = SaturatedBy::plateau);
// The same with the card the runs were made with (the text stored in their first case file).
std::optional<MeasuredCohesion> measured_cohesion(const ExperimentAnalysis& yield_loci,
                                                  SaturatedBy saturated = SaturatedBy::plateau);

// Every experiment directory under `results` that holds case files (samples/ is skipped).
std::vector<ExperimentAnalysis> analyze_results(const std::filesystem::path& results);

}  // namespace pendular
