#pragma once
// The robot-independent coil trajectory of [Matthaeus2008] Sec. 3.4.2 (Fig. 3.11), image coordinates, mm/deg.
// Input: start and target coil poses ^I T_C^s, ^I T_C^e, the head surface and the head centre m.
//  1. Lift: the start origin s moves by d along u = (s - m)/|s - m| keeping its rotation (one pose
//     s' = s + d u); skipped when s is more than skip_lift_beyond_mm (100) from the head.
//  2. Arc about m from s' to e' = e - d z_e (d above the target along its -z): c(t) = m + r(t) R(k, t phi) a,
//     a = (s' - m)/|s' - m|, k = a x b / |a x b| (b likewise for e'), phi = angle(a, b), r(t) linear
//     from |s' - m| to |e' - m|. Frame F: F_y = (m - c)/|m - c| (the coil's z), F_x = k x (c - m)/|c - m|
//     (the circular tangent), F_z = F_x x F_y = k. The coil x at t is F_x turned about F_y by
//     gamma(t) = (1 - t) gamma_s + t gamma_e, gamma_s/gamma_e the signed angles from F_x to the
//     projections of the start/target coil x axes onto the plane normal to F_y, unwrapped so that
//     |gamma_e - gamma_s| <= 180. Poses at t = i / n_a, i = 1..n_a.
//  3. Lower along z_e in n_t equidistant steps, rotation of the target; the last pose is the target.
//     The first lowering pose turns the coil from the arc's radial z to z_e (lower_turn_deg: the angle
//     between the target's inward normal and the direction to m; 0 on a sphere about m).
// d, n_a, n_t grow linearly with phi (deg) up to maxima ([Matthaeus2008] gives the rule, not the constants;
// ours below give n = n_a + n_t = 25 at large arcs, [Matthaeus2008]'s run-time example):
//   d = min(lift_max, lift_min + lift_per_deg phi), n_a = clamp(ceil(phi / arc_deg_per_pose), 1, arc_poses_max),
//   n_t = clamp(1 + floor(phi / lower_deg_per_pose), 1, lower_poses_max).
// Total 1 + [1 lift] + n_a + n_t poses, pose 0 = the start. Throws cm::InputError when start and
// target lie on opposite sides of m (arc plane undefined: move to an intermediate pose first), or a
// pose is at the head centre.
#include <string>
#include <vector>

#include "core/describe.h"
#include "core/rigid_transform.h"
#include "headsurface/head_surface.h"

namespace cm::planning {

struct TrajectoryHeuristic {
  double lift_min_mm = 10, lift_per_deg = 0.4, lift_max_mm = 50;
  double skip_lift_beyond_mm = 100;
  double arc_deg_per_pose = 7.5;
  int arc_poses_max = 20;
  double lower_deg_per_pose = 30;
  int lower_poses_max = 5;
};

enum class TrajectorySegment { start, lift, arc, lower };
const char* segment_name(TrajectorySegment s);

struct HeuristicTrajectory {
  std::vector<Pose> poses;
  std::vector<TrajectorySegment> segments;
  std::vector<double> arc_t;
  std::vector<double> yaw_deg;
  Eigen::Vector3d head_centre{0, 0, 0};
  Eigen::Vector3d arc_axis{0, 0, 1};
  double arc_deg = 0, lift_mm = 0;
  double lower_turn_deg = 0;
  double start_yaw_deg = 0, end_yaw_deg = 0;
  int n_a = 0, n_t = 0;
  bool lift_skipped = false;
};
CM_DESCRIBE(HeuristicTrajectory, "lift-arc-lower coil trajectory ([Matthaeus2008] Sec. 3.4.2)",
            (poses, "(n+1, 4, 4) ^I T_C^i, i = 0..n (0 = the start)"),
            (segments, column(&HeuristicTrajectory::segments, segment_name),
             "'start', 'lift', 'arc', 'lower' per pose"),
            (arc_t, "t of arc poses, -1 elsewhere"), (yaw_deg, "gamma(t) on the arc, 0 elsewhere"), (head_centre, "mm"),
            (arc_axis, "k"), (arc_deg), (lift_mm), (lift_skipped), (start_yaw_deg), (end_yaw_deg), (n_a), (n_t),
            (lower_turn_deg, "rotation between the last arc pose and the first lowering pose"))

HeuristicTrajectory heuristic_trajectory(const headsurface::HeadSurface& head, const Pose& start, const Pose& target,
                                         const Eigen::Vector3d& head_centre, const TrajectoryHeuristic& params = {});

// gamma of a coil pose on the arc: the signed angle about the coil z (= F_y) from F_x = k x (c - m)
// to the coil x (deg).
double arc_yaw_deg(const Pose& coil_pose, const Eigen::Vector3d& head_centre, const Eigen::Vector3d& arc_axis);

}  // namespace cm::planning
