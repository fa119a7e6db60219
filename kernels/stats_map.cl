/* Per-vertex statistics over a device-resident field chunk X, pulse-major: X[i * V + v] is the
   field of pulse i at vertex v, so neighbouring work-items read neighbouring addresses and the
   per-muscle arrays (order, yc, ...) are uniform loads. One work-item per vertex writes
   out[out_offset + v]; take_abs != 0 maps |S| (threshold responses). Formulas: kernels/stats_*.h,
   shared with the double CPU reference in lib/stats. */
#include "stats_kendall.h"
#include "stats_kendall_lanes.h"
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
  cm_vstoreL(kendall_pairs_lanes(xs, group_start, n, n2, take_abs), 0, out + out_offset + v0);
}

/* The permutation test's null maxima for tau (lib/mapping/map_uncertainty.h), P permutations in one
   launch: permuted responses keep their sorted values, so group_start and n2 are those of y and only
   the sort order changes, orders[q * n + k] for permutation q. One work-item per CM_KENDALL_LANES
   vertices loads its field once (lanes past V repeat vertex V - 1), then per permutation gathers it
   in that order (uniform indices into private vectors), counts pairs as stats_kendall_pairs and
   raises maxima[q] to its lanes' largest tau with atomic_max on the float's order-preserving int.
   n <= CM_KENDALL_PERMUTED_MAX_N (two private copies). */
static inline int kendall_ordered_int(float f) {
  const int i = as_int(f);
  return i >= 0 ? i : i ^ 0x7FFFFFFF;
}

__kernel void stats_kendall_pairs_permuted_max(__global const float* X, int V, __global const int* orders,
                                               __global const int* group_start, int n, long n2, int take_abs, int P,
                                               __global int* maxima) {
  const int v0 = get_global_id(0) * CM_KENDALL_LANES;
  if (v0 >= V) return;
  cm_floatL x[CM_KENDALL_PERMUTED_MAX_N], xs[CM_KENDALL_PERMUTED_MAX_N];
  for (int k = 0; k < n; ++k) {
    __global const float* row = X + (long)k * V;
    if (v0 + CM_KENDALL_LANES <= V) {
      x[k] = cm_vloadL(0, row + v0);
    } else {
      float tmp[CM_KENDALL_LANES];
      for (int l = 0; l < CM_KENDALL_LANES; ++l) tmp[l] = row[min(v0 + l, V - 1)];
      x[k] = cm_vloadL(0, tmp);
    }
  }
  for (int q = 0; q < P; ++q) {
    __global const int* order = orders + (long)q * n;
    for (int k = 0; k < n; ++k) xs[k] = x[order[k]];
    const cm_floatL tau = kendall_pairs_lanes(xs, group_start, n, n2, take_abs);
    float8 m8 = fmax(tau.lo, tau.hi);
    float4 m4 = fmax(m8.lo, m8.hi);
    float2 m2 = fmax(m4.lo, m4.hi);
    atomic_max(maxima + q, kendall_ordered_int(fmax(m2.lo, m2.hi)));
  }
}

/* The O(n log n) kernel for n <= CM_KENDALL_SORT_MAX_N (kernels/stats_kendall.h), in a lane layout like
   stats_kendall_pairs (CM_KENDALL_SORT_LANES vertices per work-item): per lane a bottom-up merge sort whose merges are bitonic merges (the same
   compare-exchange sequence in every lane: no divergence, no gathers), counting the discordant pairs
   of each merge from the merged block. Each pulse is one 64-bit key
     key = ordered(x) << 32 | g << 16 | p,
   p its position in y order, g = group_start[p] (its y tie group; g <= p, nondecreasing in p) and
   ordered(x) the float's bits mapped to an unsigned integer of the same order (-0 as +0), so keys
   order by (x, p) and are distinct. N = the power of two >= n; positions n .. N - 1 are padding keys
   above every real key. After merging the halves A = [b, b + w), B = [b + w, b + 2w) of a block, a
   pair (a in A, b in B) is discordant exactly when a's key is larger (the tie order by p puts equal
   x with A first) and y_a < y_b, i.e. unless both lie in the one y group that can straddle the
   boundary b + w (group_start[b + w]); a backward scan over the merged block counts, for every B
   element, the A elements after it, less those of the straddling group when it belongs to it. At
   the end, runs of equal ordered(x) give n1 and runs of equal (x, g) give n3 (pairs tied in both),
   and tau-b = (n0 - n1 - n2 + n3 - 2 n_d) / sqrt((n0 - n1)(n0 - n2)) as cm_kendall_tau_b_merge.
   Counts are exact integers: the result equals the pair kernel's. */
/* CM_KENDALL_SORT_LANES = 8 vertices per work-item, one 64-bit key per lane: 64 KiB of private keys at
   n = 1024, as the pair kernel (16 lanes of floats). */
#define cm_ulongS ulong8
#define cm_longS long8
#define cm_uintS uint8
#define cm_floatS float8
#define cm_intS int8
#define cm_vloadS vload8
#define cm_vstoreS vstore8

static inline void kendall_ce(cm_ulongS* a, int lo, int hi) {
  const cm_ulongS l = a[lo], h = a[hi];
  a[lo] = min(l, h);
  a[hi] = max(l, h);
}

