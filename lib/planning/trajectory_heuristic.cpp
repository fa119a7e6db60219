#include "planning/trajectory_heuristic.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/enum_names.h"
#include "core/input_error.h"

namespace cm::planning {

namespace {
constexpr double kDeg = M_PI / 180;

double signed_angle(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& axis) {
  return std::atan2(from.cross(to).dot(axis), from.dot(to));
}

// Coil rotation on the arc: z = F_y, x = F_x turned about F_y by gamma.
Eigen::Matrix3d arc_rotation(const Eigen::Vector3d& radial, const Eigen::Vector3d& k, double gamma_rad) {
  const Eigen::Vector3d fy = -radial, fx = k.cross(radial).normalized();
  const Eigen::Vector3d x = Eigen::AngleAxisd(gamma_rad, fy) * fx;
  Eigen::Matrix3d R;
  R << x, fy.cross(x), fy;
  return R;
}

// gamma of a coil x axis at the arc point with unit radial direction `radial`.
double yaw_at(const Eigen::Vector3d& coil_x, const Eigen::Vector3d& radial, const Eigen::Vector3d& k) {
  const Eigen::Vector3d fy = -radial, fx = k.cross(radial).normalized();
  const Eigen::Vector3d v = coil_x - coil_x.dot(fy) * fy;
  if (v.norm() < 1e-9) throw InputError("trajectory: a coil x axis is parallel to the arc normal; yaw undefined");
  return signed_angle(fx, v, fy);
}

Pose make_pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Pose T = Pose::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = t;
  return T;
}
}  // namespace

const char* segment_name(TrajectorySegment s) {
  static const EnumNames<TrajectorySegment> names = {{TrajectorySegment::start, "start"},
                                                     {TrajectorySegment::lift, "lift"},
                                                     {TrajectorySegment::arc, "arc"},
                                                     {TrajectorySegment::lower, "lower"}};
  return enum_name(names, s);
}

double arc_yaw_deg(const Pose& coil_pose, const Eigen::Vector3d& head_centre, const Eigen::Vector3d& arc_axis) {
  const Eigen::Vector3d radial = (coil_pose.block<3, 1>(0, 3) - head_centre).normalized();
  return yaw_at(coil_pose.block<3, 1>(0, 0), radial, arc_axis) / kDeg;
}

