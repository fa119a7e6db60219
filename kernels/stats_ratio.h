/* Correlation ratio eta(Y|X) of the responses y given one vertex's field values x, by [Matthaeus2008]'s
   hybrid Parzen formula (Eq. 4.14, appendix A.3, Eq. A.11):
     1 - eta = (sum y_j^2 - sum_i m_i^2) / (sum y_j^2 - (sum y_j)^2 / n),
     m_i = sum_j y_j g_j(x_i) / sum_j g_j(x_i)    (Nadaraya-Watson estimate of E(Y | X = x_i)),
   g_j a Gaussian centred at x_j with sigma = 10 (x_max - x_min) / n (§4.5.3; the normalisation of
   g cancels). Evaluated in the algebraically equal, cancellation-free form
     eta = (sum_i m'_i^2 + 2 mean(y) sum_i m'_i) / syy,  m'_i = m_i - mean(y) (the same estimator on yc),
   with yc = y - mean(y), syy = sum yc^2 from the host. O(n^2) Gaussians. Constant x gives 0.
   Not clamped: the estimator can leave [0, 1] by a little for very rough data (see docs/statistics.md). */
#ifndef CM_STATS_RATIO_H
#define CM_STATS_RATIO_H

#include "stats_common.h"

#define CM_RATIO_SIGMA_FACTOR CM_C(10)

static inline CM_REAL cm_correlation_ratio(CM_GLOBAL const CM_REAL* x, CM_LONG stride, CM_GLOBAL const CM_REAL* yc,
                                           CM_REAL ymean, CM_REAL syy, int n) {
  CM_REAL lo, hi;
  cm_stats_range(x, stride, n, &lo, &hi);
  if (!(hi > lo) || !(syy > CM_C(0))) return CM_C(0);
  const CM_REAL sigma = CM_RATIO_SIGMA_FACTOR * (hi - lo) / (CM_REAL)n;
  const CM_REAL c = CM_C(-0.5) / (sigma * sigma);
  CM_REAL sum_m2 = CM_C(0), sum_m = CM_C(0);
  for (int i = 0; i < n; ++i) {
    const CM_REAL xi = x[i * stride];
    CM_REAL num = CM_C(0), den = CM_C(0);
    for (int j = 0; j < n; ++j) {
      const CM_REAL d = xi - x[j * stride];
      const CM_REAL g = exp(c * d * d);
      num += g * yc[j];
      den += g;
    }
    const CM_REAL m = num / den; /* den >= 1: the j = i term */
    sum_m2 += m * m;
    sum_m += m;
  }
  return (sum_m2 + CM_C(2) * ymean * sum_m) / syy;
}

#endif
