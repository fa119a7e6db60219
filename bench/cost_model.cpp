#include "bench/cost_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bench/field_benchmark.h"

namespace cm::bench {

namespace {

// Per lane and ring of the ring kernel (kernels/ring_field.h cm_ring_A, loop_elliptic.h with
// CM_LANES): multiplies + FMAs, square roots, divisions of each part.
struct RingOps {
  double fma, sqrt, div;
};
// Geometry (z, r_perp, rho^2, D^2 and Q^2 sharing z^2, m: 14; rho and D: 2 sqrt; m and mc: 2 div)
// and A (the factor 16e-7 w a^2 F1 / D^3, n x r_perp, the accumulation: 14, 1 div).
constexpr RingOps kRingGeometryAndA{28, 2, 3};
// The 14-term series of E, G, F1, H, unrolled with constant coefficients: the first term and the
// first power of m fold to constants, then 13 x 4 FMAs and 12 multiplies, and the 4 factors pi/2.
constexpr RingOps kRingSeries{13 * 4 + 12 + 4, 0, 0};
// AGM set-up (the first sum term; b = sqrt(mc)) and tail (E, G, F1, H: 4 and K, G, F1, H: 4 div);
// per step c, a_n, a b, c^2 and its sum, the convergence test (2^n doubles by an addition): 6 and
// 1 sqrt.
constexpr RingOps kRingAgmFixed{1 + 4, 1, 4};
constexpr RingOps kRingAgmStep{6, 1, 0};

// The AGM of loop_elliptic.h in float over one work-item's lanes (those that take the series
// evaluate the AGM at m = 0.25 when the lanes disagree): the steps until every lane has converged.
int agm_steps(const std::vector<float>& m, const std::vector<float>& mc) {
  std::vector<float> a(m.size(), 1.0f), b(m.size());
  for (size_t k = 0; k < m.size(); ++k) b[k] = std::sqrt(mc[k]);
  for (int i = 0; i < 32; ++i) {
    bool all = true;
    for (size_t k = 0; k < m.size(); ++k) {
      const float c = 0.5f * (a[k] - b[k]), an = 0.5f * (a[k] + b[k]);
      b[k] = std::sqrt(a[k] * b[k]);
      a[k] = an;
      all = all && std::fabs(c) <= 4.0f * std::numeric_limits<float>::epsilon() * a[k];
    }
    if (all) return i + 1;
  }
  return 32;
}

// What the ring kernel executes on the field benchmark (ring_benchmark_coil at the first `points`
// benchmark points, 16 per work-item): per work-item and ring, the series when any lane has
// m < 0.25, the AGM (with its number of steps) when any lane has m >= 0.25 (both when they
// disagree). Returns the mean counts per ring * point.
RingOps ring_benchmark_ops(int points) {
  const coil::Coil coil = ring_benchmark_coil();
  const PointMatrix p = benchmark_points(points);
  double fma = 0, sqrt = 0, div = 0, n = 0;
  std::vector<float> m(16), mc(16);
  for (int w = 0; w + 16 <= points; w += 16)
    for (const coil::Ring& r : coil.rings) {
      bool any_series = false, any_agm = false;
      for (int k = 0; k < 16; ++k) {
        const Eigen::Vector3d d = p.row(w + k).transpose() - r.centre;
        const double z = d.dot(r.normal), rho = (d - z * r.normal).norm();
        const double D2 = (r.radius + rho) * (r.radius + rho) + z * z;
        const double Q2 = (r.radius - rho) * (r.radius - rho) + z * z;
        m[k] = static_cast<float>(4 * r.radius * rho / D2);
        mc[k] = static_cast<float>(Q2 / D2);
        (m[k] < 0.25f ? any_series : any_agm) = true;
      }
      RingOps ops = kRingGeometryAndA;
      if (any_series) ops.fma += kRingSeries.fma;
      if (any_agm) {
        for (int k = 0; k < 16; ++k)
          if (m[k] < 0.25f) m[k] = 0.25f, mc[k] = 0.75f;
        const int steps = agm_steps(m, mc);
        ops.fma += kRingAgmFixed.fma + steps * kRingAgmStep.fma;
        ops.sqrt += kRingAgmFixed.sqrt + steps * kRingAgmStep.sqrt;
        ops.div += kRingAgmFixed.div;
      }
      fma += ops.fma, sqrt += ops.sqrt, div += ops.div, n += 1;
    }
  return {fma / n, sqrt / n, div / n};
}

}  // namespace

std::vector<PathCost> field_path_costs() {
  const RingOps ring = ring_benchmark_ops(16384);
  return {
      // The dipole loop as PoCL compiles it (scripts/kernel_loop_ops.py on coil_field_A: per lane
      // 13 multiplies/FMAs, 3 additions, 2 compares/selects, 1 vsqrtps, 1 vdivps): d, d.d, d^2 sqrt(d^2),
      // 0.1 / (...), m x d, the accumulation (FMAs).
      {"dipole", 13, 1, 1, 0,
       "the compiled loop (kernels/coil_field_sum.h cm_coil_dipoles_A): 13 mul/FMA, 1 sqrt, 1 div"},
      // ring_benchmark_ops: geometry and A, plus the elliptic forms the lanes need, counted on the
      // benchmark's points.
      {"ring", ring.fma, ring.sqrt, ring.div, 0,
       "kernels/ring_field.h + loop_elliptic.h, the lanes' series/AGM choices and AGM steps counted on the benchmark "
       "points"},
      // The far form every benchmark lane takes (coil_field_sum.h cm_coil_segments_A_far, segment_field.h
      // cm_segment_far_log_ratio_per_length), per segment: |r - b|^2 (3, 1 sqrt); 1 / (R1 + R2) (1 div),
      // s = L / (R1 + R2), s^2, the series (3), its product with 1 / (R1 + R2), the accumulation f * that
      // (3): 12; per polyline (128 segments on the benchmark) the start point's |r - a| (3, 1 sqrt).
      {"segment", 12 + 3.0 / 128, 1 + 1.0 / 128, 1, 0,
       "kernels/coil_field_sum.h far form: 12 mul/FMA, 1 sqrt, 1 div per segment, + 3 mul/FMA, 1 sqrt per 128"},
      // One lookup per point: world->coil (9), cell position (3 + 1 reciprocal), the 8 trilinear
      // weights (~12) and 8 nodes x 3 components (24), coil->world vector (9): ~57; 8 nodes of 16
      // bytes uncached + the point in, field out.
      {"grid", 57, 0, 1, 8 * 16 + 24, "kernels/grid_sample.h: ~57 mul/FMA, 1 division, 152 bytes if no node is cached"},
  };
}

PathBound path_bound(const PathCost& cost, const MachineLimits& limits) {
  const double t_fma = cost.fma_ops / limits.fma_per_s();
  // Square roots and divisions: as many as pair up at the measured pair rate, the rest at their own.
  const double pairs = std::min(cost.sqrt, cost.div);
  const double t_sqrt_div =
      pairs / limits.sqrt_div_per_s + (cost.sqrt - pairs) / limits.sqrt_per_s + (cost.div - pairs) / limits.div_per_s;
  const double t_bytes = cost.bytes / (limits.triad_gb_s * 1e9);
  const double t = std::max({t_fma, t_sqrt_div, t_bytes});
  PathBound b;
  b.per_s = t > 0 ? 1.0 / t : 0.0;
  b.limited_by = t == t_fma ? "fma" : t == t_sqrt_div ? "sqrt_div" : "bytes";
  return b;
}

std::map<std::string, double> cost_model_figures(const MachineLimits& limits) {
  std::map<std::string, double> f;
  f["machine_triad_gb_s"] = limits.triad_gb_s;
  f["machine_fma_gflop_s"] = limits.fma_gflop_s;
  f["machine_sqrt_per_s"] = limits.sqrt_per_s;
  f["machine_div_per_s"] = limits.div_per_s;
  f["machine_sqrt_div_per_s"] = limits.sqrt_div_per_s;
  for (const PathCost& c : field_path_costs()) {
    f[c.name + "_fma_ops"] = c.fma_ops;
    f[c.name + "_sqrt"] = c.sqrt;
    f[c.name + "_div"] = c.div;
    f[c.name + "_bytes"] = c.bytes;
    f[c.name + "_bound_per_s_opencl"] = path_bound(c, limits).per_s;
  }
  return f;
}

void add_cost_model_figures(std::map<std::string, double>& figures, const MachineLimits& limits) {
  for (const auto& [k, v] : cost_model_figures(limits))
    if (k.rfind("machine_", 0) == 0 || k.find("_bound_") != std::string::npos) figures[k] = v;
  for (const PathCost& c : field_path_costs()) {
    // The path's fastest call when the benchmark gives it (as the limits are the bests of launches,
    // so that neither side gains from a moment of lower load), else its mean.
    auto measured = figures.find(c.name + "_points_per_s_opencl_best");
    if (measured == figures.end()) measured = figures.find(c.name + "_points_per_s_opencl");
    if (measured != figures.end())
      figures[c.name + "_fraction_of_bound_opencl"] = measured->second / figures[c.name + "_bound_per_s_opencl"];
  }
}

}  // namespace cm::bench
