#pragma once
// Cost model of the field paths: operations and bytes per element * point, and the resulting bound
// on this device [Williams2009]. A path needs `fma_ops` multiplies and FMAs (the work of the FMA
// pipes, one per lane each: additions and logic run on other pipes), `sqrt` square roots and `div`
// divisions (one divider unit on CPUs: as many as pair up take the measured pair time, the rest
// their own), and `bytes` of memory traffic per element * point; the resources work in parallel, so
// the attainable rate is at most 1 / max(fma_ops / FMA rate, sqrt and div time, bytes / bandwidth).
// Counts are per lane of what the compiled kernels execute on the benchmark's case (dipole: the
// loop's instructions; segment: the far form (cm_coil_segments_A_far) all benchmark lanes take; ring: the elliptic
// forms the lanes need, counted on the benchmark points; grid: an estimate from the source).
#include <map>
#include <string>
#include <vector>

#include "bench/machine_limits.h"

namespace cm::bench {

struct PathCost {
  std::string name;     // the field benchmark's key stem: "dipole", "ring", "segment", "grid"
  double fma_ops = 0;   // multiplies + FMAs per element * point (each one lane of one FMA-pipe instruction)
  double sqrt = 0;      // square roots per element * point
  double div = 0;       // divisions per element * point
  double bytes = 0;     // memory traffic per element * point (0: elements and point stay in registers/cache)
  std::string counted;  // how the counts were obtained, for the docs
};

// The element loops of kernels/dipole_field.h, ring_field.h (+ loop_elliptic.h), segment_field.h,
// and the grid lookup of grid_sample.h (one point = one "element"; 8 uncached 16-byte nodes + 24
// bytes in/out).
std::vector<PathCost> field_path_costs();

// Elements * points per second at most, and which resource bounds it ("fma", "sqrt_div", "bytes").
struct PathBound {
  double per_s = 0;
  std::string limited_by;
};
PathBound path_bound(const PathCost& cost, const MachineLimits& limits);

// The limits (machine_triad_gb_s, machine_fma_gflop_s, machine_sqrt_per_s, machine_div_per_s,
// machine_sqrt_div_per_s) and per path its counts (<name>_fma_ops, <name>_sqrt, <name>_div,
// <name>_bytes) and <name>_bound_per_s_opencl: `corticomap bench machine`.
std::map<std::string, double> cost_model_figures(const MachineLimits& limits);

// Adds to the field benchmark's figures (which must hold <name>_points_per_s_opencl): the measured
// limits (machine_*) and per path
// <name>_bound_per_s_opencl and <name>_fraction_of_bound_opencl (<name>_points_per_s_opencl_best, the
// fastest call, when given, else the mean, / bound).
void add_cost_model_figures(std::map<std::string, double>& figures, const MachineLimits& limits);

}  // namespace cm::bench
