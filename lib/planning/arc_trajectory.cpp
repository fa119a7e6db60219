#include "planning/arc_trajectory.h"

#include <cmath>
#include <stdexcept>

#include "robot/inverse_kinematics.h"

namespace cm::planning {

Pose arc_coil_pose(const ArcTrajectory& arc, double angle_deg) {
  const Eigen::Vector3d u = arc.axis.normalized();
  const Eigen::Vector3d d = Eigen::AngleAxisd(angle_deg * M_PI / 180.0, u) * arc.start_direction.normalized();
  const Eigen::Vector3d z = -d;
  const Eigen::Vector3d y = Eigen::AngleAxisd(arc.yaw_deg * M_PI / 180.0, z) * u.cross(z).normalized();
  Pose T = Pose::Identity();
  T.block<3, 1>(0, 0) = y.cross(z);
  T.block<3, 1>(0, 1) = y;
  T.block<3, 1>(0, 2) = z;
  T.block<3, 1>(0, 3) = arc.centre + arc.radius_mm * d;
  return T;
}

std::vector<Pose> arc_coil_poses(const ArcTrajectory& arc) {
  std::vector<Pose> out;
  for (int i = 1; i <= arc.poses; ++i)
    out.push_back(arc_coil_pose(arc, arc.from_deg + (arc.to_deg - arc.from_deg) * i / arc.poses));
  return out;
}

PathRequest thesis_like_request(const robot::Robot& viper) {
  ArcTrajectory arc;  // defaults: the example
  PathRequest req;
  req.flange_to_coil = Pose::Identity();
  req.flange_to_coil(2, 3) = 100;
  req.coil_poses = arc_coil_poses(arc);
  const Pose start_flange = arc_coil_pose(arc, arc.from_deg) * rigid_inverse(req.flange_to_coil);
  bool found = false;
  for (const auto& s : robot::inverse_kinematics(viper, start_flange))
    if (s.configuration == 0) {  // arm front, elbow branch 0, hand noflip; first j6 representative
      req.start_deg = s.q_deg;
      found = true;
      break;
    }
  if (!found) throw std::logic_error("thesis_like_request: start pose unreachable (not the Viper s850?)");
  req.configuration_mask = (1u << 0) | (1u << 4);  // hand may flip, arm and elbow fixed
  for (int i = 0; i < arc.poses; ++i)
    req.head_distance_mm.push_back(i + 1 < arc.poses - 1 ? 40.0 : (i + 1 == arc.poses ? 0.0 : 20.0));
  return req;
}

}  // namespace cm::planning
