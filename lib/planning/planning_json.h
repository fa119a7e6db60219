#pragma once
// The one JSON form of each planning result, used by `corticomap plan ...` and by the Python
// to_dict(): poses as 4 rows of 4 (mm), joints as 6 numbers (deg), image coordinates unless named
// robot_*; keys carry their units (lift_mm, lower_turn_deg, head_distance_mm, ...). Without a
// comment, the keys are the fields of the struct's description (CM_DESCRIBE). The trajectory
// workflow's to_json is in plan_trajectory.h, the loop and contact simulations' in their headers.
#include <nlohmann/json.hpp>

#include "planning/coil_collision.h"
#include "planning/coil_target.h"
#include "planning/compensation_simulation.h"
#include "planning/kinematics_report.h"
#include "planning/path_planning.h"
#include "planning/target_grid.h"
#include "planning/trajectory_heuristic.h"
#include "robot/inverse_kinematics.h"

namespace cm::robot {
void to_json(nlohmann::json& j, const IkSolution& s);  // joints_deg, configuration
}

namespace cm::planning {

void to_json(nlohmann::json& j, const CoilTarget& t);
void to_json(nlohmann::json& j, const GridTarget& t);  // the target's keys + i, j, grid_point
void to_json(nlohmann::json& j, const TargetGrid& g);  // base, targets
void to_json(nlohmann::json& j, const PathCollision& c);
// head_centre, arc_axis, arc_deg, lift_mm, lift_skipped, n_a, n_t, start_yaw_deg, end_yaw_deg,
// lower_turn_deg, poses [{index, segment, pose, arc_t and yaw_deg on the arc}]
void to_json(nlohmann::json& j, const HeuristicTrajectory& t);
// value_deg, rjm_deg, coc_deg, relaxed, layer_sizes, edges_evaluated,
// poses [{index (1-based), joints_deg, configuration, pitch_deg}]
void to_json(nlohmann::json& j, const PlannedPath& p);
// robot, objective, solver, start_joints_deg and the path's keys, each pose with flange_pose, coil_pose
void to_json(nlohmann::json& j, const RobotPath& p);
void to_json(nlohmann::json& j, const ForwardReport& r);
// robot, target_pose, flange_pose, solutions; nearest and nearest_distance_deg with a start,
// unreachable when there is no solution
void to_json(nlohmann::json& j, const InverseReport& r);
void to_json(nlohmann::json& j, const CompensationStep& s);
void to_json(nlohmann::json& j, const CompensationRun& r);

}  // namespace cm::planning
