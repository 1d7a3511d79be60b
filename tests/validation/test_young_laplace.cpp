// The Young-Laplace reference (validation/young_laplace.*) against what is known in closed form or
// published: its own first integral, Derjaguin's limit, the toroidal approximation, symmetry, Willett
// et al.'s (2000) regression of their numerical solutions for equal spheres and their rupture
// distance, and Lian et al.'s.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "report/capillary_reference.hpp"
#include "validation/young_laplace.hpp"

using namespace pendular::young_laplace;

namespace {
constexpr double pi = std::numbers::pi;

// Willett et al. (2000), Langmuir 16, 9396, appendix: their fit of F / (2 pi gamma R) for equal spheres
// of radius R = 1 against ln V*, theta (rad) and S+ = (S / 2) / sqrt(V / R), S the whole gap.
double willett_force(double volume, double gap, double theta) {
  const double l = std::log(volume), t = theta, t2 = theta * theta;
  const double f1 = (-0.44507 + 0.050832 * t - 1.1466 * t2) + (-0.1119 - 0.000411 * t - 0.1490 * t2) * l +
                    (-0.012101 - 0.0036456 * t - 0.01255 * t2) * l * l +
                    (-0.0005 - 0.0003505 * t - 0.00029076 * t2) * l * l * l;
  const double f2 = (1.9222 - 0.57473 * t - 1.2918 * t2) + (-0.0668 - 0.1201 * t - 0.22574 * t2) * l +
                    (-0.0013375 - 0.0068988 * t - 0.01137 * t2) * l * l;
  const double f3 = (1.268 - 0.01396 * t - 0.23566 * t2) + (0.198 + 0.092 * t - 0.06418 * t2) * l +
                    (0.02232 + 0.02238 * t - 0.009853 * t2) * l * l +
                    (0.0008585 + 0.001318 * t - 0.00053 * t2) * l * l * l;
  const double f4 = (-0.010703 + 0.073776 * t - 0.34742 * t2) + (0.03345 + 0.04543 * t - 0.09056 * t2) * l +
                    (0.0018574 + 0.004456 * t - 0.006257 * t2) * l * l;
  const double s = std::log(0.5 * gap / std::sqrt(volume));
  return std::exp(f1 - f2 * std::exp(f3 * s + f4 * s * s));
}
}  // namespace

TEST_CASE("Young-Laplace: the axial force is the same at both contact lines and along the meniscus",
          "[validation][young-laplace]") {
  // F = 2 pi gamma y cos(phi) - pi y^2 dP is a first integral of the equation: any drift is the
  // integrator's. Equal and unequal spheres, wetting and not, in contact and apart.
  for (const double ratio : {1.0, 2.0, 4.0})
    for (const double theta : {0.0, 0.5})
      for (const double gap : {0.0, 0.02}) {
        const Spheres spheres{1.0 / ratio, 1.0, gap, theta};
        const auto bridge = solve_for_filling_angle(spheres, 0.3, 0.0728);
        REQUIRE(bridge);
        CHECK(bridge->force_second_contact == Approx(bridge->force).epsilon(1e-9));
        CHECK(bridge->largest_force_drift < 1e-9);
        CHECK(bridge->force > 0);     // attractive
        CHECK(bridge->pressure < 0);  // a concave meniscus at these filling angles
      }
}

TEST_CASE("Young-Laplace: a bridge holds the volume asked for, and converges with the step",
          "[validation][young-laplace]") {
  const Spheres spheres{0.5, 1.0, 0.01, 0.3};
  const auto coarse = solve(spheres, 1e-3, 1.0, Accuracy{100});
  const auto fine = solve(spheres, 1e-3, 1.0, Accuracy{400});
  REQUIRE(coarse);
  REQUIRE(fine);
  CHECK(coarse->volume == Approx(1e-3).epsilon(1e-9));
  // RK4: the error falls as the step's fourth power; 100 steps already hold 1e-9 of the force.
  CHECK(coarse->force == Approx(fine->force).epsilon(1e-7));
  CHECK(coarse->filling_angle_1 == Approx(fine->filling_angle_1).epsilon(1e-7));
}

TEST_CASE("Young-Laplace: swapping the spheres changes nothing but which is first", "[validation][young-laplace]") {
  for (const double theta : {0.0, 0.4}) {
    const auto ab = solve(Spheres{0.5, 1.0, 0.01, theta}, 2e-3, 1.0);
    const auto ba = solve(Spheres{1.0, 0.5, 0.01, theta}, 2e-3, 1.0);
    REQUIRE(ab);
    REQUIRE(ba);
    CHECK(ab->force == Approx(ba->force).epsilon(1e-7));
    CHECK(ab->pressure == Approx(ba->pressure).epsilon(1e-7));
    CHECK(ab->filling_angle_1 == Approx(ba->filling_angle_2).epsilon(1e-6));
    CHECK(ab->filling_angle_2 == Approx(ba->filling_angle_1).epsilon(1e-6));
  }
}

