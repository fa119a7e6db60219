#pragma once
// The conductor an E field is computed in: air (E = -dA/dt of the coil alone, [Matthaeus2008]
// §2.2.2.2) or a homogeneous sphere (the total E including the surface-charge field,
// kernels/sphere_field.h; [HellerVanHulsteyn1992], [Eaton1992]). The sphere is given in the
// points' (world / mesh) frame, mm. Inside the sphere the total E does not depend on the radius,
// only on the centre; the radius says where the model holds: every field point must lie inside
// it and every coil element outside it, at every pose (check_sphere_geometry).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "coil/coil.h"
#include "core/point_matrix.h"

namespace cm::field {

enum class HeadModelKind { Air, Sphere };

HeadModelKind parse_head_model(const std::string& s);  // "air" | "sphere"; throws InputError
const char* head_model_name(HeadModelKind k);          // "air", "sphere"

struct HeadModel {
  HeadModelKind kind = HeadModelKind::Air;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mm, world frame (Sphere)
  double radius = 0;                                 // mm (Sphere)
};

// Sphere: centre finite within the coordinate limits and radius finite and > 0; else InputError.
// Air: nothing to check.
void validate_head_model(const HeadModel& model);

// Sphere only (Air returns at once): throws InputError naming the first point (0-based row)
// farther than the radius from the centre, and the first coil element (segment, ring or dipole,
// 0-based) with any part within the radius at one of the poses ^W T_C (named by 0-based index).
void check_sphere_geometry(const HeadModel& model, const coil::Coil& coil, const PointsRef& points,
                           const std::vector<Eigen::Matrix4d>& coil_to_world);

// The sphere centre in the coil frame of each pose: R^T (c - t), 3 per pose (the kernels' input).
std::vector<double> sphere_centres_in_coil(const HeadModel& model, const std::vector<Eigen::Matrix4d>& coil_to_world);

}  // namespace cm::field
