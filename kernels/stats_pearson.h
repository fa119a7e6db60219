/* Pearson's correlation coefficient rho of one vertex's field values x and the responses y
   ([Matthaeus2008] Eq. 4.4): rho = sum (x - mean x)(y - mean y) / sqrt(sum (x - mean x)^2 sum (y - mean y)^2).
   yc = y - mean y and syy = sum yc^2 are per-muscle constants prepared on the host. Two passes over
   x (mean, then centred sums) keep float accuracy at large mean fields. Constant x gives 0. */
#ifndef CM_STATS_PEARSON_H
#define CM_STATS_PEARSON_H

#include "stats_common.h"

static inline CM_REAL cm_pearson(CM_GLOBAL const CM_REAL* x, CM_LONG stride, CM_GLOBAL const CM_REAL* yc, CM_REAL syy,
                                 int n) {
  CM_REAL lo, hi, sum = CM_C(0);
  cm_stats_range(x, stride, n, &lo, &hi);
  if (!(hi > lo)) return CM_C(0);
  for (int k = 0; k < n; ++k) sum += x[k * stride];
  const CM_REAL mean = sum / (CM_REAL)n;
  CM_REAL sxx = CM_C(0), sxy = CM_C(0);
  for (int k = 0; k < n; ++k) {
    const CM_REAL d = x[k * stride] - mean;
    sxx += d * d;
    sxy += d * yc[k];
  }
  if (!(sxx > CM_C(0)) || !(syy > CM_C(0))) return CM_C(0);
  return sxy / sqrt(sxx * syy);
}

#endif