__kernel void stats_kendall_sort(__global const float* X, int V, __global const int* order,
                                 __global const int* group_start, int n, long n2, int take_abs,
                                 __global float* out, int out_offset) {
  const int v0 = get_global_id(0) * CM_KENDALL_SORT_LANES;
  if (v0 >= V) return;
  const int tail = v0 + CM_KENDALL_SORT_LANES > V;
  int lw_max = 0;
  while ((1 << lw_max) < n) ++lw_max;
  const int N = 1 << lw_max;
  cm_ulongS a[CM_KENDALL_SORT_MAX_N];
  for (int p = 0; p < N; ++p) {
    if (p >= n) {
      a[p] = (cm_ulongS)(0xFFFFFFFFFFFF0000UL | (ulong)p);
      continue;
    }
    __global const float* row = X + (long)order[p] * V;
    cm_floatS xv;
    if (tail) {
      float tmp[CM_KENDALL_SORT_LANES];
      for (int l = 0; l < CM_KENDALL_SORT_LANES; ++l) tmp[l] = row[min(v0 + l, V - 1)];
      xv = cm_vloadS(0, tmp);
    } else {
      xv = cm_vloadS(0, row + v0);
    }
    const cm_uintS bits = select(as_uint8(xv), (cm_uintS)(0u), xv == 0.0f); /* -0 as +0 */
    const cm_uintS ox = bits ^ select((cm_uintS)(0x80000000u), (cm_uintS)(0xFFFFFFFFu), (bits >> 31) != (cm_uintS)(0u));
    a[p] = (convert_ulong8(ox) << 32) | (cm_ulongS)(((ulong)group_start[p] << 16) | (ulong)p);
  }
  cm_longS nd = (cm_longS)(0);
  for (int lw = 0; lw < lw_max; ++lw) {
    const int w = 1 << lw;
    /* Bitonic merge of every block of 2w whose halves are sorted: the flip stage, then half-cleaners;
       the last three (strides 4, 2, 1) act within aligned groups of 8 keys, in registers. */
    for (int i = 0; i < N / 2; ++i) {
      const int base = (i >> lw) << (lw + 1), off = i & (w - 1);
      kendall_ce(a, base + off, base + 2 * w - 1 - off);
    }
    const int ls_end = lw >= 3 ? 3 : 0;
    for (int ls = lw - 1; ls >= ls_end; --ls)
      for (int i = 0; i < N / 2; ++i) {
        const int lo = ((i >> ls) << (ls + 1)) + (i & ((1 << ls) - 1));
        kendall_ce(a, lo, lo + (1 << ls));
      }
    if (lw >= 3)
      for (int g = 0; g < N; g += 8) {
        cm_ulongS r[8];
        for (int k = 0; k < 8; ++k) r[k] = a[g + k];
        for (int st = 4; st >= 1; st /= 2)
          for (int k = 0; k < 8; ++k)
            if ((k & st) == 0) {
              const cm_ulongS l = r[k], h = r[k + st];
              r[k] = min(l, h);
              r[k + st] = max(l, h);
            }
        for (int k = 0; k < 8; ++k) a[g + k] = r[k];
      }
    /* Discordant pairs between the halves of each block (uniform cases: no real pulse in B; one y
       value in the whole block; no y group across the boundary). */
    for (int b = 0; b < N; b += 2 * w) {
      const int boundary = b + w;
      if (boundary >= n || group_start[min(b + 2 * w, n) - 1] <= b) continue;
      const ulong gs = (ulong)group_start[boundary];
      if (gs == (ulong)boundary) {
        /* The j-th B element (j = 0 .. w - 1) at merged position k has (k - b) - j A elements before
           it, so w - (k - b) + j after: the sum is w^2 + w (w - 1) / 2 - sum over B of (k - b). */
        cm_longS sum_pos = (cm_longS)(0);
        for (int k = b; k < b + 2 * w; ++k)
          sum_pos += (cm_longS)((long)(k - b)) & convert_long8((a[k] & 0xFFFFUL) >= (cm_ulongS)((ulong)boundary));
        nd += (cm_longS)((long)w * w + (long)w * (w - 1) / 2) - sum_pos;
        continue;
      }
      cm_longS after_a = (cm_longS)(0), after_a_same = (cm_longS)(0);
      for (int k = b + 2 * w - 1; k >= b; --k) {
        const cm_ulongS key = a[k];
        const cm_longS in_b = convert_long8((key & 0xFFFFUL) >= (cm_ulongS)((ulong)boundary));
        const cm_longS same = convert_long8(((key >> 16) & 0xFFFFUL) == (cm_ulongS)(gs));
        /* Vector comparisons give -1 for true. */
        nd += select((cm_longS)(0), after_a - select((cm_longS)(0), after_a_same, same), in_b);
        after_a -= ~in_b;
        after_a_same -= ~in_b & same;
      }
    }
  }
  cm_longS n1 = (cm_longS)(0), n3 = (cm_longS)(0), run_x = (cm_longS)(0), run_xg = (cm_longS)(0);
  for (int k = 1; k < n; ++k) {
    const cm_ulongS cur = a[k], prev = a[k - 1];
    run_x = select((cm_longS)(0), run_x + 1, convert_long8((cur >> 32) == (prev >> 32)));
    run_xg = select((cm_longS)(0), run_xg + 1, convert_long8((cur >> 16) == (prev >> 16)));
    n1 += run_x;
    n3 += run_xg;
  }
  const long n0 = (long)n * (n - 1) / 2;
  const cm_longS s = (cm_longS)(n0 - n2) - n1 + n3 - 2 * nd;
  const cm_floatS den = sqrt(convert_float8((cm_longS)(n0) - n1) * (float)(n0 - n2));
  cm_floatS tau = select(convert_float8(s) / den, (cm_floatS)(0.0f), convert_int8(n1 >= (cm_longS)(n0)));
  if (take_abs) tau = fabs(tau);
  if (!tail) {
    cm_vstoreS(tau, 0, out + out_offset + v0);
    return;
  }
  float tmp[CM_KENDALL_SORT_LANES];
  cm_vstoreS(tau, 0, tmp);
  for (int l = 0; v0 + l < V; ++l) out[out_offset + v0 + l] = tmp[l];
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
