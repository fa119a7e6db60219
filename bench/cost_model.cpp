#include "bench/cost_model.h"

#include <algorithm>

namespace cm::bench {

std::vector<PathCost> field_path_costs() {
  return {
      // d = r - p (3), d.d (5), d2 * sqrt (1), 0.1 / (..) (1 div), m x d (9), scale (3), sum (3).
      {"dipole", 24, 2, 0, "kernels/dipole_field.h cm_dipole_A: 24 flops, 1 sqrt, 1 division"},
      // Geometry (sub, dot, r_perp, rho, D^2, Q^2, m, mc: ~27 flops, 2 sqrt, 2 div); per lane both
      // elliptic forms (when the 16 lanes disagree on the form, as the benchmark's random points do):
      // series 14 terms x 9 flops, AGM ~6 steps x (8 flops + 1 sqrt) and its tail (~8 flops, 4 div);
      // A (~20 flops, 1 div): ~230 flops, 8 sqrt, 7 div.
      {"ring", 230, 15, 0, "kernels/ring_field.h + loop_elliptic.h: ~230 flops, 8 sqrt, 7 divisions"},
      // Chained polyline (d1, R1 reused): d2, d1 x d2, R2, d1.d2, |d1 x d2|^2, S (~30 flops, 1 sqrt),
      // A's ratio (1 div), the division-free log1p (~25 flops), scale and sum (~13 flops).
      {"segment", 68, 2, 0, "kernels/segment_field.h: ~68 flops, 1 sqrt, 1 division"},
      // One lookup per point: world->coil (18), cell position (6 flops, 3 div), 7 float4 mixes (84),
      // coil->world vector (18), scale (3); 8 nodes of 16 bytes uncached + the point in, field out.
      {"grid", 130, 3, 8 * 16 + 24, "kernels/grid_sample.h: ~130 flops, 3 divisions, 152 bytes if no node is cached"},
  };
}

PathBound path_bound(const PathCost& cost, const MachineLimits& limits) {
  const double t_flops = cost.flops / (limits.fma_gflop_s * 1e9);
  const double t_sqrt_div = cost.sqrt_div / (2.0 * limits.sqrt_div_per_s);
  const double t_bytes = cost.bytes / (limits.triad_gb_s * 1e9);
  const double t = std::max({t_flops, t_sqrt_div, t_bytes});
  PathBound b;
  b.per_s = t > 0 ? 1.0 / t : 0.0;
  b.limited_by = t == t_flops ? "flops" : t == t_sqrt_div ? "sqrt_div" : "bytes";
  return b;
}

std::map<std::string, double> cost_model_figures(const MachineLimits& limits) {
  std::map<std::string, double> f;
  f["machine_triad_gb_s"] = limits.triad_gb_s;
  f["machine_fma_gflop_s"] = limits.fma_gflop_s;
  f["machine_sqrt_div_per_s"] = limits.sqrt_div_per_s;
  for (const PathCost& c : field_path_costs()) {
    f[c.name + "_flops"] = c.flops;
    f[c.name + "_sqrt_div"] = c.sqrt_div;
    f[c.name + "_bytes"] = c.bytes;
    f[c.name + "_bound_per_s_opencl"] = path_bound(c, limits).per_s;
  }
  return f;
}

void add_cost_model_figures(std::map<std::string, double>& figures, const MachineLimits& limits) {
  for (const auto& [k, v] : cost_model_figures(limits))
    if (k.rfind("machine_", 0) == 0 || k.find("_bound_") != std::string::npos) figures[k] = v;
  for (const PathCost& c : field_path_costs()) {
    const auto measured = figures.find(c.name + "_points_per_s_opencl");
    if (measured != figures.end())
      figures[c.name + "_fraction_of_bound_opencl"] = measured->second / figures[c.name + "_bound_per_s_opencl"];
  }
}

}  // namespace cm::bench
