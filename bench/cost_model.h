#pragma once
// Cost model of the field paths: operations and bytes per element * point, and the resulting bound
// on this device [Williams2009]. A path needs `flops` float operations (an FMA counts 2, as the peak
// counts it), `sqrt_div` square-root-or-division operations (half a measured (sqrt, division) pair
// each) and `bytes` of memory traffic per element * point; the three resources work in parallel,
// so the attainable rate is at most 1 / max(flops / peak, sqrt_div / (2 * pairs_rate), bytes /
// bandwidth). Counts are read off the kernel formulas (kernels/*.h), per work-item lane, comparisons
// and selects not counted; they are estimates of what the compiler keeps, not measurements.
#include <map>
#include <string>
#include <vector>

#include "bench/machine_limits.h"

namespace cm::bench {

struct PathCost {
  std::string name;     // the field benchmark's key stem: "dipole", "ring", "segment", "grid"
  double flops = 0;     // per element * point
  double sqrt_div = 0;  // square roots + divisions per element * point
  double bytes = 0;     // memory traffic per element * point (0: elements and point stay in registers/cache)
  std::string counted;  // how the counts were obtained, for the docs
};

// The element loops of kernels/dipole_field.h, ring_field.h (+ loop_elliptic.h, both series and AGM
// evaluated per lane, 14 series terms and about 6 AGM steps), segment_field.h, and the grid lookup of
// grid_sample.h (one point = one "element"; 8 uncached 16-byte nodes + 24 bytes in/out).
std::vector<PathCost> field_path_costs();

// Elements * points per second at most, and which resource bounds it ("flops", "sqrt_div", "bytes").
struct PathBound {
  double per_s = 0;
  std::string limited_by;
};
PathBound path_bound(const PathCost& cost, const MachineLimits& limits);

// The limits (machine_triad_gb_s, machine_fma_gflop_s, machine_sqrt_div_per_s) and per path its
// counts (<name>_flops, <name>_sqrt_div, <name>_bytes) and <name>_bound_per_s_opencl:
// `corticomap bench machine`.
std::map<std::string, double> cost_model_figures(const MachineLimits& limits);

// Adds to the field benchmark's figures (which must hold <name>_points_per_s_opencl): the measured
// limits (machine_triad_gb_s, machine_fma_gflop_s, machine_sqrt_div_per_s) and per path
// <name>_bound_per_s_opencl and <name>_fraction_of_bound_opencl (measured / bound).
void add_cost_model_figures(std::map<std::string, double>& figures, const MachineLimits& limits);

}  // namespace cm::bench
