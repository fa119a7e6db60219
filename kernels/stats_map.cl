/* Per-vertex statistics over a device-resident field chunk X, pulse-major: X[i * V + v] is the
   field of pulse i at vertex v, so neighbouring work-items read neighbouring addresses and the
   per-muscle arrays (order, yc, ...) are uniform loads. One work-item per vertex writes
   out[out_offset + v]; take_abs != 0 maps |S| (threshold responses). Formulas: kernels/stats_*.h,
   shared with the double CPU reference in lib/stats. */
#include "stats_kendall.h"
#include "stats_pearson.h"
#include "stats_ratio.h"
#include "stats_nmi.h"
#include "stats_regression.h"

static inline float stats_signed(float s, int take_abs) { return take_abs ? fabs(s) : s; }

/* The O(n^2) kernel: one work-item per CM_KENDALL_LANES consecutive vertices, each vertex in one
   vector lane. The values are gathered in y order into private vectors, so every lane runs the
   same pair loops with no divergence and the loads are vector loads of neighbouring vertices;
   this is cm_kendall_tau_b_pairs (kernels/stats_kendall.h) lane-wise, with the same float
   operations, and the tail (fewer than CM_KENDALL_LANES vertices) calls it directly. Vector
   comparisons give -1 for true. */
/* Vectors of CM_KENDALL_LANES (stats_kendall.h) elements. */
#define cm_floatL float16
#define cm_intL int16
#define cm_vloadL vload16
#define cm_vstoreL vstore16
#define cm_convert_floatL convert_float16

__kernel void stats_kendall_pairs(__global const float* X, int V, __global const int* order,
                                  __global const int* group_start, int n, long n2, int take_abs,
                                  __global float* out, int out_offset) {
  const int v0 = get_global_id(0) * CM_KENDALL_LANES;
  if (v0 >= V) return;
  if (v0 + CM_KENDALL_LANES > V) {
    float xs[CM_KENDALL_PAIRS_MAX_N];
    for (int v = v0; v < V; ++v) {
      for (int k = 0; k < n; ++k) xs[k] = X[(long)order[k] * V + v];
      out[out_offset + v] = stats_signed(cm_kendall_tau_b_pairs(xs, group_start, n, n2), take_abs);
    }
    return;
  }
  cm_floatL xs[CM_KENDALL_PAIRS_MAX_N];
  for (int k = 0; k < n; ++k) xs[k] = cm_vloadL(0, X + (long)order[k] * V + v0);
  cm_intL s = (cm_intL)(0), t = (cm_intL)(0);
  for (int j = 1; j < n; ++j) {
    const cm_floatL xj = xs[j];
    const int g = group_start[j];
    for (int i = 0; i < g; ++i) {
      s += (xj < xs[i]) - (xj > xs[i]);
      t -= (xj == xs[i]);
    }
    for (int i = g; i < j; ++i) t -= (xj == xs[i]);
  }
  const int n0 = n * (n - 1) / 2;
  const cm_floatL den = sqrt(cm_convert_floatL((cm_intL)(n0) - t) * (float)(n0 - n2));
  cm_floatL tau = select(cm_convert_floatL(s) / den, (cm_floatL)(0.0f), t >= (cm_intL)(n0));
  if (take_abs) tau = fabs(tau);
  cm_vstoreL(tau, 0, out + out_offset + v0);
}

/* Vertices v0 .. v0 + get_global_size(0) - 1; scratch holds 2n floats per work-item. */
__kernel void stats_kendall_merge(__global const float* X, int V, int v0, __global const int* order,
                                  __global const int* group_start, int n, long n2, int take_abs,
                                  __global float* scratch, __global float* out, int out_offset) {
  int w = get_global_id(0);
  int v = v0 + w;
  if (v >= V) return;
  float t = cm_kendall_tau_b_merge(X + v, V, order, group_start, n, n2, scratch + (long)w * 2 * n);
  out[out_offset + v] = stats_signed(t, take_abs);
}

