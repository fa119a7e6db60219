// corticomap bench plan: path-optimisation timings (bench/plan_benchmark.h) with [Matthaeus2008]'s
// figures as the baseline (A = 10, M = 8, n = 25: coc ~950 ms, rjm ~280 ms incl. initialisation).
#include <iostream>

#include <nlohmann/json.hpp>

#include "bench/plan_benchmark.h"
#include "core/input_error.h"
#include "verbs.h"

namespace cm::cli {

int run_bench_plan(const std::vector<std::string>& args) {
  namespace po = boost::program_options;
  po::options_description opts("options");
  opts.add_options()("json", "print the figures as JSON")("repeats", po::value<int>()->default_value(5),
                                                          "runs per timing (median reported)")(
      "no-eager", "skip the eager DP and [Matthaeus2008] graph-algorithm timings (every edge evaluated; slow)");
  po::variables_map vm;
  if (parse_options(args, "corticomap bench plan [--json] [--repeats N]", opts, vm)) return 0;
  if (vm["repeats"].as<int>() < 1)
    throw InputError("--repeats must be >= 1, got " + std::to_string(vm["repeats"].as<int>()));
  const auto b = bench::run_plan_benchmark(vm["repeats"].as<int>(), !vm.count("no-eager"));
  if (vm.count("json")) {
    std::cout << bench::to_json(b).dump(2) << "\n";
    return 0;
  }
  std::cout << "path optimisation, Viper s850, n = " << b.n << " poses, A = " << b.A << " pitches, M = " << b.M
            << " configurations (" << b.mean_layer_size << " vertices per layer, " << b.edges << " edges)\n"
            << "  coc optimal path   " << b.coc_optimal_path_ms << " ms  ([Matthaeus2008] ~950 ms; "
            << b.coc_edges_evaluated << " edges evaluated; value " << b.coc_value_deg << " deg)\n"
            << "  rjm optimal path   " << b.rjm_optimal_path_ms << " ms  ([Matthaeus2008] ~280 ms; value "
            << b.rjm_value_deg << " deg)\n"
            << "  greedy (rjm) path  " << b.greedy_path_ms << " ms  (value " << b.greedy_rjm_value_deg << " deg)\n";
  if (b.coc_dp_eager_ms > 0)
    std::cout << "  coc eager DP       " << b.coc_dp_eager_ms << " ms, [Matthaeus2008] graph algorithm "
              << b.coc_graph_algorithm_ms << " ms (all edges)\n";
  std::cout << "  inverse kinematics " << b.ik_solves_per_s << " solves/s (all in-limit solutions per pose)\n"
            << "  motion compensation " << b.compensation_updates_per_s
            << " updates/s (average of 5, Eq. 3.29, IK, flip/step checks; [Matthaeus2008] loop 30-60 Hz)\n";
  return 0;
}

}  // namespace cm::cli
