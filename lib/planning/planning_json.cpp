#include "planning/planning_json.h"

#include <cmath>

#include "core/json_members.h"

namespace cm::robot {
void to_json(nlohmann::json& j, const IkSolution& s) {
  j = {{"joints_deg", s.q_deg}, {"configuration", s.configuration}};
}
}  // namespace cm::robot

namespace cm::planning {

void to_json(nlohmann::json& j, const CoilTarget& t) { describe_json(j, t); }

void to_json(nlohmann::json& j, const GridTarget& t) {
  j = t.target;
  j["i"] = t.i, j["j"] = t.j, j["grid_point"] = t.grid_point;
}

void to_json(nlohmann::json& j, const TargetGrid& g) { j = {{"base", g.base}, {"targets", g.targets}}; }

void to_json(nlohmann::json& j, const PathCollision& c) { describe_json(j, c); }

void to_json(nlohmann::json& j, const HeuristicTrajectory& t) {
  CM_JSON_MEMBERS(j, t, head_centre, arc_axis, arc_deg, lift_mm, lift_skipped, n_a, n_t, start_yaw_deg, end_yaw_deg,
                  lower_turn_deg);
  j["poses"] = nlohmann::json::array();
  for (size_t i = 0; i < t.poses.size(); ++i) {
    nlohmann::json p = {{"index", i}, {"segment", segment_name(t.segments[i])}, {"pose", t.poses[i]}};
    if (t.arc_t[i] >= 0) p["arc_t"] = t.arc_t[i], p["yaw_deg"] = t.yaw_deg[i];
    j["poses"].push_back(p);
  }
}

void to_json(nlohmann::json& j, const PlannedPath& p) {
  CM_JSON_MEMBERS(j, p, rjm_deg, coc_deg, relaxed, layer_sizes, edges_evaluated);
  j["value_deg"] = p.value, j["poses"] = nlohmann::json::array();
  for (size_t i = 0; i < p.poses.size(); ++i)
    j["poses"].push_back({{"index", i + 1},
                          {"joints_deg", p.poses[i].q_deg},
                          {"configuration", p.poses[i].configuration},
                          {"pitch_deg", p.poses[i].pitch_deg}});
}

void to_json(nlohmann::json& j, const RobotPath& p) {
  j = p.path;
  j["robot"] = p.robot, j["objective"] = objective_name(p.objective), j["solver"] = solver_name(p.solver);
  j["start_joints_deg"] = p.start_joints_deg;
  for (size_t i = 0; i < p.flange_poses.size(); ++i)
    j["poses"][i]["flange_pose"] = p.flange_poses[i], j["poses"][i]["coil_pose"] = p.coil_poses[i];
}

void to_json(nlohmann::json& j, const ForwardReport& r) { describe_json(j, r); }

void to_json(nlohmann::json& j, const InverseReport& r) {
  j = {{"robot", r.robot}, {"target_pose", r.target_pose}, {"flange_pose", r.flange_pose}, {"solutions", r.solutions}};
  if (r.nearest >= 0) j["nearest"] = r.nearest, j["nearest_distance_deg"] = r.nearest_distance_deg;
  if (r.solutions.empty()) j["unreachable"] = r.unreachable;
}

void to_json(nlohmann::json& j, const CompensationStep& s) { describe_json(j, s); }

void to_json(nlohmann::json& j, const CompensationRun& r) { describe_json(j, r); }

}  // namespace cm::planning
