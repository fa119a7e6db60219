#include "calibration/handheld_calibration.h"

#include <algorithm>

#include "core/input_error.h"

namespace cm::calibration {

Pose handheld_probe_calibration(const Pose& X, const Pose& B_a, const Pose& C_a) { return X * B_a.inverse() * C_a; }

Pose coil_frame_from_points(const Eigen::Vector3d& c0, const Eigen::Vector3d& c1, const Eigen::Vector3d& c2,
                            double offset_along_z) {
  const Eigen::Vector3d d1 = c1 - c0;
  const double scale = std::max({d1.norm(), (c2 - c0).norm(), 1e-300});
  if (d1.norm() <= 1e-9 * scale || d1.norm() == 0)
    throw InputError("coil frame: c1 coincides with the centre c0 (no x direction)");
  const Eigen::Vector3d cx = d1.normalized();                     // Eq. 3.3
  const Eigen::Vector3d d2 = (c2 - c0) - cx * (c2 - c0).dot(cx);  // Eq. 3.4, Gram-Schmidt
  if (d2.norm() <= 1e-9 * scale) throw InputError("coil frame: c0, c1, c2 are collinear (no y direction)");
  const Eigen::Vector3d cy = d2.normalized();
  const Eigen::Vector3d cz = cx.cross(cy);  // Eq. 3.5
  Pose T = Pose::Identity();
  // [Matthaeus2008] axes (C_X front, C_Y right rim) to the package coil frame (+y handle = -C_X).
  T.block<3, 1>(0, 0) = cy;
  T.block<3, 1>(0, 1) = -cx;
  T.block<3, 1>(0, 2) = cz;
  T.block<3, 1>(0, 3) = c0 + offset_along_z * cz;  // Eq. 3.2, moved by the coil thickness
  return T;
}

}  // namespace cm::calibration
