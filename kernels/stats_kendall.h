/* Kendall's rank coefficient tau-b of one vertex's field values x against the responses y
   ([Matthaeus2008] §4.3.1, Eqs 4.2-4.3 with the tau-b denominator):
     tau_b = (n_c - n_d) / sqrt((n0 - n1) (n0 - n2)),
   n0 = n(n-1)/2, n1 = pairs tied in x, n2 = pairs tied in y, n_c/n_d = concordant/discordant pairs.
   y enters only through its per-muscle preprocessing (prepared once on the host):
     order[k]       pulse index of the k-th smallest y (stable),
     group_start[k] first sorted index whose y equals that of sorted index k (ties in y),
     n2             pairs tied in y.
   Two algorithms with identical results in exact arithmetic:
     cm_kendall_tau_b_pairs  O(n^2): compares x only (x gathered in y order first).
     cm_kendall_tau_b_merge  O(n log n), [Knight1966]: sort by (y, x), then merge-sort by x counting
                             swaps (= n_d); needs 2n scratch values.
   Constant x (n1 = n0) gives 0. */
#ifndef CM_STATS_KENDALL_H
#define CM_STATS_KENDALL_H

#include "stats_common.h"

/* The OpenCL pair kernel (stats_map.cl) keeps one vertex per vector lane, CM_KENDALL_LANES
   vertices per work-item, and their values in private memory: at most CM_KENDALL_PAIRS_MAX_N pulses
   (64 KiB per work-item); the host reads both (lib/stats/kendall_tau_b.h). */
#define CM_KENDALL_PAIRS_MAX_N 1024
#define CM_KENDALL_LANES 16
/* The OpenCL O(n log n) kernel stats_kendall_sort (the bitonic merge sort in lanes) keeps 64-bit keys
   of a power-of-two count >= n for CM_KENDALL_SORT_LANES vertices in private memory (64 KiB per
   work-item at 1024, like the pair kernel; 16 lanes crash PoCL's work-item stack); above, OpenCL runs
   cm_kendall_tau_b_merge per vertex on global scratch. */
#define CM_KENDALL_SORT_MAX_N 1024
/* The pair kernel for many permutations at once keeps two copies (natural and permuted order). */
#define CM_KENDALL_PERMUTED_MAX_N 512
#define CM_KENDALL_SORT_LANES 8

/* The scalar functions need CM_REAL to be a scalar: kernels with vertex lanes (CM_LANES, cm_real.h)
   count pairs with stats_kendall_lanes.h instead. */
#ifndef CM_LANES
static inline CM_REAL cm_kendall_from_counts(CM_LONG s, CM_LONG n0, CM_LONG n1, CM_LONG n2) {
  if (n1 >= n0 || n2 >= n0) return CM_C(0);
  return (CM_REAL)s / sqrt((CM_REAL)(n0 - n1) * (CM_REAL)(n0 - n2));
}

/* xs: the vertex's field values in y order (xs[k] = x of pulse order[k]), contiguous; a plain
   pointer, i.e. private memory in a kernel, so the inner loops vectorise. */
static inline CM_REAL cm_kendall_tau_b_pairs(const CM_REAL* xs, CM_GLOBAL const int* group_start, int n, CM_LONG n2) {
  CM_LONG s = 0, n1 = 0;
  for (int j = 1; j < n; ++j) {
    const CM_REAL xj = xs[j];
    const int g = group_start[j];
    int sj = 0, tj = 0;
    /* Pulses before g have a strictly smaller y: the pair's sign is the sign of x_j - x_i. */
    for (int i = 0; i < g; ++i) {
      sj += (xj > xs[i]) - (xj < xs[i]);
      tj += (xj == xs[i]);
    }
    /* Same y: neither concordant nor discordant, but an x tie still counts in n1. */
    for (int i = g; i < j; ++i) tj += (xj == xs[i]);
    s += sj;
    n1 += tj;
  }
  return cm_kendall_from_counts(s, (CM_LONG)n * (n - 1) / 2, n1, n2);
}

/* Bottom-up merge sort of a[lo, hi) ascending, using b[lo, hi) as scratch; returns the number of
   pairs i < j with a[i] > a[j] (equal values are not swaps: the merge takes the left one first). */
static inline CM_LONG cm_kendall_merge_sort(CM_GLOBAL CM_REAL* a, CM_GLOBAL CM_REAL* b, int lo, int hi) {
  CM_LONG swaps = 0;
  CM_GLOBAL CM_REAL* src = a;
  CM_GLOBAL CM_REAL* dst = b;
  for (int w = 1; w < hi - lo; w *= 2) {
    for (int s0 = lo; s0 < hi; s0 += 2 * w) {
      const int m = cm_stats_mini(s0 + w, hi), e = cm_stats_mini(s0 + 2 * w, hi);
      int i = s0, j = m, k = s0;
      while (i < m && j < e) {
        if (src[j] < src[i]) {
          dst[k++] = src[j++];
          swaps += m - i;
        } else {
          dst[k++] = src[i++];
        }
      }
      while (i < m) dst[k++] = src[i++];
      while (j < e) dst[k++] = src[j++];
    }
    CM_GLOBAL CM_REAL* t = src;
    src = dst;
    dst = t;
  }
  if (src != a)
    for (int k = lo; k < hi; ++k) a[k] = src[k];
  return swaps;
}

/* Pairs of equal values in the sorted range a[lo, hi). */
static inline CM_LONG cm_kendall_sorted_ties(CM_GLOBAL const CM_REAL* a, int lo, int hi) {
  CM_LONG ties = 0, run = 1;
  for (int k = lo + 1; k < hi; ++k) {
    if (a[k] == a[k - 1]) {
      ties += run;
      ++run;
    } else {
      run = 1;
    }
  }
  return ties;
}

/* scratch: 2n values owned by this call (a = scratch, b = scratch + n). */
static inline CM_REAL cm_kendall_tau_b_merge(CM_GLOBAL const CM_REAL* x, CM_LONG stride, CM_GLOBAL const int* order,
                                             CM_GLOBAL const int* group_start, int n, CM_LONG n2,
                                             CM_GLOBAL CM_REAL* scratch) {
  CM_GLOBAL CM_REAL* a = scratch;
  CM_GLOBAL CM_REAL* b = scratch + n;
  for (int k = 0; k < n; ++k) a[k] = x[order[k] * stride];
  /* Knight's first step: within each group of equal y, sort by x; n3 = pairs tied in both. */
  CM_LONG n3 = 0;
  for (int k = 0; k < n;) {
    int e = k + 1;
    while (e < n && group_start[e] == k) ++e;
    if (e - k > 1) {
      cm_kendall_merge_sort(a, b, k, e);
      n3 += cm_kendall_sorted_ties(a, k, e);
    }
    k = e;
  }
  /* Now every pair i < j has y_i <= y_j, and x-ordered within equal y: a swap is exactly a
     discordant pair. */
  const CM_LONG nd = cm_kendall_merge_sort(a, b, 0, n);
  const CM_LONG n1 = cm_kendall_sorted_ties(a, 0, n);
  const CM_LONG n0 = (CM_LONG)n * (n - 1) / 2;
  /* n_c + n_d = n0 - n1 - n2 + n3 (pairs untied in both). */
  const CM_LONG s = n0 - n1 - n2 + n3 - 2 * nd;
  return cm_kendall_from_counts(s, n0, n1, n2);
}

#endif /* CM_LANES */

#endif
