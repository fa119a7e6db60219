#pragma once
// Field-evaluation throughput on this machine (corticomap bench field, corticomap.bench):
// element*points per second for segments, rings and dipoles on OpenCL and the CPU reference,
// and grid-sampled points per second. Whole calls are timed (upload, kernel, download), after one
// warm-up call that also builds the OpenCL program.
#include <map>
#include <string>
#include "core/option_table.h"

#include "coil/coil.h"
#include "core/point_matrix.h"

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
// interleaved air/sphere repeats. With OpenCL <path>_points_per_s_opencl_best (the fastest call of
// segment, ring, dipole), the cost model's machine_* limits and <path>_bound_per_s_opencl,
// <path>_fraction_of_bound_opencl (fastest call / bound; bench/cost_model.h).
// InputError when points < 1 or min_seconds is not a positive finite time.
std::map<std::string, double> run_field_benchmark(const FieldBenchmarkOptions& options);

// The benchmark's cases (also read by the cost model, bench/cost_model.h): 2712 dipoles, 180 rings
// (10 layers of the MagStim-70 windings), 2304 segments (2 wings x 9 turns x 128), and n random
// points in x, y in [-60, 60], z in [10, 60] mm (seed 12).
coil::Coil dipole_benchmark_coil();
coil::Coil ring_benchmark_coil();
coil::Coil segment_benchmark_coil();
PointMatrix benchmark_points(int n);

}  // namespace cm::bench
