/* cm_kendall_tau_b_pairs (stats_kendall.h) lane-wise, OpenCL only: CM_KENDALL_LANES vertices, one per
   vector lane, whose values are in private vectors in y order; every lane counts the same pairs as
   the scalar function, with the same float comparisons (vector comparisons give -1 for true).
   Used by the pair kernels of stats_map.cl and by grid_kendall_map.cl. */
#ifndef CM_STATS_KENDALL_LANES_H
#define CM_STATS_KENDALL_LANES_H
#include "stats_kendall.h"

/* Vectors of CM_KENDALL_LANES (stats_kendall.h) elements. */
#define cm_floatL float16
#define cm_intL int16
#define cm_vloadL vload16
#define cm_vstoreL vstore16
#define cm_convert_floatL convert_float16

/* cm_kendall_tau_b_pairs lane-wise over xs[0 .. n) in y order; |tau| when take_abs. Without NaN
   (the usual case, checked first) a pair before j's y group needs two compares, not three: its
   x tie count is the rest, (pairs before the groups) - #(x_j < x_i) - #(x_j > x_i). A NaN is
   neither less, greater nor equal, so with a NaN in any lane the pairs are counted as the scalar
   function does (three compares); the counts, hence tau, are the same either way. */
static inline cm_floatL kendall_pairs_lanes(const cm_floatL* xs, __global const int* group_start, int n, long n2,
                                            int take_abs) {
  cm_intL s = (cm_intL)(0), t = (cm_intL)(0);
  cm_intL nan = (cm_intL)(0);
  for (int k = 0; k < n; ++k) nan |= isnan(xs[k]);
  if (any(nan)) {
    for (int j = 1; j < n; ++j) {
      const cm_floatL xj = xs[j];
      const int g = group_start[j];
      for (int i = 0; i < g; ++i) {
        s += (xj < xs[i]) - (xj > xs[i]);
        t -= (xj == xs[i]);
      }
      for (int i = g; i < j; ++i) t -= (xj == xs[i]);
    }
  } else {
    /* Vector comparisons give -1 for true: lt = -#(x_j < x_i), gt = -#(x_j > x_i). */
    cm_intL lt = (cm_intL)(0), gt = (cm_intL)(0);
    int before = 0; /* pairs (i, j) with i before j's y group */
    for (int j = 1; j < n; ++j) {
      const cm_floatL xj = xs[j];
      const int g = group_start[j];
      before += g;
      for (int i = 0; i < g; ++i) {
        lt += xj < xs[i];
        gt += xj > xs[i];
      }
      for (int i = g; i < j; ++i) t -= (xj == xs[i]);
    }
    s = lt - gt;
    t += (cm_intL)(before) + lt + gt;
  }
  const int n0 = n * (n - 1) / 2;
  const cm_floatL den = sqrt(cm_convert_floatL((cm_intL)(n0)-t) * (float)(n0 - n2));
  cm_floatL tau = select(cm_convert_floatL(s) / den, (cm_floatL)(0.0f), t >= (cm_intL)(n0));
  return take_abs ? fabs(tau) : tau;
}

#endif
