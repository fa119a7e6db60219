#pragma once
// The joint-space metric of [Matthaeus2008] Eq. (3.6), d(J1, J2) = max_i alpha_i |j1_i - j2_i| (degrees), and
// the configuration choice of Sec. 3.2.3: among the solutions for a target pose take the one
// nearest to the start joints. Solutions of joints with range > 360 deg come from the inverse
// kinematics once per in-range representative q + k * 360 deg, so the minimum here is the k * 360 rule.
#include <vector>

#include "robot/robot_model.h"

namespace cm::planning {

using robot::Joints;

// [Matthaeus2008]'s weights (alpha_1 = 4 punishes base rotation, the others 1).
Joints thesis_joint_weights();

// Eq. (3.6), degrees.
double joint_distance(const Joints& a, const Joints& b, const Joints& alpha);

// Index of the candidate with the smallest joint_distance to start; -1 when candidates is empty.
int nearest_solution(const Joints& start, const std::vector<Joints>& candidates, const Joints& alpha);

}  // namespace cm::planning
