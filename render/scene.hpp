#pragma once
// What a render draws, as plain data: one stored snapshot of a shear cell (grains, the touching or
// bonded pairs with their normal forces, the cell at that moment) and how to look at it. Frame: x is
// the shear direction, z points up, so the paper's vertical xy plane (y up) is our x-z plane.
#include <Eigen/Core>

#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pendular::render {

struct CellOutline {
  double radius = 0;             // m, inner radius of both rings
  double lower_height = 0;       // m, top of the fixed lower ring: the shear plane
  double upper_ring_height = 0;  // m
  double ring_offset = 0;        // m, the upper ring's displacement along x (the shear distance)
  double lid_height = 0;         // m, lid above the floor; 0: not drawn
};

struct SnapshotScene {
  std::vector<Eigen::Vector3d> position;      // m
  std::vector<double> radius;                 // m
  std::vector<Eigen::Vector3d> displacement;  // m, since the run's first snapshot (empty: unknown)
  std::vector<std::array<long, 2>> pairs;     // touching or bonded grains
  std::vector<double> normal_force;           // N per pair, positive in compression
  std::vector<double> bond_volume;            // m^3 per pair, 0 for a dry contact
  std::optional<CellOutline> cell;
  double shear_distance = 0;  // m
  double water_content = 0;
  std::string label;  // e.g. the case id
};

enum class CameraKind { front, top, orbit };

struct Slab {
  double center = 0;     // m, along y
  double thickness = 0;  // m
  bool contains(double y) const { return std::abs(y - center) <= 0.5 * thickness; }
};

struct ViewOptions {
  int width = 1200, height = 900;  // pixels of the written image
  int supersample = 2;             // drawn at this many times the size, then box-filtered (OSMesa has no MSAA)
  CameraKind camera = CameraKind::front;
  double azimuth_deg = -60, elevation_deg = 25;  // orbit camera, around the cell axis
  std::optional<Slab> slab;                      // keep grains (centers) and bonds (midpoints) in it
  std::optional<double> cutaway_y;               // keep grains with y >= this (the front half removed)
};

enum class NetworkKind { compressive, tensile, combined };

struct NetworkOptions {
  NetworkKind kind = NetworkKind::combined;
  // Bonds whose |f_n| is below this fraction of the mean |f_n| of their kind are left out: 1 keeps the
  // strong network only, as Fig. 11 leaves out the weak forces (the paper gives no threshold).
  double weak_fraction = 1.0;
  double max_width_px = 9;  // the largest |f_n| of the image, in output pixels
};

enum class GrainColouring { size, displacement, wet_coordination };

struct GrainOptions {
  GrainColouring colour = GrainColouring::size;
};

// What a render did, for the caller to print.
struct RenderStats {
  std::size_t grains_drawn = 0, bonds_drawn = 0, bonds_left_out = 0;
  double threshold_compressive = 0, threshold_tensile = 0;  // N
  double seconds = 0;
  double metres_per_pixel = 0;                                      // of the output image, at the focus
  std::function<Eigen::Vector2d(const Eigen::Vector3d&)> to_pixel;  // world point -> output pixel (x right, y down)
};

}  // namespace pendular::render
