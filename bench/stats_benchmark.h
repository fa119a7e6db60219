#pragma once
// Statistic-only throughput: per-vertex maps over a synthetic field matrix already in memory (host
// for the CPU path, device for OpenCL), without the field computation. Used by `corticomap bench
// map` and to choose the Kendall switch points (docs/statistics.md). Not a test: timings only.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/describe.h"
#include "stats/statistic.h"

namespace cm::bench {

struct StatsBenchmarkCase {
  size_t n_vertices = 0;
  int n_pulses = 0;
  stats::Statistic stat = stats::Statistic::Kendall;
  stats::KendallMethod kendall = stats::KendallMethod::Auto;
  bool opencl = true, cpu = true;
};

struct StatsTiming {
  StatsBenchmarkCase c;
  std::string device;   // "opencl" or "cpu"
  std::string method;   // Kendall: "pairs" or "merge" (what Auto chose); else the statistic's name
  double seconds = 0;   // best of `repeats`, statistic only (device: enqueue to finish)
  double checksum = 0;  // sum of the map, to compare devices and keep the work observable
};

struct StatsBenchmark {
  std::string opencl_device;
  int cpu_threads = 0;
  std::vector<StatsTiming> timings;
};

// 327,684 x 34 and 100,000 x 1000 Kendall tau-b, OpenCL and CPU.
std::vector<StatsBenchmarkCase> default_stats_benchmark_cases();

// Field values: deterministic pseudo-random in [0.1, 2) (float-representable); responses: a noisy
// monotone function of vertex 0's field. OpenCL cases are skipped when no device exists.
// {"opencl_device", "cpu_threads", "timings": [{"stat", "device", "method", "n_vertices", "n_pulses",
// "seconds", "checksum"}]}.
void to_json(nlohmann::json& j, const StatsBenchmark& b);
CM_DESCRIBE(StatsBenchmark, "statistic timings", (opencl_device, "'' without OpenCL"), (cpu_threads),
            (
                timings, [](const StatsBenchmark& b) { return nlohmann::json(b)["timings"]; },
                "stat, device, method, n_vertices, n_pulses, seconds, checksum per case"))

StatsBenchmark run_stats_benchmark(const std::vector<StatsBenchmarkCase>& cases, int repeats = 3);

}  // namespace cm::bench