__kernel void stats_pearson(__global const float* X, int V, __global const float* yc, float syy, int n,
                            int take_abs, __global float* out, int out_offset) {
  int v = get_global_id(0);
  if (v >= V) return;
  out[out_offset + v] = stats_signed(cm_pearson(X + v, V, yc, syy, n), take_abs);
}

/* Lane-wise cm_correlation_ratio (kernels/stats_ratio.h), like stats_kendall_pairs: one work-item
   per CM_KENDALL_LANES vertices, the n^2 Gaussians as vector exp; constant-x lanes give 0. */
__kernel void stats_ratio(__global const float* X, int V, __global const float* yc, float ymean, float syy,
                          int n, __global float* out, int out_offset) {
  const int v0 = get_global_id(0) * CM_KENDALL_LANES;
  if (v0 >= V) return;
  if (v0 + CM_KENDALL_LANES > V) {
    for (int v = v0; v < V; ++v) out[out_offset + v] = cm_correlation_ratio(X + v, V, yc, ymean, syy, n);
    return;
  }
  __global const float* x0 = X + v0;
  cm_floatL lo = cm_vloadL(0, x0), hi = lo;
  for (int k = 1; k < n; ++k) {
    const cm_floatL xk = cm_vloadL(0, x0 + (long)k * V);
    lo = fmin(lo, xk);
    hi = fmax(hi, xk);
  }
  const cm_floatL sigma = CM_RATIO_SIGMA_FACTOR * (hi - lo) / (float)n;
  const cm_floatL c = -0.5f / (sigma * sigma);
  cm_floatL sum_m2 = (cm_floatL)(0.0f), sum_m = (cm_floatL)(0.0f);
  for (int i = 0; i < n; ++i) {
    const cm_floatL xi = cm_vloadL(0, x0 + (long)i * V);
    cm_floatL num = (cm_floatL)(0.0f), den = (cm_floatL)(0.0f);
    for (int j = 0; j < n; ++j) {
      const cm_floatL d = xi - cm_vloadL(0, x0 + (long)j * V);
      const cm_floatL g = exp(c * d * d);
      num += g * yc[j];
      den += g;
    }
    const cm_floatL m = num / den;
    sum_m2 += m * m;
    sum_m += m;
  }
  const cm_floatL eta = (sum_m2 + 2.0f * ymean * sum_m) / syy;
  cm_vstoreL(select((cm_floatL)(0.0f), eta, hi > lo), 0, out + out_offset + v0);
}

__kernel void stats_nmi(__global const float* X, int V, __global const int* bin_order,
                        __global const int* bin_start, int ky, int kx, float hy, int n, __global float* out,
                        int out_offset) {
  int v = get_global_id(0);
  if (v >= V) return;
  out[out_offset + v] = cm_nmi(X + v, V, bin_order, bin_start, ky, kx, hy, n);
}

/* Linear regression (kernels/stats_regression.h): one work-item per vertex; R^2 into
   out[out_offset + v], slope and intercept into params[k * V + v]. The nonlinear models run in
   kernels/stats_regression.cl. */
__kernel void stats_regression_linear(__global const float* X, int V, __global const float* yc, float syy, float ymean,
                                      float yscale, int n, __global float* out, int out_offset,
                                      __global float* params) {
  int v = get_global_id(0);
  if (v >= V) return;
  float p[2];
  out[out_offset + v] = cm_regression_linear(X + v, V, yc, syy, ymean, yscale, n, p);
  params[v] = p[0];
  params[V + v] = p[1];
}

/* Bootstrap resample of a chunk: out[k * V + v] = X[pulses[k] * V + v], k < n. */
__kernel void stats_gather_pulses(__global const float* X, int V, __global const int* pulses, int n,
                                  __global float* out) {
  int v = get_global_id(0);
  if (v >= V) return;
  for (int k = 0; k < n; ++k) out[(long)k * V + v] = X[(long)pulses[k] * V + v];
}
