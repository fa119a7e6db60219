#pragma once
// Coil poses on a circular arc around a head centre, the shape of [Matthaeus2008]'s trajectories
// (Sec. 3.4.2, Fig. 3.12) without a head mesh: coil z towards the centre, coil y along the arc axis
// turned by yaw about z. Used for the thesis-like example (Sec. 3.4.3.5), tests and benchmarks.
// Units mm and degrees, robot base frame.
#include <vector>

#include "core/rigid_transform.h"
#include "planning/path_planning.h"

namespace cm::planning {

struct ArcTrajectory {
  Eigen::Vector3d centre{300, 0, 0};
  double radius_mm = 130;
  Eigen::Vector3d axis{1, 0, 0};             // the arc turns about this axis through the centre
  Eigen::Vector3d start_direction{0, 1, 0};  // centre -> coil at angle 0 (perpendicular to axis)
  double from_deg = 20, to_deg = 160;
  int poses = 10;  // interpolation poses after the start
  double yaw_deg = 90;
};

// The coil pose at one arc angle.
Pose arc_coil_pose(const ArcTrajectory& arc, double angle_deg);

// Poses at from + (to - from) * i / poses, i = 1..poses (the start, i = 0, is not included).
std::vector<Pose> arc_coil_poses(const ArcTrajectory& arc);

// The thesis-like left-to-right temporal example on the Viper s850: coil 100 mm in front of the
// flange, 10 poses over 140 deg of arc, start in the hand "noflip" state at the arc's first pose,
// arm and elbow fixed to the start's states (as in Sec. 3.4.3.5), head distance 40 mm falling to 0
// at the end pose. The robot must be the Viper s850.
PathRequest thesis_like_request(const robot::Robot& viper);

}  // namespace cm::planning
