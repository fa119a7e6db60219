#pragma once
// Choosing joint solutions along a trajectory ([Matthaeus2008] Sec. 3.4.3): every coil pose ^R T_C^i (optionally
// relaxed by pitch, Eq. 3.26) becomes a layer of joint solutions (all in-limit IK solutions of the
// flange pose ^R T_C^i Rot_x(alpha) (^E T_C)^-1, [Matthaeus2008] Rot_y about the axis across the handle, see
// pitch_relaxation.h; configurations filtered by a mask); the start joints
// form layer 0; a min-max path minimises rjm (Eq. 3.10, edge = Eq. 3.6) or coc (Eq. 3.18, edge = S of
// Eq. 3.17, in degrees). Infeasible poses throw cm::InputError naming the pose index and the reason.
// Collision safety (issue 12): with request.collision set, every candidate vertex (each pitch, each IK
// solution) whose coil casing/handle or robot links touch the head is removed from its layer, and the
// joint-interpolated move of every edge on the chosen path is checked (CollisionChecker::motion);
// a colliding edge gets weight +inf and the search is repeated (lazy collision checking) until the
// path's every move is clear. The result is optimal among the paths whose vertices and moves are all
// collision-free. When none exists the InputError names the pose and the colliding part.
#include <optional>
#include <string>
#include <vector>

#include "core/describe.h"
#include "core/rigid_transform.h"
#include "planning/collision_check.h"
#include "planning/joint_metric.h"
#include "planning/layered_path.h"
#include "planning/pitch_relaxation.h"
#include "robot/robot_model.h"

namespace cm::planning {

enum class PathObjective { rjm, coc };
enum class PathSolver { optimal, dp, graph, greedy };  // optimal = lazy DP (exact, fastest)
// "rjm", "coc" and "optimal", "dp", "graph", "greedy"; parse throws InputError listing the choices.
PathObjective parse_objective(const std::string& name);
const char* objective_name(PathObjective o);
PathSolver parse_solver(const std::string& name);
const char* solver_name(PathSolver s);

// The min-max path of layered_path.h by `solver` (optimal: minmax_path_lazy with lower_bound).
LayeredPath solve_layered_path(PathSolver solver, const std::vector<int>& layer_sizes, const EdgeWeight& weight,
                               const EdgeWeight& lower_bound, bool bound_is_weight = false);

struct PathRequest {
  Joints start_deg = Joints::Zero();
  std::vector<Pose> coil_poses;            // ^R T_C^i, i = 1..n, mm
  Pose flange_to_coil = Pose::Identity();  // ^E T_C
  PathObjective objective = PathObjective::coc;
  PathSolver solver = PathSolver::optimal;
  Joints alpha = Joints::Ones();       // weights of Eq. (3.6)
  int coc_intervals = 8;               // Simpson intervals for Eq. (3.12)
  unsigned configuration_mask = 0xFF;  // bit c set: configuration c allowed (IkSolution)
  bool relax = false;                  // Eq. (3.26)
  PitchRelaxation relaxation;
  std::vector<double> head_distance_mm;         // per pose (empty: full range everywhere)
  const CollisionChecker* collision = nullptr;  // robot frame = the checker's robot frame; null: unchecked
};

struct PathPose {
  Joints q_deg;
  int configuration = 0;
  double pitch_deg = 0;
};

struct PlannedPath {
  std::vector<PathPose> poses;  // one per coil pose (start excluded)
  double value = 0;
  double rjm_deg = 0, coc_deg = 0;
  std::vector<int> layer_sizes;
  long edges_evaluated = 0;
  bool relaxed = false;
  bool collision_checked = false;
  int rejected_candidates = 0;  // vertices removed because the coil or a link touches the head
  int rejected_moves = 0;       // edges whose joint-interpolated move touches the head
  int moves_checked = 0;        // edges whose move was sampled
  long motion_samples = 0;      // FK samples over all checked moves
  int searches = 0;             // solver runs (1 + one per round that found colliding moves)
};
CM_DESCRIBE(PlannedPath, "joint solutions along coil poses ([Matthaeus2008] Sec. 3.4.3), the start excluded",
            (value, "the objective's value (deg)"), (rjm_deg, "Eq. 3.10 of the chosen path"),
            (coc_deg, "Eq. 3.18 of the chosen path"), (layer_sizes, "vertices per layer, layer 0 = start"),
            (edges_evaluated), (relaxed, "pitch relaxation (Eq. 3.26) used"),
            (joints_deg, column(&PlannedPath::poses, &PathPose::q_deg), "(n, 6)"),
            (configurations, column(&PlannedPath::poses, &PathPose::configuration), "per pose"),
            (pitch_deg, column(&PlannedPath::poses, &PathPose::pitch_deg), "Eq. 3.26, per pose"))

PlannedPath plan_path(const robot::Robot& robot, const PathRequest& request);

// [Matthaeus2008] Sec. 3.4.3.6: plan the tangential trajectory first and relax only when a pose is
// unreachable or the value exceeds max_value_deg. Throws InputError when both fail, naming why.
PlannedPath plan_path_two_step(const robot::Robot& robot, PathRequest request, double max_value_deg);

struct RobotPath {
  std::string robot;
  PathObjective objective = PathObjective::coc;
  PathSolver solver = PathSolver::optimal;
  Joints start_joints_deg = Joints::Zero();
  PlannedPath path;
  std::vector<Pose> flange_poses, coil_poses;
};
CM_DESCRIBE(RobotPath, "a planned path with its context (CLI `plan path`)", (robot),
            (
                objective, [](const RobotPath& x) { return objective_name(x.objective); }, "'coc' or 'rjm'"),
            (
                solver, [](const RobotPath& x) { return solver_name(x.solver); }, ""),
            (start_joints_deg), (path, "the PlannedPath"), (flange_poses, "(n, 4, 4) ^R T_E by FK, per path pose"),
            (coil_poses, "(n, 4, 4) ^R T_E ^E T_C, per path pose"))

// plan_path (or plan_path_two_step when two_step_deg is given) with the context above.
RobotPath plan_robot_path(const robot::Robot& robot, const PathRequest& request,
                          std::optional<double> two_step_deg = std::nullopt);

}  // namespace cm::planning
