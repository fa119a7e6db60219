/* Normalised mutual information of one vertex's field values x and the responses y by binning
   ([Matthaeus2008] Eqs 4.5-4.8): I = H(X) + H(Y) - H(X,Y), NMI = I / min(H(X), H(Y)), 0/0 := 0.
   Bins: k equal-width bins over [min, max] of each variable, sample -> floor((v - min) k / (max - min)),
   the maximum into the last bin (numpy.histogram's convention), k by Sturges' rule
   k = ceil(log2 n) + 1 (numpy's 'sturges'), the same k for x and y.
   y enters through its host preprocessing: bin_order lists the pulses grouped by y bin, bin_start[b]
   (b = 0..ky) the offsets of the groups, hy = H(Y) (natural log). Constant x gives 0. */
#ifndef CM_STATS_NMI_H
#define CM_STATS_NMI_H

#include "stats_common.h"

/* Sturges' k stays below this for any n < 2^63. */
#define CM_NMI_MAX_BINS 64

static inline int cm_nmi_bin(CM_REAL v, CM_REAL lo, CM_REAL range, int k) {
  const int b = (int)((v - lo) * (CM_REAL)k / range);
  return b < k ? (b < 0 ? 0 : b) : k - 1;
}

/* sum over counts c of c log c (natural log); 0 log 0 = 0. */
static inline CM_REAL cm_nmi_clogc(int c) { return c > 1 ? (CM_REAL)c * log((CM_REAL)c) : CM_C(0); }

static inline CM_REAL cm_nmi(CM_GLOBAL const CM_REAL* x, CM_LONG stride, CM_GLOBAL const int* bin_order,
                             CM_GLOBAL const int* bin_start, int ky, int kx, CM_REAL hy, int n) {
  CM_REAL lo, hi;
  cm_stats_range(x, stride, n, &lo, &hi);
  if (!(hi > lo) || !(hy > CM_C(0))) return CM_C(0);
  const CM_REAL range = hi - lo;
  int cx[CM_NMI_MAX_BINS], cj[CM_NMI_MAX_BINS];
  for (int b = 0; b < kx; ++b) cx[b] = 0;
  CM_REAL joint = CM_C(0);
  for (int g = 0; g < ky; ++g) {
    for (int b = 0; b < kx; ++b) cj[b] = 0;
    for (int k = bin_start[g]; k < bin_start[g + 1]; ++k) ++cj[cm_nmi_bin(x[bin_order[k] * stride], lo, range, kx)];
    for (int b = 0; b < kx; ++b) {
      joint += cm_nmi_clogc(cj[b]);
      cx[b] += cj[b];
    }
  }
  CM_REAL marginal = CM_C(0);
  for (int b = 0; b < kx; ++b) marginal += cm_nmi_clogc(cx[b]);
  const CM_REAL logn = log((CM_REAL)n);
  /* H = log n - (1/n) sum c log c */
  const CM_REAL hx = logn - marginal / (CM_REAL)n;
  const CM_REAL hxy = logn - joint / (CM_REAL)n;
  const CM_REAL h_min = hx < hy ? hx : hy;
  if (!(h_min > CM_C(0))) return CM_C(0);
  return (hx + hy - hxy) / h_min;
}

#endif
