// corticomap.planning: joint-solution choice along trajectories ([Matthaeus2008] Sec. 3.4.3), motion
// compensation (Sec. 3.4.4) and speed-monitor stop distances (Sec. 3.5.2). Degrees and mm.
#include <variant>

#include "convert.h"
#include "core/validate.h"
#include "planning/arc_trajectory.h"
#include "planning/layered_path.h"
#include "planning/orientation_change.h"
#include "planning/planning_json.h"
#include "bench/plan_benchmark.h"
#include "planning/pose_average.h"
#include "planning/stop_distance.h"

namespace cm::py_bindings {
namespace {
using namespace cm::planning;
using robot::Joints;
using robot::Robot;
using OptJoints = std::optional<Joints>;

PathRequest make_request(const Joints& start, const std::vector<Pose>& coil_poses, const std::optional<Pose>& tool,
                         const std::string& objective, const std::string& solver, bool relax, PitchRelaxation relaxation,
                         const std::optional<std::vector<double>>& head_distance,
                         const std::optional<std::vector<int>>& configurations, const OptJoints& alpha, int intervals) {
  PathRequest r;
  r.start_deg = start, r.coil_poses = coil_poses, r.flange_to_coil = tool.value_or(Pose::Identity());
  r.objective = parse_objective(objective), r.solver = parse_solver(solver);
  r.relax = relax, r.relaxation = relaxation, r.head_distance_mm = head_distance.value_or(std::vector<double>{});
  if (configurations) r.configuration_mask = 0;
  for (int c : configurations.value_or(std::vector<int>{})) {
    if (c < 0 || c > 7) throw py::value_error("configurations must be indices 0..7");
    r.configuration_mask |= 1u << c;
  }
  r.alpha = alpha.value_or(Joints::Ones()), r.coc_intervals = intervals;
  return r;
}

auto planner(std::optional<std::string> fixed_solver) {
  return [fixed_solver](const Robot& robot, const Joints& start, const std::vector<Pose>& poses,
                        const std::optional<Pose>& tool, const std::string& objective, const std::string& solver,
                        bool relax, double pmin, double pmax, double pstep, double full,
                        const std::optional<std::vector<double>>& dist, const std::optional<std::vector<int>>& cfg,
                        const OptJoints& alpha, int intervals) {
    const PathRequest r = make_request(start, poses, tool, objective, fixed_solver.value_or(solver), relax,
                                       {pmin, pmax, pstep, full}, dist, cfg, alpha, intervals);
    py::gil_scoped_release release;
    return plan_robot_path(robot, r);
  };
}

const PathRequest kRequest;
#define CM_PATH_HEAD py::arg("robot"), py::arg("start"), py::arg("coil_poses")
#define CM_PATH_ARGS                                                                                             \
  CM_PATH_HEAD, py::arg("tool") = py::none(), py::arg("objective") = objective_name(kRequest.objective),    \
      py::arg("solver") = solver_name(kRequest.solver), py::arg("relax") = kRequest.relax,                 \
      py::arg("pitch_min") = kRequest.relaxation.min_deg, py::arg("pitch_max") = kRequest.relaxation.max_deg,    \
      py::arg("pitch_step") = kRequest.relaxation.step_deg,                                                      \
      py::arg("full_range_distance") = kRequest.relaxation.full_range_distance_mm,                               \
      py::arg("head_distance") = py::none(), py::arg("configurations") = py::none(), py::arg("alpha") = py::none(), \
      py::arg("intervals") = kRequest.coc_intervals
}  // namespace

void bind_planning(py::module_& m) {
  auto p = m.def_submodule("planning", "trajectory optimisation, motion compensation, speed monitors");
  using PP = PlannedPath;
  auto per_pose = [](auto f) { return [f](const PP& x) { return column(x.poses, f); }; };
  fields(result_class<PP>(p, "PlannedPath",
                          "joint solutions along coil poses (Sec. 3.4.3): joints_deg (n, 6), configurations and "
                          "pitch_deg (Eq. 3.26) per pose (the start excluded), value (the objective, deg), rjm_deg, "
                          "coc_deg, layer_sizes (layer 0 = start), edges_evaluated, relaxed"),
         "value", &PP::value, "rjm_deg", &PP::rjm_deg, "coc_deg", &PP::coc_deg, "layer_sizes", &PP::layer_sizes,
         "edges_evaluated", &PP::edges_evaluated, "relaxed", &PP::relaxed)
      .def_property_readonly("joints_deg", per_pose([](const PathPose& v) { return v.q_deg; }))
      .def_property_readonly("configurations", per_pose([](const PathPose& v) { return v.configuration; }))
      .def_property_readonly("pitch_deg", per_pose([](const PathPose& v) { return v.pitch_deg; }));
  fields(result_class<RobotPath>(p, "RobotPath",
                                 "CLI `plan path`: robot, objective, solver, start_joints_deg, the path and per pose "
                                 "flange_poses ^R T_E and coil_poses ^R T_C (n, 4, 4)"),
         "robot", &RobotPath::robot, "start_joints_deg", &RobotPath::start_joints_deg, "path", &RobotPath::path,
         "flange_poses", &RobotPath::flange_poses, "coil_poses", &RobotPath::coil_poses)
      .def_property_readonly("objective", [](const RobotPath& x) { return objective_name(x.objective); })
      .def_property_readonly("solver", [](const RobotPath& x) { return solver_name(x.solver); });
  using CS = CompensationStep;
  fields(result_class<CS>(p, "CompensationStep",
                          "one motion-compensation command (Sec. 3.4.4): moved (False: refused, joints_deg = the "
                          "current joints), joints_deg, refusal (why not moved)"),
         "moved", &CS::moved, "joints_deg", &CS::q_deg, "refusal", &CS::refusal);
  using CR = CompensationRun;
  fields(result_class<CR>(p, "CompensationRun",
                          "closed-loop motion compensation on a simulated head motion: final coil error vs the target "
                          "(mm, deg), updates, moved, refused, configuration_changed, max_joint_step_deg, "
                          "final_joints_deg, the head motion (head_shift_mm, head_rotation_deg)"),
         "final_error_mm", &CR::final_error_mm, "final_error_deg", &CR::final_error_deg, "updates", &CR::updates,
         "moved", &CR::moved, "refused", &CR::refused, "configuration_changed", &CR::configuration_changed,
         "max_joint_step_deg", &CR::max_joint_step_deg, "final_joints_deg", &CR::final_q_deg, "head_shift_mm",
         &CR::head_shift_mm, "head_rotation_deg", &CR::head_rotation_deg);
  using FR = ForwardReport;
  fields(result_class<FR>(p, "ForwardReport",
                          "CLI `plan fk`: joints_deg, within_limits, configuration, flange_pose ^R T_E, coil_pose ^R T_C"),
         "robot", &FR::robot, "joints_deg", &FR::joints_deg, "within_limits", &FR::within_limits, "configuration",
         &FR::configuration, "flange_pose", &FR::flange_pose, "coil_pose", &FR::coil_pose);
  using IR = InverseReport;
  fields(result_class<IR>(p, "InverseReport",
                          "CLI `plan ik`: target_pose, flange_pose, solutions (joints_deg, configuration), nearest "
                          "(-1 without a start) and nearest_distance_deg, unreachable ('' when reachable)"),
         "robot", &IR::robot, "target_pose", &IR::target_pose, "flange_pose", &IR::flange_pose, "nearest", &IR::nearest,
         "nearest_distance_deg", &IR::nearest_distance_deg, "unreachable", &IR::unreachable)
      .def_property_readonly("solutions", [](const IR& r) { return nlohmann::json(r.solutions); });
  p.def("fk", [](const Robot& r, const Joints& q, const std::optional<Pose>& tool) {
        return forward_report(r, q, tool.value_or(Pose::Identity()));
      },
      py::arg("robot"), py::arg("q"), py::arg("tool") = py::none(), "Forward kinematics with the coil (CLI `plan fk`).");
  p.def("ik", [](const Robot& r, const Pose& T, const std::optional<Pose>& tool, const OptJoints& start, const OptJoints& alpha) {
        return inverse_report(r, T, tool.value_or(Pose::Identity()), start, alpha.value_or(Joints::Ones()));
      },
      py::arg("robot"), py::arg("T"), py::arg("tool") = py::none(), py::arg("start") = py::none(),
      py::arg("alpha") = py::none(), "All joint solutions for the coil pose T, the nearest to start (CLI `plan ik`).");
  p.def("joint_distance", [](const Joints& a, const Joints& b, const OptJoints& alpha) {
        return joint_distance(a, b, alpha.value_or(Joints::Ones()));
      },
      py::arg("a"), py::arg("b"), py::arg("alpha") = py::none(), "Eq. (3.6), degrees.");
  p.def("nearest_solution", [](const Joints& start, const std::vector<Joints>& candidates, const OptJoints& alpha) {
        return nearest_solution(start, candidates, alpha.value_or(Joints::Ones()));
      },
      py::arg("start"), py::arg("candidates"), py::arg("alpha") = py::none(),
      "Sec. 3.2.3: index of the candidate (k, 6) (e.g. Robot.inverse(T)) nearest to start by Eq. (3.6); -1 if none.");
  p.def("orientation_change", [](const Robot& r, const Joints& a, const Joints& b, const std::optional<Pose>& tool, int intervals) {
        return orientation_change_deg(r, tool.value_or(Pose::Identity()).topLeftCorner<3, 3>(), a, b, intervals);
      },
      py::arg("robot"), py::arg("a"), py::arg("b"), py::arg("tool") = py::none(), py::arg("intervals") = kRequest.coc_intervals,
      "S of Eq. (3.17) for the joint-interpolated move a -> b, degrees.");
  p.def("optimal_path", planner(std::nullopt), CM_PATH_ARGS,
        "Joint solutions along coil poses (n, 4, 4) ^R T_C minimising coc (Eq. 3.18) or rjm (Eq. 3.10): a RobotPath "
        "(the CLI's `plan path`).");
  p.def("greedy_path", planner("greedy"), CM_PATH_ARGS,
        "Eqs. (3.19)/(3.20): always the cheapest next edge (same arguments as optimal_path; solver is ignored).");
  p.def("two_step_path",
        [](const Robot& robot, const Joints& start, const std::vector<Pose>& poses, double max_value_deg,
           const std::optional<Pose>& tool, const std::string& objective, const std::optional<std::vector<double>>& dist,
           const std::optional<std::vector<int>>& cfg) {
          const PathRequest r = make_request(start, poses, tool, objective, solver_name(kRequest.solver), false,
                                             kRequest.relaxation, dist, cfg, std::nullopt, kRequest.coc_intervals);
          return plan_robot_path(robot, r, max_value_deg);
        },
        CM_PATH_HEAD, py::arg("max_value_deg"), py::arg("tool") = py::none(),
        py::arg("objective") = objective_name(kRequest.objective), py::arg("head_distance") = py::none(),
        py::arg("configurations") = py::none(),
        "Sec. 3.4.3.6: tangential first, relaxed by pitch only if infeasible or above max_value_deg.");
  p.def("layered_minmax_path",
        [](const std::vector<Eigen::MatrixXd>& weights, const std::string& solver) {
          std::vector<int> sizes = {1};
          for (size_t i = 0; i < weights.size(); ++i) {
            const std::string name = "weights[" + std::to_string(i) + "]";
            require_finite(weights[i], name);
            if (weights[i].rows() != sizes.back()) throw py::value_error(name + " must have shape (K_i, K_{i+1}), K_0 = 1");
            sizes.push_back(int(weights[i].cols()));
          }
          const EdgeWeight w = [&](int i, int a, int b) { return weights[size_t(i)](a, b); };
          const PathSolver s = parse_solver(solver);
          const LayeredPath r = s == PathSolver::graph ? graph_algorithm_path(sizes, w)
                                : s == PathSolver::dp  ? minmax_dp_path(sizes, w)
                                : s == PathSolver::greedy ? greedy_path(sizes, w)
                                                          : minmax_path_lazy(sizes, w, w);
          return std::make_pair(r.value, r.vertex);
        },
        py::arg("weights"), py::arg("solver") = solver_name(kRequest.solver),
        "Min-max path through explicit layer-to-layer weight matrices; (value, vertex per layer).");
  p.def("thesis_like_example",
        [](const Robot& viper) {
          const PathRequest r = thesis_like_request(viper);
          using Value = std::variant<Joints, std::vector<Pose>, Pose, std::vector<double>, std::vector<int>>;
          return std::map<std::string, Value>{{"start", r.start_deg},
                                              {"coil_poses", r.coil_poses},
                                              {"tool", r.flange_to_coil},
                                              {"head_distance", r.head_distance_mm},
                                              {"configurations", std::vector<int>{0, 4}}};
        },
        py::arg("viper"),
        "The left-to-right temporal example (Sec. 3.4.3.5) on the Viper s850, as keyword arguments of optimal_path.");
  // motion compensation
  p.def("compensation_flange_pose",
        [](const Pose& RT, const Pose& TH, const Pose& HC, const Pose& CE) {
          return compensation_flange_pose({RT, HC, CE}, TH);
        },
        py::arg("robot_from_tracker"), py::arg("tracker_from_head"), py::arg("head_from_coil"), py::arg("coil_from_flange"),
        "Eq. (3.29): ^R T_E = ^R T_T ^T T_H ^H T_C ^C T_E.");
  p.def("adjust_coil_target", &adjust_coil_target, py::arg("head_from_coil"), py::arg("dz_mm") = 0.0,
        py::arg("rotate_z_deg") = 0.0);
  p.def("compensation_step",
        [](const Robot& r, const Joints& q, const Pose& flange_pose, const Joints& max_step, const OptJoints& alpha) {
          return compensation_step(r, q, flange_pose, max_step, alpha.value_or(Joints::Ones()));
        },
        py::arg("robot"), py::arg("q"), py::arg("flange_pose"), py::arg("max_step_deg"), py::arg("alpha") = py::none());
  p.def("average_rotation", [](const std::vector<Eigen::Matrix3d>& R) { return Eigen::Matrix3d(average_rotation(R)); },
        py::arg("rotations"), "Markley et al. 2007 (k, 3, 3): eigenvector of sum q q^T.");
  p.def("average_pose",
        [](const std::vector<Pose>& poses) { return Pose(average_pose(poses, "poses")); },
        py::arg("poses"), "Mean translation and Markley rotation average of (k, 4, 4) poses.");
  p.def("simulate_compensation",
        [](const Robot& viper, double rate_hz, double jitter_mm, double jitter_deg, size_t window, double duration_s,
           double max_step_deg, unsigned seed) {
          const auto sc = example_compensation_scenario(viper);
          SimulatedTracker tracker(rate_hz, jitter_mm, jitter_deg, seed);
          return simulate_compensation(viper, sc.frames, sc.start_deg, sc.head, tracker, std::max<size_t>(1, window),
                                       duration_s, Joints::Constant(max_step_deg), Joints::Ones());
        },
        py::arg("viper"), py::arg("rate_hz") = 60.0, py::arg("jitter_mm") = 0.1, py::arg("jitter_deg") = 0.1,
        py::arg("window") = 5, py::arg("duration_s") = 3.0, py::arg("max_step_deg") = 5.0, py::arg("seed") = 1,
        "Closed-loop motion compensation on the example head motion (10 mm, 5 deg), ideal robot.");
  // speed monitors
  p.def("simple_stop_distance", &simple_stop_distance_mm, py::arg("f_hz"), py::arg("s_j_mm"), py::arg("v_crit"), py::arg("v_max"), "Eq. (3.32), mm.");
  p.def("required_accuracy", &required_accuracy_mm, py::arg("d_max_mm"), py::arg("v_crit"), py::arg("v_max"), "Eq. (3.30), mm.");
  p.def("required_frequency", &required_frequency_hz, py::arg("d_max_mm"), py::arg("v_max"), "Eq. (3.31), Hz.");
  p.def("moving_average_length", &moving_average_length, py::arg("f_hz"), py::arg("sigma_mm"), py::arg("v_crit"));
  p.def("moving_average_stop_distance", &moving_average_stop_distance_mm, py::arg("n"), py::arg("f_hz"), py::arg("v_crit"), py::arg("v_max"), "Eq. (3.34), mm.");
  p.def("bench_plan", [](int repeats, bool include_eager) { return bench::to_json(bench::run_plan_benchmark(repeats, include_eager)); },
        py::arg("repeats") = 5, py::arg("include_eager") = true, py::call_guard<py::gil_scoped_release>(),
        "Timings of bench/plan_benchmark.h (ms).");
}

}  // namespace cm::py_bindings
