#pragma once
// Field-evaluation throughput on this machine (corticomap bench field, corticomap.bench):
// element*points per second for segments, rings and dipoles on OpenCL and the CPU reference,
// and grid-sampled points per second. Whole calls are timed (upload, kernel, download), after one
// warm-up call that also builds the OpenCL program.
#include <map>
#include <string>
#include "core/option_table.h"

namespace cm::bench {

struct FieldBenchmarkOptions {
  int points = 100000;       // field points per call
  double min_seconds = 0.5;  // each figure repeats calls until this much time has passed
  bool opencl = true;        // measure the OpenCL back end (when a platform exists)
  bool cpu = true;           // measure the CPU reference
};
inline auto options(const FieldBenchmarkOptions*) {
  using O = FieldBenchmarkOptions;
  return option_table<O>("FieldBenchmarkOptions", option("points", &O::points, "field points per call"),
                         option("seconds", &O::min_seconds, "minimum time per figure"),
                         option("opencl", &O::opencl, "time the OpenCL back end (when a platform exists)").cli(""),
                         option("cpu", &O::cpu, "time the CPU reference").cli(""));
}

// Keys: segment_points_per_s_{opencl,cpu}, ring_points_per_s_{opencl,cpu},
// dipole_points_per_s_{opencl,cpu}, grid_points_per_s_{opencl,cpu}, plus n_segments, n_rings,
// n_dipoles, n_points. Back ends that are not measured are absent. The spherical head model:
// dipole_points_per_s_{opencl,cpu}_sphere and, on the same points (inside the benchmark sphere),
// dipole_sphere_cost_{opencl,cpu} = air throughput / sphere throughput, the medians of 5
// interleaved air/sphere repeats. With OpenCL the cost model's machine_* limits and
// <path>_bound_per_s_opencl, <path>_fraction_of_bound_opencl (bench/cost_model.h).
std::map<std::string, double> run_field_benchmark(const FieldBenchmarkOptions& options);

}  // namespace cm::bench
