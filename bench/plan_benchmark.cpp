#include "bench/plan_benchmark.h"

#include <algorithm>
#include <chrono>
#include <random>

#include "core/json_members.h"
#include "planning/arc_trajectory.h"
#include "planning/compensation_simulation.h"
#include "robot/forward_kinematics.h"
#include "robot/inverse_kinematics.h"

namespace cm::bench {

using namespace planning;

namespace {
template <class F>
double median_ms(int repeats, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
}  // namespace

PlanBenchmark run_plan_benchmark(int repeats, bool include_eager) {
  const robot::Robot viper = robot::Robot::load("adept-viper-s850");
  PlanBenchmark b;
  PathRequest req = thesis_like_request(viper);
  ArcTrajectory arc;
  arc.poses = b.n;
  req.coil_poses = arc_coil_poses(arc);
  req.head_distance_mm.clear();  // the full pitch range at every pose: A = 10 everywhere
  req.relax = true;
  req.configuration_mask = 0xFF;  // M = 8
  req.objective = PathObjective::coc;
  req.solver = PathSolver::optimal;
  PlannedPath p;
  b.coc_optimal_path_ms = median_ms(repeats, [&] { p = plan_path(viper, req); });
  b.coc_value_deg = p.value;
  b.coc_edges_evaluated = p.edges_evaluated;
  double sum = 0;
  for (size_t i = 1; i < p.layer_sizes.size(); ++i) {
    sum += p.layer_sizes[i];
    b.edges += static_cast<long>(p.layer_sizes[i - 1]) * p.layer_sizes[i];
  }
  b.mean_layer_size = sum / (p.layer_sizes.size() - 1);
  req.objective = PathObjective::rjm;
  b.rjm_optimal_path_ms = median_ms(repeats, [&] { p = plan_path(viper, req); });
  b.rjm_value_deg = p.value;
  req.solver = PathSolver::greedy;
  b.greedy_path_ms = median_ms(repeats, [&] { p = plan_path(viper, req); });
  b.greedy_rjm_value_deg = p.value;
  if (include_eager) {
    req.objective = PathObjective::coc;
    req.solver = PathSolver::dp;
    b.coc_dp_eager_ms = median_ms(1, [&] { p = plan_path(viper, req); });
    req.solver = PathSolver::graph;
    b.coc_graph_algorithm_ms = median_ms(1, [&] { p = plan_path(viper, req); });
  }
  // IK throughput on random reachable poses (all solutions within limits per call)
  std::mt19937_64 rng(1);
  std::vector<Pose> poses;
  for (int i = 0; i < 20000; ++i) {
    robot::Joints q;
    for (int j = 0; j < 6; ++j)
      q[j] = std::uniform_real_distribution<double>(viper.lower_deg[j], viper.upper_deg[j])(rng);
    poses.push_back(robot::forward_kinematics(viper, q));
  }
  size_t count = 0;
  const double ms = median_ms(3, [&] {
    for (const auto& T : poses) count += robot::inverse_kinematics(viper, T).size();
  });
  b.ik_solves_per_s = poses.size() / (ms / 1000.0);
  (void)count;
  // motion compensation loop (Sec. 3.4.4.3): 3 s of a 60 Hz tracker, window 5
  const auto sc = example_compensation_scenario(viper);
  int updates = 0;
  const double cms = median_ms(repeats, [&] {
    SimulatedTracker tracker(60, 0.1, 0.1, 1);
    updates = simulate_compensation(viper, sc.frames, sc.start_deg, sc.head, tracker, 5, 3.0,
                                    robot::Joints::Constant(5), robot::Joints::Ones())
                  .updates;
  });
  b.compensation_updates_per_s = updates / (cms / 1000.0);
  return b;
}

nlohmann::json to_json(const PlanBenchmark& b) {
  nlohmann::json j = {{"thesis_coc_ms", 950}, {"thesis_rjm_ms", 280}};
  describe_json(j, b);
  return j;
}

}  // namespace cm::bench
