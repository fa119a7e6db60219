#pragma once
// Least-squares sphere through points (a scalp mesh's vertices, digitised scalp points): minimises
// sum (|p_i - c| - r)^2 (geometric distance) by Gauss-Newton from the algebraic fit
// |p|^2 = 2 c.p + (r^2 - |c|^2), solved by QR. Inputs in mm; returns centre, radius and the RMS
// and maximum of the residuals |p_i - c| - r (mm). Throws InputError for fewer than 4 points,
// non-finite coordinates or (nearly) coplanar points, naming `what`.
#include <Eigen/Dense>
#include <string>

#include "core/point_matrix.h"

namespace cm::field {

struct SphereFit {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
  double rms_mm = 0, max_abs_mm = 0;
};

SphereFit fit_sphere(const PointsRef& points, const std::string& what = "points");

}  // namespace cm::field
