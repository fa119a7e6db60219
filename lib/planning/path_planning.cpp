#include "planning/path_planning.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "core/enum_names.h"
#include "core/input_error.h"
#include "planning/layered_path.h"
#include "planning/orientation_change.h"
#include "robot/forward_kinematics.h"
#include "robot/inverse_kinematics.h"

namespace cm::planning {

namespace {
const EnumNames<PathObjective> kObjectives = {{PathObjective::rjm, "rjm"}, {PathObjective::coc, "coc"}};
const EnumNames<PathSolver> kSolvers = {{PathSolver::optimal, "optimal"},
                                        {PathSolver::dp, "dp"},
                                        {PathSolver::graph, "graph"},
                                        {PathSolver::greedy, "greedy"}};
}  // namespace

PathObjective parse_objective(const std::string& name) { return parse_enum(kObjectives, name, "objective"); }
const char* objective_name(PathObjective o) { return enum_name(kObjectives, o); }
PathSolver parse_solver(const std::string& name) { return parse_enum(kSolvers, name, "solver"); }
const char* solver_name(PathSolver s) { return enum_name(kSolvers, s); }

LayeredPath solve_layered_path(PathSolver solver, const std::vector<int>& layer_sizes, const EdgeWeight& weight,
                               const EdgeWeight& lower_bound, bool bound_is_weight) {
  switch (solver) {
    case PathSolver::dp:
      return minmax_dp_path(layer_sizes, weight);
    case PathSolver::graph:
      return graph_algorithm_path(layer_sizes, weight);
    case PathSolver::greedy:
      return greedy_path(layer_sizes, weight);
    case PathSolver::optimal:
      break;
  }
  return minmax_path_lazy(layer_sizes, weight, lower_bound, bound_is_weight);
}

namespace {
struct Vertex {
  PathPose pose;
  WristAngles wrist;
  Eigen::Matrix3d coil_rotation;  // base frame
};

std::string pose_failure(const robot::Robot& robot, const PathRequest& req, size_t i, const Pose& flange) {
  std::ostringstream ss;
  ss << "pose " << i + 1 << " of " << req.coil_poses.size() << " cannot be reached";
  if (req.relax) ss << " at any pitch in [" << req.relaxation.min_deg << ", " << req.relaxation.max_deg << "] deg";
  std::string why = robot::unreachable_reason(robot, flange);
  if (why.empty()) why = "configuration mask: every in-limit solution has an excluded configuration";
  ss << " (" << why << ")";
  return ss.str();
}
}  // namespace

PlannedPath plan_path(const robot::Robot& robot, const PathRequest& req) {
  const size_t n = req.coil_poses.size();
  if (n == 0) throw InputError("path planning: no coil poses given");
  if (!req.head_distance_mm.empty() && req.head_distance_mm.size() != n)
    throw InputError("path planning: " + std::to_string(req.head_distance_mm.size()) + " head distances for " +
                     std::to_string(n) + " poses");
  if (req.coc_intervals < 2 || req.coc_intervals % 2)
    throw InputError(
        "path planning: the Simpson intervals of Eq. 3.12 (--intervals) must be an even number >= 2, got " +
        std::to_string(req.coc_intervals));
  for (int k = 0; k < 6; ++k)
    if (!(req.alpha[k] > 0) || !std::isfinite(req.alpha[k]))
      throw InputError("path planning: the joint weights alpha of Eq. 3.6 (--alpha) must be positive numbers");
  const PitchRelaxation& pr = req.relaxation;
  if (!(pr.step_deg > 0) || !std::isfinite(pr.step_deg))
    throw InputError("path planning: the pitch step (--pitch-step) must be > 0 degrees, got " +
                     std::to_string(pr.step_deg));
  if (!std::isfinite(pr.min_deg) || !std::isfinite(pr.max_deg) || pr.min_deg > pr.max_deg)
    throw InputError(
        "path planning: the pitch range (--pitch-min, --pitch-max) must satisfy min <= max degrees, got [" +
        std::to_string(pr.min_deg) + ", " + std::to_string(pr.max_deg) + "]");
  if (!(pr.full_range_distance_mm > 0) || !std::isfinite(pr.full_range_distance_mm))
    throw InputError("path planning: --full-range-distance must be > 0 mm");
  if (!robot::within_limits(robot, req.start_deg, 1e-6))
    throw InputError("path planning: start joints are outside the robot's joint limits");
  const Pose E_to_C_inv = rigid_inverse(req.flange_to_coil);
  const Eigen::Matrix3d R_EC = req.flange_to_coil.topLeftCorner<3, 3>();

  const CollisionChecker* checker = req.collision;
  PlannedPath out;
  out.collision_checked = checker != nullptr;
  std::vector<std::vector<Vertex>> layers(n + 1);
  {
    Vertex s;
    s.pose.q_deg = req.start_deg;
    s.pose.configuration = robot::configuration_of(robot, req.start_deg);
    s.wrist = wrist_angles_of(robot, req.start_deg);
    s.coil_rotation = robot::flange_rotation(robot, req.start_deg) * R_EC;
    layers[0].push_back(s);
  }
  for (size_t i = 0; i < n; ++i) {
    if (!req.coil_poses[i].allFinite())
      throw InputError("path planning: coil pose " + std::to_string(i + 1) + " is not finite");
    const double dist = req.head_distance_mm.empty() ? INFINITY : req.head_distance_mm[i];
    const std::vector<double> pitches = req.relax ? pitch_candidates(req.relaxation, dist) : std::vector<double>{0.0};
    std::vector<std::string> collided;  // why candidates of this pose were removed
    bool any_solution = false;
    for (double pitch : pitches) {
      const Pose coil = relax_pitch(req.coil_poses[i], pitch);
      const auto sols = robot::inverse_kinematics(robot, coil * E_to_C_inv);
      Contact coil_contact;
      if (checker && !sols.empty()) coil_contact = checker->coil_pose(checker->image_from_robot() * coil);
      for (const auto& s : sols) {
        if (!((req.configuration_mask >> s.configuration) & 1u)) continue;
        any_solution = true;
        const Contact c = coil_contact.collides ? coil_contact : checker ? checker->joints(s.q_deg, false) : Contact{};
        if (c.collides) {
          ++out.rejected_candidates;
          std::ostringstream why;
          why << "pitch " << pitch << " deg, configuration " << s.configuration << ": " << c.describe();
          collided.push_back(why.str());
          if (coil_contact.collides) break;  // the same coil pose for every solution
          continue;
        }
        Vertex v;
        v.pose = {s.q_deg, s.configuration, pitch};
        v.wrist = wrist_angles_of(robot, s.q_deg);
        v.coil_rotation = coil.topLeftCorner<3, 3>();
        layers[i + 1].push_back(v);
      }
    }
    if (layers[i + 1].empty() && any_solution) {
      std::ostringstream ss;
      ss << "no collision-free candidate for pose " << i + 1 << " of " << n << " (nothing was moved): ";
      for (size_t k = 0; k < collided.size() && k < 6; ++k) ss << (k ? "; " : "") << collided[k];
      if (collided.size() > 6) ss << "; ... (" << collided.size() << " candidates collide)";
      throw InputError(ss.str());
    }
    if (layers[i + 1].empty()) throw InputError(pose_failure(robot, req, i, req.coil_poses[i] * E_to_C_inv));
  }

  const auto& L = layers;
  const Joints alpha = req.alpha;
  const int intervals = req.coc_intervals;
  // Moves found to collide (layer, from, to): weight +inf.
  std::set<std::tuple<int, int, int>> forbidden, cleared;
  auto blocked = [&](int i, int a, int b) { return !forbidden.empty() && forbidden.count({i, a, b}) > 0; };
  EdgeWeight rjm_raw = [&](int i, int a, int b) {
    return joint_distance(L[i][a].pose.q_deg, L[i + 1][b].pose.q_deg, alpha);
  };
  EdgeWeight rjm = [&](int i, int a, int b) { return blocked(i, a, b) ? INFINITY : rjm_raw(i, a, b); };
  EdgeWeight coc_bound = [&](int i, int a, int b) {
    return orientation_change_lower_bound_deg(L[i][a].coil_rotation, L[i + 1][b].coil_rotation);
  };
  // S by quadrature, never below the closed-form lower bound it must respect (guards the lazy
  // solver against quadrature error on near-geodesic moves).
  EdgeWeight coc_raw = [&](int i, int a, int b) {
    return std::max(orientation_change_deg(L[i][a].wrist, L[i + 1][b].wrist, R_EC, intervals), coc_bound(i, a, b));
  };
  EdgeWeight coc = [&](int i, int a, int b) { return blocked(i, a, b) ? INFINITY : coc_raw(i, a, b); };
  const EdgeWeight& w = req.objective == PathObjective::rjm ? rjm : coc;
  const EdgeWeight& lb = req.objective == PathObjective::rjm ? rjm : coc_bound;

  std::vector<int> sizes;
  sizes.reserve(layers.size());
  for (const auto& l : layers) sizes.push_back(static_cast<int>(l.size()));
  LayeredPath p;
  Contact last_contact;
  int last_layer = -1;
  for (;;) {
    ++out.searches;
    p = solve_layered_path(req.solver, sizes, w, lb, req.objective == PathObjective::rjm);
    out.edges_evaluated += p.edges_evaluated;
    if (!std::isfinite(p.value)) {
      std::ostringstream ss;
      ss << "no collision-free path (nothing was moved): every remaining way through the candidates collides; "
            "last found: the move from pose "
         << last_layer << " to pose " << last_layer + 1 << ": " << last_contact.describe() << " (" << out.rejected_moves
         << " moves and " << out.rejected_candidates << " candidates rejected)";
      throw InputError(ss.str());
    }
    if (!checker) break;
    bool clear = true;
    for (size_t i = 0; i < n; ++i) {
      const auto key = std::make_tuple(static_cast<int>(i), p.vertex[i], p.vertex[i + 1]);
      if (cleared.count(key)) continue;
      int count = 0;
      const Contact c = checker->motion(L[i][p.vertex[i]].pose.q_deg, L[i + 1][p.vertex[i + 1]].pose.q_deg, &count);
      ++out.moves_checked;
      out.motion_samples += count;
      if (c.collides) {
        forbidden.insert(key);
        ++out.rejected_moves;
        last_contact = c;
        last_layer = static_cast<int>(i);
        clear = false;
      } else {
        cleared.insert(key);
      }
    }
    if (clear) break;
  }
  out.layer_sizes = sizes;
  out.value = p.value;
  out.relaxed = req.relax;
  for (size_t i = 1; i <= n; ++i) out.poses.push_back(layers[i][p.vertex[i]].pose);
  out.rjm_deg = path_value(p.vertex, rjm_raw);
  out.coc_deg = path_value(p.vertex, coc_raw);
  return out;
}

PlannedPath plan_path_two_step(const robot::Robot& robot, PathRequest req, double max_value_deg) {
  std::string first_failure;
  req.relax = false;
  try {
    PlannedPath p = plan_path(robot, req);
    if (p.value <= max_value_deg) return p;
    std::ostringstream ss;
    ss << "tangential path value " << p.value << " deg exceeds " << max_value_deg << " deg";
    first_failure = ss.str();
  } catch (const InputError& e) {
    first_failure = e.what();
  }
  req.relax = true;
  PlannedPath p;
  try {
    p = plan_path(robot, req);
  } catch (const InputError& e) {
    throw InputError("infeasible trajectory (nothing was moved): tangential: " + first_failure +
                     "; relaxed: " + e.what());
  }
  if (p.value > max_value_deg) {
    std::ostringstream ss;
    ss << "infeasible trajectory: " << first_failure << "; relaxed path value " << p.value << " deg still exceeds "
       << max_value_deg << " deg (nothing was moved)";
    throw InputError(ss.str());
  }
  return p;
}

RobotPath plan_robot_path(const robot::Robot& robot, const PathRequest& request, std::optional<double> two_step_deg) {
  RobotPath r;
  r.robot = robot.name, r.objective = request.objective, r.solver = request.solver,
  r.start_joints_deg = request.start_deg;
  r.path = two_step_deg ? plan_path_two_step(robot, request, *two_step_deg) : plan_path(robot, request);
  for (const PathPose& p : r.path.poses) {
    r.flange_poses.push_back(robot::forward_kinematics(robot, p.q_deg));
    r.coil_poses.push_back(r.flange_poses.back() * request.flange_to_coil);
  }
  return r;
}

}  // namespace cm::planning
