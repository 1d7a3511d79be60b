#pragma once
// Rigid walls: infinite planes and the inner surface of a vertical cylinder of finite height.
// Each is fixed, driven at a prescribed velocity, or force-controlled along its normal (the lid).
#include <vector>

#include "engine/contact/model.hpp"
#include "engine/types.hpp"

namespace pendular {

// Half-space boundary: grains live on the side the normal points to.
struct PlaneShape {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit
};

// Solid ring r >= radius, z_min <= z <= z_max around a vertical axis through axis_point: grains live
// inside. Treating the ring as solid outward gives the lateral surface, the annular end faces and the
// rim edges from one closest-point rule, which is what a split shear cell needs where rings offset.
struct CylinderShape {
  Vec3 axis_point = Vec3::Zero();  // only x, y matter
  double radius = 0;
  double z_min = 0;
  double z_max = 0;
};

enum class WallShapeKind { plane, cylinder };
enum class WallDrive {
  fixed,
  velocity,          // translates at `velocity`
  force_controlled,  // Newtonian along the plane normal under `applied_load`; `velocity` prescribes the rest
};

struct Wall {
  WallShapeKind shape = WallShapeKind::plane;
  PlaneShape plane;
  CylinderShape cylinder;
  WallDrive drive = WallDrive::fixed;
  Vec3 velocity = Vec3::Zero();  // prescribed part of the velocity, m/s
  double mass = 0;               // kg, force-controlled walls only
  double applied_load = 0;       // N, pushes along +normal (into the grains); the lid's total load N
  double load_damping = 0;       // N s/m, optional viscous damping of the controlled motion
  // Force-controlled walls: free across the normal as well (Newtonian under the grains' pull, with
  // `velocity` as its state) instead of prescribed there: the shear cell's lid rides on the grains.
  bool free_across = false;
  // Split cells: another cylinder this one meets at an end. Its end faces and rim edges are hidden
  // where they lie inside that partner's solid (the two rings form one wall there, with no seam);
  // only the parts exposed by an offset act. The simulation keeps seam_shape in step with the partner.
  int seam_partner = -1;
  CylinderShape seam_shape;
  ContactLawParameters law_parameters;  // grain-wall law: its own friction coefficient
  ContactLaw law = ContactLaw::from(law_parameters);

  // Measured, reset every step: what the grains exert on the wall.
  Vec3 force_from_grains = Vec3::Zero();
  Vec3 torque_from_grains = Vec3::Zero();     // about reference_point()
  double normal_velocity = 0;                 // controlled component, force-controlled walls
  Vec3 displacement = Vec3::Zero();           // total since the start
  Vec3 displacement_at_build = Vec3::Zero();  // at the last neighbor-list build

  static Wall make_plane(const Vec3& point, const Vec3& normal, const ContactLawParameters& law);
  static Wall make_cylinder(const Vec3& axis_point, double radius, double z_min, double z_max,
                            const ContactLawParameters& law);
  Vec3 reference_point() const;
  Vec3 current_velocity() const;
  void translate(const Vec3& by);
};

// Closest point of the wall's solid to a sphere center; the contact normal runs from the sphere
// center towards it. distance <= 0 would mean the center is inside the solid.
struct WallProximity {
  Vec3 normal = Vec3::UnitZ();  // unit, from the sphere center towards the wall
  double distance = 0;          // center to the wall's surface
};

inline WallProximity plane_proximity(const PlaneShape& plane, const Vec3& center) {
  return {-plane.normal, (center - plane.point).dot(plane.normal)};
}

// `hidden_by`: a partner solid that covers this ring's end faces and edges where they overlap.
WallProximity cylinder_proximity(const CylinderShape& cylinder, const Vec3& center,
                                 const CylinderShape* hidden_by = nullptr);

inline WallProximity wall_proximity(const Wall& wall, const Vec3& center) {
  if (wall.shape == WallShapeKind::plane) return plane_proximity(wall.plane, center);
  return cylinder_proximity(wall.cylinder, center, wall.seam_partner >= 0 ? &wall.seam_shape : nullptr);
}

}  // namespace pendular
