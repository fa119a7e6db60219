#pragma once
// Timings of path optimisation for `corticomap bench plan` and `python -m corticomap.bench plan`:
// the thesis' case A = 10 pitch steps, M = 8 configuration modes, n = 25 interpolation poses
// (Sec. 3.4.3.6: ~950 ms for coc and ~280 ms for rjm including initialisation) on an arc around a
// head in front of the Viper s850. Every time includes building the layers (inverse kinematics of
// all n * A poses) and the edge evaluations. Wall-clock milliseconds, median of `repeats` runs.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cm::bench {

struct PlanBenchmark {
  int n = 25, A = 10, M = 8;
  double mean_layer_size = 0;  // vertices per layer (A times the in-limit solutions incl. k*360)
  long edges = 0;              // edges of the full graph
  double coc_optimal_path_ms = 0, rjm_optimal_path_ms = 0, greedy_path_ms = 0;
  double coc_dp_eager_ms = 0, coc_graph_algorithm_ms = 0;  // the same optimum, every edge evaluated
  long coc_edges_evaluated = 0;                            // by the lazy optimal solver
  double coc_value_deg = 0, rjm_value_deg = 0, greedy_rjm_value_deg = 0;
  double ik_solves_per_s = 0;
  double compensation_updates_per_s = 0;  // average + Eq. (3.29) + IK + checks, 60 Hz jittery tracker
};

PlanBenchmark run_plan_benchmark(int repeats = 5, bool include_eager = true);

// Every field under its own name, plus the thesis' figures thesis_coc_ms (950), thesis_rjm_ms (280).
nlohmann::json to_json(const PlanBenchmark& b);

}  // namespace cm::bench
