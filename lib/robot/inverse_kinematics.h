#pragma once
// Analytic inverse kinematics of an OPW arm (Brandstoetter, Angerer, Hofbaur 2014): the wrist centre
// C = p - c4 * R e_z gives theta1 (2 branches), theta2/theta3 by the law of cosines in the arm
// plane (2 elbow branches each), and the wrist R_ce = R_0c^T R gives theta4..6 as Z-Y-Z angles
// (2 hand branches): up to 8 solutions ([Matthaeus2008] Sec. 3.2.3: arm x elbow x hand).
// In: ^R T_E, the flange pose in the base frame (mm). Out: controller joints in degrees.
#include <string>
#include <vector>

#include "core/rigid_transform.h"
#include "robot/robot_model.h"

namespace cm::robot {

struct IkSolution {
  Joints q_deg;
  int configuration = 0;  // bits as in configuration_of(): 1 arm back, 2 elbow down, 4 hand flip
};

// All geometric solutions without regard to joint limits, joint values in (-180, 180] model degrees
// mapped to controller values; empty when the wrist centre is out of reach. At the wrist singularity
// (theta5 = 0) theta4 is set to 0 and theta6 takes the whole rotation.
std::vector<IkSolution> inverse_kinematics_unlimited(const Robot& robot, const Pose& flange_pose);

// Every solution within the joint limits. For a joint whose range exceeds 360 deg, each in-range
// value q + k * 360 deg is a separate solution ([Matthaeus2008] Sec. 3.2.3), so more than 8 can come back.
std::vector<IkSolution> inverse_kinematics(const Robot& robot, const Pose& flange_pose);

// Why no solution within limits exists: "" when one does; otherwise "workspace: ..." (no geometric
// solution, with the wrist-centre distance and reach) or "joint limit: ..." naming, for each
// geometric configuration, the first joint outside its limits.
std::string unreachable_reason(const Robot& robot, const Pose& flange_pose);

}  // namespace cm::robot
