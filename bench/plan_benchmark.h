#pragma once
// Timings of path optimisation for `corticomap bench plan` and `python -m corticomap.bench plan`:
// the thesis' case A = 10 pitch steps, M = 8 configuration modes, n = 25 interpolation poses
// (Sec. 3.4.3.6: ~950 ms for coc and ~280 ms for rjm including initialisation) on an arc around a
// head in front of the Viper s850. Every time includes building the layers (inverse kinematics of
// all n * A poses) and the edge evaluations. Wall-clock milliseconds, median of `repeats` runs.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/describe.h"

namespace cm::bench {

struct PlanBenchmark {
  int n = 25, A = 10, M = 8;
  double mean_layer_size = 0;
  long edges = 0;
  double coc_optimal_path_ms = 0, rjm_optimal_path_ms = 0, greedy_path_ms = 0;
  double coc_dp_eager_ms = 0, coc_graph_algorithm_ms = 0;
  long coc_edges_evaluated = 0;
  double coc_value_deg = 0, rjm_value_deg = 0, greedy_rjm_value_deg = 0;
  double ik_solves_per_s = 0;
  double compensation_updates_per_s = 0;
};
CM_DESCRIBE(PlanBenchmark, "path-optimisation timings (ms, median of the repeats); to_dict() adds [Matthaeus2008]'s",
            (n, "poses"), (A, "pitches"), (M, "configurations"),
            (mean_layer_size, "vertices per layer (A times the in-limit solutions incl. k*360)"),
            (edges, "of the full graph"), (coc_optimal_path_ms), (rjm_optimal_path_ms), (greedy_path_ms),
            (coc_dp_eager_ms, "the same optimum, every edge evaluated"), (coc_graph_algorithm_ms, "as coc_dp_eager_ms"),
            (coc_edges_evaluated, "by the lazy optimal solver"), (coc_value_deg), (rjm_value_deg),
            (greedy_rjm_value_deg), (ik_solves_per_s),
            (compensation_updates_per_s, "average + Eq. (3.29) + IK + checks, 60 Hz jittery tracker"))

PlanBenchmark run_plan_benchmark(int repeats = 5, bool include_eager = true);

// Every field under its own name, plus the thesis' figures thesis_coc_ms (950), thesis_rjm_ms (280).
nlohmann::json to_json(const PlanBenchmark& b);

}  // namespace cm::bench
