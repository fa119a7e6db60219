/* Complete elliptic integrals in the cancellation-free combinations that the circular-loop field
   needs, with parameter m = k^2 and complement mc = 1 - m passed separately (mc is formed from
   distances by the caller, so it stays accurate next to the wire):
     E(m)                               complete integral of the second kind
     G(m)  = (E - (1 - m) K) / m        -> pi/4 as m -> 0
     F1(m) = ((2 - m) K - 2 E) / m^2    -> pi/16
     H(m)  = (G - E / 2) / m            -> 3 pi/32
   For m >= CM_LOOP_SERIES_M the direct forms are used with K, E from the arithmetic-geometric
   mean (Abramowitz & Stegun 17.6); below it the power series in m, whose coefficients follow from
   K = pi/2 sum kappa_j m^j, kappa_j = ((2j-1)!!/(2j)!!)^2, E = pi/2 sum kappa_j m^j / (1 - 2j)
   (A&S 17.3.11, 17.3.12):
     G  = pi/2 sum kappa_j / (2j + 2) m^j,   F1 = pi/2 sum kappa_{j+1} (j+1)/(j+2) m^j,
     H  = pi/2 sum kappa_{j+1} (1/(2j+4) + 1/(4j+2)) m^j.
   All series coefficients are positive, so summing them loses nothing; the direct forms lose at
   most a factor 1/m^2 <= 16 of the working precision. */
#ifndef CM_LOOP_ELLIPTIC_H
#define CM_LOOP_ELLIPTIC_H
#include "cm_real.h"

#define CM_LOOP_SERIES_M CM_C(0.25)
#ifdef __OPENCL_VERSION__
#define CM_LOOP_SERIES_TERMS 14 /* 0.25^14 = 4e-9, below float precision */
#define CM_UNROLL _Pragma("unroll")
#else
#define CM_UNROLL
#define CM_LOOP_SERIES_TERMS 28 /* 0.25^28 = 1.4e-17, below double precision */
#endif

typedef struct {
  CM_REAL E, G, F1, H;
} cm_loop_terms;

static inline cm_loop_terms cm_loop_terms_series(CM_REAL m) {
  CM_REAL E = CM_C(0), G = CM_C(0), F1 = CM_C(0), H = CM_C(0);
  CM_SCALAR kj = 1, kj1 = 0.25;
  CM_REAL p = CM_C(1);
  /* Unrolled on the device, so that the coefficients (scalar recurrences) are compile-time constants:
     otherwise PoCL keeps ~2 scalar divisions per term in the loop, on the same divider as the lanes'. */
  CM_UNROLL
  for (int j = 0; j < CM_LOOP_SERIES_TERMS; ++j) {
    CM_SCALAR fj = (CM_SCALAR)j;
    E += (kj / (1 - 2 * fj)) * p;
    G += (kj / (2 * fj + 2)) * p;
    F1 += (kj1 * (fj + 1) / (fj + 2)) * p;
    H += (kj1 * (1 / (2 * fj + 4) + 1 / (4 * fj + 2))) * p;
    kj = kj1;
    CM_SCALAR ratio = (2 * fj + 3) / (2 * fj + 4);
    kj1 = kj1 * ratio * ratio;
    p *= m;
  }
  cm_loop_terms t;
  t.E = (CM_PI / CM_C(2)) * E;
  t.G = (CM_PI / CM_C(2)) * G;
  t.F1 = (CM_PI / CM_C(2)) * F1;
  t.H = (CM_PI / CM_C(2)) * H;
  return t;
}

/* AGM: a_0 = 1, b_0 = sqrt(mc), c_0^2 = m; K = pi / (2 a_n), E = K (1 - sum 2^(n-1) c_n^2).
   Stops when every lane has converged (quadratic convergence: 5-8 steps down to mc ~ 1e-12). */
static inline cm_loop_terms cm_loop_terms_agm(CM_REAL m, CM_REAL mc) {
  CM_REAL a = CM_C(1), b = sqrt(mc), sum = CM_C(0.5) * m, pow2 = CM_C(0.5);
  for (int i = 0; i < 32; ++i) {
    CM_REAL c = CM_C(0.5) * (a - b);
    CM_REAL an = CM_C(0.5) * (a + b);
    b = sqrt(a * b);
    a = an;
    pow2 *= CM_C(2);
    sum += pow2 * c * c;
    if (CM_ALL(fabs(c) <= CM_C(4) * CM_EPSILON * a)) break;
  }
  cm_loop_terms t;
  CM_REAL K = CM_PI / (CM_C(2) * a);
  t.E = K * (CM_C(1) - sum);
  t.G = (t.E - mc * K) / m;
  t.F1 = (K - CM_C(2) * t.G) / m;
  t.H = (t.G - CM_C(0.5) * t.E) / m;
  return t;
}

static inline cm_loop_terms cm_loop_terms_at(CM_REAL m, CM_REAL mc) {
#ifdef CM_LANES
  /* When all lanes agree (spatially coherent points), only their form is evaluated; otherwise both,
     selected per lane (m is kept away from 0 in the AGM form of the lanes that do not use it). */
  CM_MASK small = m < CM_LOOP_SERIES_M;
  if (CM_ALL(small)) return cm_loop_terms_series(m);
  if (CM_ALL(!small)) return cm_loop_terms_agm(m, mc);
  cm_loop_terms s = cm_loop_terms_series(m);
  cm_loop_terms g = cm_loop_terms_agm(small ? CM_LOOP_SERIES_M : m, small ? CM_C(1) - CM_LOOP_SERIES_M : mc);
  cm_loop_terms t;
  t.E = small ? s.E : g.E;
  t.G = small ? s.G : g.G;
  t.F1 = small ? s.F1 : g.F1;
  t.H = small ? s.H : g.H;
  return t;
#else
  return m < CM_LOOP_SERIES_M ? cm_loop_terms_series(m) : cm_loop_terms_agm(m, mc);
#endif
}

#endif