TEST_CASE("Young-Laplace: a vanishing bridge at contact pulls with Derjaguin's 4 pi gamma R* cos theta",
          "[validation][young-laplace]") {
  // The meniscus's own curvature corrects the limit at first order in the filling angle beta (the
  // toroidal solution's 1 / (1 + tan(beta / 2)) for equal spheres): the deficit stays below beta / 2
  // and shrinks with the volume.
  for (const double ratio : {1.0, 2.0})
    for (const double theta : {0.0, 0.5}) {
      double previous = 1.0;
      for (const double volume : {1e-5, 1e-7, 1e-9}) {
        const Spheres spheres{1.0 / ratio, 1.0, 0.0, theta};
        const auto bridge = solve(spheres, volume, 0.0728);
        REQUIRE(bridge);
        const double deficit = 1 - bridge->force / derjaguin_contact_force(1.0 / ratio, 1.0, theta, 0.0728);
        CHECK(deficit > 0);
        CHECK(deficit < 0.5 * bridge->filling_angle_1);
        CHECK(deficit < previous);
        previous = deficit;
      }
    }
}

TEST_CASE("Young-Laplace: the toroidal (circle) meniscus is close, and meets it at contact as the bridge vanishes",
          "[validation][young-laplace]") {
  // The toroidal approximation for equal spheres at filling angle beta (Lian et al. 1993): a circular
  // meridian of radius rho_1 = (R (1 - cos beta) + D/2) / cos(beta + theta) and neck radius
  // rho_2 = R sin beta - rho_1 (1 - sin(beta + theta)); the gorge force pi gamma rho_2 (1 + rho_2 / rho_1).
  // Measured against the reference at the same filling angle: within 3.4 % for beta <= 0.4 rad, gaps 0
  // and 0.01 R, theta 0 and 0.5 rad (Lian et al. found the circle within 10 % of their solutions);
  // at contact the two part as about 0.1 beta, so they meet as beta -> 0.
  for (const double theta : {0.0, 0.5})
    for (const double gap : {0.0, 0.01})
      for (const double beta : {0.02, 0.05, 0.1, 0.2, 0.4}) {
        const auto bridge = solve_for_filling_angle(Spheres{1.0, 1.0, gap, theta}, beta, 1.0);
        REQUIRE(bridge);
        const double rho_1 = ((1 - std::cos(beta)) + 0.5 * gap) / std::cos(beta + theta);
        const double rho_2 = std::sin(beta) - rho_1 * (1 - std::sin(beta + theta));
        const double toroidal = pi * rho_2 * (1 + rho_2 / rho_1);
        CHECK(std::abs(toroidal / bridge->force - 1) < 0.04);
        if (gap == 0) CHECK(std::abs(toroidal / bridge->force - 1) < 0.15 * beta);
      }
}

// Close to rupture the search can lose branch a before it meets branch b (docs/capillary-reference.md);
// these three lost it, and the bridges they returned held 4 %, 5 % and 18 % less liquid than asked.
TEST_CASE("Young-Laplace: a bridge holds the volume asked for or is none, close to rupture too",
          "[validation][young-laplace][lab]") {
  struct Line {
    double ratio, volume, contact_angle;
  };
  for (const Line line : {Line{1, 1e-2, 0}, Line{1, 1e-1, 0}, Line{1, 1e-2, 40.0 * pi / 180}}) {
    Spheres spheres{1.0 / line.ratio, 1.0, 0.0, line.contact_angle};
    const double rupture = rupture_gap(spheres, line.volume);
    REQUIRE(std::isfinite(rupture));
    spheres.gap = 0.75 * rupture;  // the line itself is solved: only the point near rupture may lack a bridge
    REQUIRE(solve(spheres, line.volume, 1.0));
    spheres.gap = 0.95 * rupture;
    if (const auto bridge = solve(spheres, line.volume, 1.0))
      CHECK(bridge->volume == Approx(line.volume).epsilon(1e-6));
  }
}

TEST_CASE("Young-Laplace: no bridge past its rupture distance, one just short of it",
          "[validation][young-laplace][lab]") {
  const Spheres spheres{1.0, 1.0, 0.0, 0.0};
  const double rupture = rupture_gap(spheres, 1e-3);
  CHECK(solve(Spheres{1.0, 1.0, 0.98 * rupture, 0.0}, 1e-3, 1.0));
  CHECK_FALSE(solve(Spheres{1.0, 1.0, 1.02 * rupture, 0.0}, 1e-3, 1.0));
  // Unequal spheres at 40 degrees, where the fold lies on branch a: the volume at a window's edge
  // once took the fold past it and put the rupture distance at 0.4686, 2.3 % too far (the smallest
  // volume, solved every 0.005 of gap, crosses 0.05 between 0.455 and 0.460).
  const double theta = 40.0 * pi / 180, r1 = 1.0 / 1.5;
  const double unequal = rupture_gap(Spheres{r1, 1.0, 0.0, theta}, 0.05);
  CHECK(unequal > 0.455);
  CHECK(unequal < 0.460);
  CHECK(solve(Spheres{r1, 1.0, 0.99 * unequal, theta}, 0.05, 1.0));
  CHECK_FALSE(solve(Spheres{r1, 1.0, 1.01 * unequal, theta}, 0.05, 1.0));
}

