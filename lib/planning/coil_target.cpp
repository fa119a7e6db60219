#include "planning/coil_target.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/input_error.h"

namespace cm::planning {

namespace {
constexpr double kDeg = M_PI / 180;

Eigen::Vector3d yaw_reference(const Eigen::Vector3d& n, const TargetFrame& frame) {
  Eigen::Vector3d r = frame.anterior - frame.anterior.dot(n) * n;
  // Where N is normal to the surface, continue N_par from the neighbourhood: just above the forehead
  // (n.N > 0) N_par points down the forehead, just above the occiput (n.N < 0) up the back of the head.
  if (r.norm() < 1e-3 * frame.anterior.norm())
    r = (frame.anterior.dot(n) > 0 ? -1.0 : 1.0) * (frame.superior - frame.superior.dot(n) * n);
  if (r.norm() < 1e-9)
    throw InputError("coil target: the anterior and superior directions are both normal to the surface");
  return r.normalized();
}
}  // namespace

CoilTarget tangential_pose(const Eigen::Vector3d& p, const Eigen::Vector3d& n_in, const TargetSpec& spec,
                           const TargetFrame& frame) {
  if (!p.allFinite() || !n_in.allFinite() || n_in.norm() == 0)
    throw InputError("coil target: point or normal not finite");
  if (!std::isfinite(spec.distance_mm) || !std::isfinite(spec.yaw_deg) || !std::isfinite(spec.shift_x_mm) ||
      !std::isfinite(spec.shift_y_mm))
    throw InputError("coil target: distance, yaw and shifts must be finite numbers");
  if (spec.distance_mm < 0)
    throw InputError("coil target: the coil distance from the scalp (--distance) must be >= 0 mm, got " +
                     std::to_string(spec.distance_mm) + " (a negative distance puts the coil inside the head)");
  const Eigen::Vector3d n = n_in.normalized();
  CoilTarget t;
  t.surface_point = p;
  t.normal = n;
  t.yaw_reference = yaw_reference(n, frame);
  const Eigen::Vector3d z = -n, y0 = -t.yaw_reference, x0 = y0.cross(z);  // handle backwards at gamma = 0
  Eigen::Matrix3d R0;
  R0 << x0, y0, z;
  const Eigen::Matrix3d R = R0 * Eigen::AngleAxisd(spec.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.pose.topLeftCorner<3, 3>() = R;
  t.pose.topRightCorner<3, 1>() = p + spec.distance_mm * n + spec.shift_x_mm * R.col(0) + spec.shift_y_mm * R.col(1);
  return t;
}

CoilTarget coil_target(const headsurface::HeadSurface& head, const TargetSpec& spec, const TargetFrame& frame) {
  if (!spec.point.allFinite()) throw InputError("coil target: the marked point is not finite");
  if (!(frame.normal_radius_mm > 0)) throw InputError("coil target: the normal radius must be > 0 mm");
  if (!(frame.anterior.norm() > 0) || !(frame.superior.norm() > 0) || !frame.anterior.allFinite() ||
      !frame.superior.allFinite())
    throw InputError(
        "coil target: the anterior and superior directions (--anterior/--superior) must be finite "
        "non-zero vectors");
  const Eigen::Vector3d p = head.closest_point(spec.point).point;
  return tangential_pose(p, head.normal(p, frame.normal_radius_mm), spec, frame);
}

double yaw_of(const Pose& coil_pose, const Eigen::Vector3d& n, const TargetFrame& frame) {
  const Eigen::Vector3d ref = -yaw_reference(n.normalized(), frame);  // the handle at gamma = 0
  const Eigen::Vector3d y = coil_pose.block<3, 1>(0, 1), z = coil_pose.block<3, 1>(0, 2);
  return std::atan2(ref.cross(y).dot(z), ref.dot(y)) / kDeg;
}

}  // namespace cm::planning
