#pragma once
// Mapping throughput on this machine (corticomap bench map, python -m corticomap.bench map):
// a full-cortex tau-b map, 327,684 vertices x 34 pulses of a figure-of-eight coil, field and
// statistic, on OpenCL and the CPU, with the grid and the exact field; and n = 1000 pulses over the
// 100k vertices nearest the hotspot. Sessions are simulated on the sample anatomy (meshes/).
#include <map>
#include <string>
#include "core/option_table.h"

namespace cm::bench {

struct MapBenchmarkOptions {
  std::string cortex = "meshes/cortex_327684.vtp";
  std::string head = "meshes/fsaverage_head.vtp";
  std::string coil = "coils/MagStim-70.json";
  bool cpu = true;          // also time the CPU reference (double): slow for exact fields
  bool large_n = true;      // the n = 1000 case
  bool uncertainty = true;  // r2-sigmoid over 327,684 x 100 and 1000 permutations of tau (327,684 x 34), OpenCL
};
// Its switches (the meshes and coil are arguments).
inline auto options(const MapBenchmarkOptions*) {
  using O = MapBenchmarkOptions;
  return option_table<O>("MapBenchmarkOptions", option("cpu", &O::cpu, "time the CPU reference").cli("no-cpu"),
                         option("large_n", &O::large_n, "time the n = 1000 case").cli("no-n1000"),
                         option("uncertainty", &O::uncertainty,
                                "time the r2-sigmoid (327,684 x 100) and 1000-permutation (tau, 327,684 x 34) cases")
                             .cli("no-uncertainty"));
}

// Keys (seconds unless named otherwise): tau_full_cortex_s_{opencl,cpu}_{grid,exact} (field +
// statistic; the one-off grid tabulation is grid_tabulation_s), tau_full_cortex_s_opencl_exact_direct
// (the exact path with --far-field direct, every ring's closed form: the path before issue 17),
// tau_n1000_s_{opencl,cpu} (field + statistic) and tau_n1000_statistic_s_{opencl,cpu} (the statistic
// alone, bench/stats_benchmark.h, on a resident synthetic field of the same size), n_vertices, n_pulses,
// peak_rss_mb (the process's peak resident memory during this call: VmHWM, reset at its start, Linux); with uncertainty
// (OpenCL only) r2_sigmoid_full_cortex_s (field + fit, 100 pulses, grid) and permutations_1000_full_cortex_s (the
// resampling time of --permutations 1000).
std::map<std::string, double> run_map_benchmark(const MapBenchmarkOptions& options);

}  // namespace cm::bench
