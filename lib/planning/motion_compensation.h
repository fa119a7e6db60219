#pragma once
// Keeping the coil on target while the head moves ([Matthaeus2008] Sec. 3.4.4):
//   ^R T_E = ^R T_T ^T T_H ^H T_C ^C T_E                                   (Eq. 3.29)
// the online change of ^H T_C by a distance along and a rotation about the coil z axis, and one
// compensation update: the nearest in-limit solution by Eq. (3.6), refused (robot stays) when it
// changes the configuration state or any joint moves more than its per-update limit (Sec. 3.4.4.3).
// Units: mm, degrees.
#include <string>

#include "core/describe.h"
#include "core/rigid_transform.h"
#include "planning/joint_metric.h"
#include "robot/robot_model.h"

namespace cm::planning {

struct CompensationFrames {
  Pose robot_from_tracker = Pose::Identity();  // ^R T_T (robot-tracker calibration)
  Pose head_from_coil = Pose::Identity();      // ^H T_C (the target, kept constant)
  Pose coil_from_flange = Pose::Identity();    // ^C T_E = (^E T_C)^-1
};

// Eq. (3.29): the flange pose that puts the coil at head_from_coil for the tracked head ^T T_H.
Pose compensation_flange_pose(const CompensationFrames& f, const Pose& tracker_from_head);

// ^H T_C ^C T_A with A a shift by dz_mm along the coil z axis followed by a rotation about it.
Pose adjust_coil_target(const Pose& head_from_coil, double dz_mm, double rotate_z_deg);

struct CompensationStep {
  bool moved = false;
  robot::Joints q_deg;
  std::string refusal;
};
CM_DESCRIBE(CompensationStep, "one motion-compensation command ([Matthaeus2008] Sec. 3.4.4)",
            (moved, "False: refused, joints_deg = the current joints"), (joints_deg, &CompensationStep::q_deg, ""),
            (refusal, "why not moved ('' when moved)"))

// One update from current joints to the flange pose; max_step_deg per joint (Sec. 3.5 safety).
CompensationStep compensation_step(const robot::Robot& robot, const robot::Joints& current_deg, const Pose& flange_pose,
                                   const robot::Joints& max_step_deg, const robot::Joints& alpha);

}  // namespace cm::planning
