#include "engine/walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pendular {

Wall Wall::make_plane(const Vec3& point, const Vec3& normal, const ContactLawParameters& law) {
  if (normal.norm() == 0.0) throw std::invalid_argument("plane wall: zero normal");
  Wall wall;
  wall.shape = WallShapeKind::plane;
  wall.plane = {point, normal.normalized()};
  wall.law_parameters = law;
  wall.law = ContactLaw::from(law);
  return wall;
}

Wall Wall::make_cylinder(const Vec3& axis_point, double radius, double z_min, double z_max,
                         const ContactLawParameters& law) {
  if (!(radius > 0.0) || !(z_max > z_min)) throw std::invalid_argument("cylinder wall: bad radius or height");
  Wall wall;
  wall.shape = WallShapeKind::cylinder;
  wall.cylinder = {axis_point, radius, z_min, z_max};
  wall.law_parameters = law;
  wall.law = ContactLaw::from(law);
  return wall;
}

Vec3 Wall::reference_point() const {
  if (shape == WallShapeKind::plane) return plane.point;
  return {cylinder.axis_point.x(), cylinder.axis_point.y(), 0.5 * (cylinder.z_min + cylinder.z_max)};
}

Vec3 Wall::current_velocity() const {
  if (drive == WallDrive::fixed) return Vec3::Zero();
  if (drive == WallDrive::velocity) return velocity;
  // Controlled along the normal, prescribed across it.
  const Vec3 n = plane.normal;
  return velocity - velocity.dot(n) * n + normal_velocity * n;
}

void Wall::translate(const Vec3& by) {
  displacement += by;
  if (shape == WallShapeKind::plane) {
    plane.point += by;
  } else {
    cylinder.axis_point += by;
    cylinder.z_min += by.z();
    cylinder.z_max += by.z();
  }
}

WallProximity cylinder_proximity(const CylinderShape& cylinder, const Vec3& center, const CylinderShape* hidden_by) {
  const double dx = center.x() - cylinder.axis_point.x();
  const double dy = center.y() - cylinder.axis_point.y();
  const double r = std::hypot(dx, dy);
  // Closest point of the solid {r >= R, z_min <= z <= z_max} in the (r, z) half-plane.
  const double closest_r = std::max(r, cylinder.radius);
  const double closest_z = std::clamp(center.z(), cylinder.z_min, cylinder.z_max);
  const double dr = closest_r - r;
  const double dz = closest_z - center.z();
  // Radial unit vector; on the axis any horizontal direction serves.
  const double ux = r > 0.0 ? dx / r : 1.0;
  const double uy = r > 0.0 ? dy / r : 0.0;
  const double distance = std::hypot(dr, dz);
  if (distance == 0.0) return {Vec3(ux, uy, 0.0), 0.0};  // center inside the solid
  if (hidden_by && dz != 0.0) {
    // The closest point is on an end face or rim edge: inside the partner's solid it is no surface.
    const double px = cylinder.axis_point.x() + closest_r * ux - hidden_by->axis_point.x();
    const double py = cylinder.axis_point.y() + closest_r * uy - hidden_by->axis_point.y();
    const double tolerance = 1e-12 * cylinder.radius;
    if (std::hypot(px, py) >= hidden_by->radius - tolerance && closest_z >= hidden_by->z_min - tolerance &&
        closest_z <= hidden_by->z_max + tolerance)
      return {Vec3(ux, uy, 0.0), std::numeric_limits<double>::infinity()};
  }
  return {Vec3(ux * dr / distance, uy * dr / distance, dz / distance), distance};
}

}  // namespace pendular