TEST_CASE("Young-Laplace: rupture distances against Willett's and Lian's expressions",
          "[validation][young-laplace][lab]") {
  // Willett et al. (2000) fitted (1 + theta/2)(V*^(1/3) + 0.1 V*^(2/3)) to their numerical solutions;
  // Lian et al. (1993), the law's rupture, drop the second term. Measured with theta = 0: 0.05 % at
  // V* = 1e-4, 0.2 % at 1e-3, 0.5 % at 1e-2 from Willett's (the term's own rounding to 0.1 is larger
  // than that); Lian's lies 0.5 % to 1.7 % below ours, its missing term.
  for (const double volume : {1e-4, 1e-3, 1e-2}) {
    const double rupture = rupture_gap(Spheres{1.0, 1.0, 0.0, 0.0}, volume);
    CHECK(rupture == Approx(willett_rupture_gap(1.0, volume, 0.0)).epsilon(0.01));
    CHECK(rupture == Approx(lian_rupture_gap(volume, 0.0)).epsilon(0.02));
    CHECK(rupture > lian_rupture_gap(volume, 0.0));
  }
  // theta > 0: (1 + theta/2) is Lian et al.'s linear reading of their solutions; ours lie below it,
  // measured -6.0 % (V* = 1e-4) and -5.8 % (1e-2) at 20 degrees, -2.1 % and -1.6 % at 40 degrees. A
  // linear factor cannot follow a dependence that is not linear; the bound is those readings' size.
  for (const double theta : {20.0 * pi / 180, 40.0 * pi / 180})
    for (const double volume : {1e-4, 1e-2}) {
      const double rupture = rupture_gap(Spheres{1.0, 1.0, 0.0, theta}, volume);
      CHECK(rupture == Approx(willett_rupture_gap(1.0, volume, theta)).epsilon(0.07));
    }
}

TEST_CASE("Young-Laplace: forces against Willett's regression of their numerical solutions",
          "[validation][young-laplace][lab]") {
  // Willett et al. fitted their solutions for equal spheres with the regression above. Measured between
  // the two: at most 1.9 % from contact to 0.6 of the rupture distance with theta = 0, and 3.6 % with
  // theta > 0 to 0.3 of it (40 degrees, V* = 1e-4); nearer rupture they part by up to 8 %, where the
  // regression's ln S+ form bends away, so those gaps are not compared. The bounds are those
  // measurements rounded up: they catch a solver that goes wrong, they do not rate the regression.
  for (const double theta : {0.0, 20.0 * pi / 180, 40.0 * pi / 180})
    for (const double volume : {1e-4, 1e-3, 1e-2}) {
      const double rupture = willett_rupture_gap(1.0, volume, theta);
      for (const double fraction : {1e-4, 0.1, 0.3, 0.6}) {
        if (theta > 0 && fraction > 0.3) continue;
        const double gap = fraction * rupture;
        const auto bridge = solve(Spheres{1.0, 1.0, gap, theta}, volume, 1.0);
        REQUIRE(bridge);
        const double bound = theta == 0 ? 0.025 : 0.04;
        CHECK(bridge->force / (2 * pi) == Approx(willett_force(volume, gap, theta)).epsilon(bound));
      }
    }
}

TEST_CASE("The report's capillary map is kept by its grid and read back, never trusted without its key",
          "[validation][young-laplace][lab]") {
  const auto dir = std::filesystem::temp_directory_path() / "pendular-capillary-map";
  std::filesystem::remove_all(dir);
  pendular::AnalysisSpec grid;
  grid.radius_ratios = {1.0};
  grid.volumes = {1e-3};
  grid.contact_angles = {0.0};
  grid.gap_fractions = {0.0, 0.5};
  const auto first = pendular::capillary_error_map(grid, dir, 1);
  CHECK_FALSE(first.reused);
  REQUIRE(first.points.size() == 2);
  const auto again = pendular::capillary_error_map(grid, dir, 1);
  CHECK(again.reused);
  REQUIRE(again.points.size() == 2);
  CHECK(again.points[1].relative_error == Approx(first.points[1].relative_error).epsilon(1e-5));  // 6 digits in the CSV
  // Another grid in between does not evict the first.
  pendular::AnalysisSpec other = grid;
  other.gap_fractions = {0.0};
  CHECK_FALSE(pendular::capillary_error_map(other, dir, 1).reused);
  CHECK(pendular::capillary_error_map(grid, dir, 1).reused);
  // A kept map whose key file is gone is computed again.
  for (const auto& entry : std::filesystem::directory_iterator(dir / "capillary-maps"))
    if (entry.path().extension() == ".key") std::filesystem::remove(entry.path());
  CHECK_FALSE(pendular::capillary_error_map(grid, dir, 1).reused);
  std::filesystem::remove_all(dir);
}
