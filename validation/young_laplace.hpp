#pragma once
// A reference for the capillary law: the Young-Laplace equation solved numerically for a pendular
// bridge between two spheres (docs/capillary-reference.md). Not the engine's law (that is the
// closed form of Eq. cohesion-law, engine/capillary_law.hpp), but what the closed form approximates,
// so that its error can be mapped over the radii, volumes, gaps and contact angles a run visits.
#include <optional>
#include <string>
#include <vector>

namespace pendular::young_laplace {

struct Spheres {
  double radius_1 = 0;       // m, the sphere the profile is integrated from
  double radius_2 = 0;       // m
  double gap = 0;            // m, surface to surface along the line of centres, >= 0
  double contact_angle = 0;  // rad, the same on both spheres
};

struct Accuracy {
  int steps_per_chord = 100;  // RK4 steps per distance from contact line 1 to sphere 2 (1e-9 of the force)
};

// One solved meniscus. Forces are attractive when positive (the engine's f_c is its negative).
struct Bridge {
  double volume = 0;                         // m^3
  double force = 0;                          // N, at the first contact line: 2 pi gamma y cos(phi) - pi y^2 dP
  double force_second_contact = 0;           // N, the same at the second contact line (equal if the profile is right)
  double largest_force_drift = 0;            // max over the profile of |F(s) - F(0)| / F(0): the first integral
  double pressure = 0;                       // Pa, liquid minus outside (negative: concave meniscus)
  double filling_angle_1 = 0;                // rad, from the line of centres to the contact line
  double filling_angle_2 = 0;                // rad
  double neck_radius = 0;                    // m, smallest distance of the meniscus from the axis
  std::vector<double> profile_x, profile_y;  // m, the meridian from contact line 1 to 2 (x from mid-gap)
};

// The bridge of a given volume at the sphere pair's gap, or nothing when no stable pendular bridge of
// that volume exists there (beyond rupture) or the search reaches none that holds the volume to 1e-6
// (close to rupture, docs/capillary-reference.md). Surface tension in N/m scales the force and pressure.
std::optional<Bridge> solve(const Spheres& spheres, double volume, double surface_tension,
                            const Accuracy& accuracy = {});

// The bridge with the given filling angle on sphere 1 at the pair's gap (the shooting problem's
// inner solve: the pressure that meets sphere 2 at the contact angle), or nothing if none does.
std::optional<Bridge> solve_for_filling_angle(const Spheres& spheres, double filling_angle_1, double surface_tension,
                                              const Accuracy& accuracy = {});

// The largest gap at which a bridge of this volume exists (its rupture distance), m. The gap field of
// `spheres` is ignored.
double rupture_gap(const Spheres& spheres, double volume, const Accuracy& accuracy = {});

// Closed forms the literature compares with (all for theta in rad):
// Lian et al. (1993): delta_max = (1 + theta / 2) V^(1/3), the paper's rupture distance.
double lian_rupture_gap(double volume, double contact_angle);
// Willett et al. (2000), for equal spheres of radius R: (1 + theta / 2)(V*^(1/3) + 0.1 V*^(2/3)) R.
double willett_rupture_gap(double radius, double volume, double contact_angle);
// Derjaguin's limit at contact for a vanishing volume: 4 pi gamma cos(theta) R1 R2 / (R1 + R2).
double derjaguin_contact_force(double radius_1, double radius_2, double contact_angle, double surface_tension);

// The closed form's error over a grid (the report's "How good is the capillary law").
struct ErrorMapGrid {
  std::vector<double> radius_ratios;   // R2 / R1 >= 1
  std::vector<double> volumes;         // V* = V / R2^3
  std::vector<double> contact_angles;  // rad
  std::vector<double> gap_fractions;   // gap / (Young-Laplace rupture gap), in [0, 1)
};
struct ErrorMapPoint {
  double radius_ratio = 0, volume = 0, contact_angle = 0, gap_fraction = 0;
  double gap = 0;                  // gap / R2
  double force_reference = 0;      // F / (pi gamma sqrt(R1 R2)), Young-Laplace; NaN where unsolved
  double force_closed_form = 0;    // the same for Eq. cohesion-law (0 beyond its rupture)
  double relative_error = 0;       // closed / reference - 1; NaN where unsolved
  double rupture_reference = 0;    // gap / R2 at rupture, Young-Laplace
  double rupture_closed_form = 0;  // gap / R2 at rupture, Lian et al. (the law's)
  std::string note;                // why a point has no reference, if so
};
// `threads` solves run at once; the result is the same for any count.
std::vector<ErrorMapPoint> error_map(const ErrorMapGrid& grid, int threads, const Accuracy& accuracy = {});
// One text per grid, to tell whether a stored map is of this grid.
std::string grid_key(const ErrorMapGrid& grid, const Accuracy& accuracy);

}  // namespace pendular::young_laplace