HeuristicTrajectory heuristic_trajectory(const headsurface::HeadSurface& head, const Pose& start, const Pose& target,
                                         const Eigen::Vector3d& head_centre, const TrajectoryHeuristic& P) {
  const Eigen::Vector3d& m = head_centre;  // the formulas' name (header: F_x = k x (c - m))
  for (const Pose* T : {&start, &target})
    if (!T->allFinite() || orthonormality_error(T->topLeftCorner<3, 3>()) > 1e-6)
      throw InputError(std::string("trajectory: the ") + (T == &start ? "start" : "target") +
                       " pose is not a rigid transform (tolerance 1e-6)");
  if (!m.allFinite()) throw InputError("trajectory: the head centre is not finite");
  if (P.arc_poses_max < 1 || P.lower_poses_max < 1 || !(P.arc_deg_per_pose > 0) || !(P.lower_deg_per_pose > 0) ||
      P.lift_min_mm < 0 || P.lift_max_mm < P.lift_min_mm || P.lift_per_deg < 0)
    throw InputError(
        "trajectory: heuristic parameters out of range (pose counts >= 1, steps > 0, 0 <= lift_min <= lift_max)");
  const Eigen::Vector3d s = start.block<3, 1>(0, 3), e = target.block<3, 1>(0, 3), ze = target.block<3, 1>(0, 2);
  if ((s - m).norm() < 1e-6 || (e - m).norm() < 1e-6)
    throw InputError("trajectory: the start or target coil origin is at the head centre");

  HeuristicTrajectory out;
  out.head_centre = m;
  // phi from the unlifted directions (the lift is radial, so s' has the same direction as s).
  const Eigen::Vector3d a_dir = (s - m).normalized();
  // d depends on phi, and e' = e - d z_e on d: phi from e first (exact when z_e is radial), then d.
  const auto angle_to = [&](const Eigen::Vector3d& p) {
    return std::acos(std::clamp(a_dir.dot((p - m).normalized()), -1.0, 1.0));
  };
  double phi = angle_to(e) / kDeg;
  const double d = std::min(P.lift_max_mm, P.lift_min_mm + P.lift_per_deg * phi);
  const Eigen::Vector3d e_up = e - d * ze;
  if ((e_up - m).norm() < 1e-6) throw InputError("trajectory: the lifted target is at the head centre");
  phi = angle_to(e_up) / kDeg;
  out.lift_mm = d;
  out.arc_deg = phi;
  out.n_a = std::clamp(static_cast<int>(std::ceil(phi / P.arc_deg_per_pose - 1e-12)), 1, P.arc_poses_max);
  out.n_t = std::clamp(1 + static_cast<int>(std::floor(phi / P.lower_deg_per_pose)), 1, P.lower_poses_max);

  const Eigen::Vector3d b_dir = (e_up - m).normalized();
  Eigen::Vector3d k = a_dir.cross(b_dir);
  if (k.norm() < 1e-9) {
    if (a_dir.dot(b_dir) < 0) {
      std::ostringstream msg;
      msg << "trajectory infeasible: start and target lie on opposite sides of the head centre (arc angle " << phi
          << " deg), so the arc plane is undefined; move the coil to an intermediate pose first";
      throw InputError(msg.str());
    }
    // A radial move: any axis normal to a serves.
    const Eigen::Vector3d helper = std::abs(a_dir.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    k = a_dir.cross(helper);
  }
  k.normalize();
  out.arc_axis = k;

  out.poses.push_back(start);
  out.segments.push_back(TrajectorySegment::start);
  Eigen::Vector3d s_up = s;
  out.lift_skipped = head.signed_distance(s) > P.skip_lift_beyond_mm;
  if (!out.lift_skipped) {
    s_up = s + d * a_dir;
    out.poses.push_back(make_pose(start.topLeftCorner<3, 3>(), s_up));
    out.segments.push_back(TrajectorySegment::lift);
  }
  const double r0 = (s_up - m).norm(), r1 = (e_up - m).norm();
  const double gs = yaw_at(start.block<3, 1>(0, 0), a_dir, k);
  double ge = yaw_at(target.block<3, 1>(0, 0), b_dir, k);
  while (ge - gs > M_PI) ge -= 2 * M_PI;
  while (ge - gs < -M_PI) ge += 2 * M_PI;
  out.start_yaw_deg = gs / kDeg;
  out.end_yaw_deg = ge / kDeg;
  for (int i = 1; i <= out.n_a; ++i) {
    const double t = static_cast<double>(i) / out.n_a;
    const Eigen::Vector3d radial = i == out.n_a ? b_dir : Eigen::Vector3d(Eigen::AngleAxisd(t * phi * kDeg, k) * a_dir);
    const double gamma = (1 - t) * gs + t * ge;
    out.poses.push_back(make_pose(arc_rotation(radial, k, gamma), m + ((1 - t) * r0 + t * r1) * radial));
    out.segments.push_back(TrajectorySegment::arc);
    out.arc_t.resize(out.poses.size(), -1);
    out.yaw_deg.resize(out.poses.size(), 0);
    out.arc_t.back() = t;
    out.yaw_deg.back() = gamma / kDeg;
  }
  const Eigen::Matrix3d turn = out.poses.back().topLeftCorner<3, 3>().transpose() * target.topLeftCorner<3, 3>();
  out.lower_turn_deg = Eigen::AngleAxisd(turn).angle() / kDeg;
  for (int j = 1; j <= out.n_t; ++j) {
    Pose T = target;
    if (j < out.n_t) T.block<3, 1>(0, 3) = e - (1 - static_cast<double>(j) / out.n_t) * d * ze;
    out.poses.push_back(T);
    out.segments.push_back(TrajectorySegment::lower);
  }
  out.arc_t.resize(out.poses.size(), -1);
  out.yaw_deg.resize(out.poses.size(), 0);
  return out;
}

}  // namespace cm::planning
