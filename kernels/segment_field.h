/* Exact vector potential and flux density of a straight current filament from a to b.
   Source: J. D. Hanson and S. P. Hirshman, "Compact expressions for the Biot-Savart fields of a
   filamentary segment", Phys. Plasmas 9, 4410 (2002), Eqs. (5) and (8):
     A = mu0 w / (4 pi) * u * ln((R1 + R2 + L) / (R1 + R2 - L))
     B = mu0 w / (4 pi) * (d1 x d2) (R1 + R2) / (R1 R2 (R1 R2 + d1.d2))
   with d1 = r - a, d2 = r - b, R1 = |d1|, R2 = |d2|, L = |b - a|, u = (b - a) / L.
   S = R1 R2 + d1.d2 cancels next to the wire; it is evaluated as |d1 x d2|^2 / (R1 R2 - d1.d2)
   there. With R1 + R2 - L = 2 S / (R1 + R2 + L) the logarithm is ln(1 + L (R1 + R2 + L) / S),
   evaluated as a log1p (cm_segment_log_ratio) so that short segments seen from far away (ratio near
   1) keep full relative precision in float as well. Units: r, a, b in mm; A in T*m and B in T, per ampere of coil
   current. */
#ifndef CM_SEGMENT_FIELD_H
#define CM_SEGMENT_FIELD_H
#include "cm_real.h"

typedef struct {
  cm_vec3 d1, d2;
  CM_REAL R1, R2;
  CM_SCALAR L; /* |b - a|, uniform over the lanes (element data) */
  /* S = R1 R2 + d1.d2 = S_num / S_den: the near-wire form |d1 x d2|^2 / (R1 R2 - d1.d2) is kept as a
     fraction so that A needs a single division per element. */
  CM_REAL S_num, S_den;
  CM_MASK on_wire;
} cm_segment_geometry;

/* d1 = r - a and R1 = |d1| are passed in so that consecutive segments of a polyline reuse the
   previous segment's d2 and R2 (one square root per segment instead of two); L = |b - a| is
   precomputed by the coil packer. */
static inline cm_segment_geometry cm_segment_geometry_chained(cm_vec3 d1, CM_REAL R1, cm_vec3 r, cm_vec3 b,
                                                              CM_SCALAR L) {
  cm_segment_geometry g;
  g.d1 = d1;
  g.d2 = cm_sub(r, b);
  g.R1 = R1;
  g.R2 = sqrt(cm_dot(g.d2, g.d2));
  g.L = L;
  CM_REAL q = cm_dot(g.d1, g.d2);
  CM_REAL P = g.R1 * g.R2;
  /* Masks are combined with | (not ||), which keeps vector masks in registers instead of packing
     them to bytes; R1 < R2 ? R1 : R2 rather than fmin, whose NaN rule costs a compare and a blend. */
  CM_MASK at_end = (g.R1 < g.R2 ? g.R1 : g.R2) < CM_WIRE_EPS_MM;
  CM_MASK far_side = q >= CM_C(0);
  if (CM_ALL(far_side)) {
    /* The angle a-r-b is at most 90 degrees in every lane (always for points farther from the
       segment than its length): S = R1 R2 + d1.d2 has no cancellation. */
    g.S_num = P + q;
    g.S_den = CM_C(1);
    g.on_wire = at_end;
  } else {
    cm_vec3 x = cm_cross(g.d1, g.d2);
    CM_REAL c = cm_dot(x, x); /* = L^2 * (distance to the line)^2 */
    g.S_num = far_side ? P + q : c;
    g.S_den = far_side ? CM_C(1) : P - q;
    /* On the wire: at an end point, or on the segment itself (near side, distance to the line below
       the radius). A degenerate segment (L = 0) needs no mask: its factors below are zero. */
    CM_MASK near_line = c < CM_WIRE_EPS_MM * CM_WIRE_EPS_MM * (CM_REAL)(L * L);
    g.on_wire = at_end | (near_line & ~far_side);
  }
  return g;
}

static inline cm_segment_geometry cm_segment_geometry_at(cm_vec3 r, cm_vec3 a, cm_vec3 b, CM_SCALAR L) {
  cm_vec3 d1 = cm_sub(r, a);
  return cm_segment_geometry_chained(d1, sqrt(cm_dot(d1, d1)), r, b, L);
}

/* 1e-7 w (b - a) / L, the segment's uniform factor of A (zero for a degenerate segment, L = 0). */
static inline cm_vec3 cm_segment_A_factor(CM_SCALAR ax, CM_SCALAR ay, CM_SCALAR az, CM_SCALAR bx, CM_SCALAR by,
                                          CM_SCALAR bz, CM_SCALAR w, CM_SCALAR L) {
  CM_SCALAR k = L > 0 ? (CM_SCALAR)(1e-7) * w / L : (CM_SCALAR)(0);
  return cm_v((CM_REAL)((bx - ax) * k), (CM_REAL)((by - ay) * k), (CM_REAL)((bz - az) * k));
}

/* ln(1 + num / den) for num >= 0, den > 0. On the device, where every lane has s = num / (2 den +
   num) < 0.2 (the segment seen from farther than about twice its length), as 2 atanh(s) =
   2 (s + s^3/3 + ... + s^11/11) (the identity ln(1 + x) = 2 atanh(x / (2 + x)); the omitted terms are
   below s^12 / 13 = 3e-10 of the sum): one division and 7 multiply-adds instead of cm_log1p's
   ~20 operations. */
static inline CM_REAL cm_segment_log_ratio(CM_REAL num, CM_REAL den) {
#ifdef __OPENCL_VERSION__
  CM_REAL s = num / (den + den + num);
  if (CM_ALL(s < CM_C(0.2))) {
    CM_REAL w = s * s;
    CM_REAL p = fma(w, CM_C(2.0 / 11.0), CM_C(2.0 / 9.0));
    p = fma(w, p, CM_C(2.0 / 7.0));
    p = fma(w, p, CM_C(2.0 / 5.0));
    p = fma(w, p, CM_C(2.0 / 3.0));
    p = fma(w, p, CM_C(2.0));
    return s * p;
  }
#endif
  return cm_log1p(num / den);
}

/* Far from the segment: with s = L / (R1 + R2), ln((R1 + R2 + L) / (R1 + R2 - L)) = 2 atanh(s) (the
   logarithm of [HansonHirshman2002] Eq. (5), divided through by R1 + R2), and for s < CM_SEGMENT_FAR_S
   = 0.16 (R1 + R2 > 6.25 L: the point is farther than about 2.6 L from the segment) the series
   2 (s + s^3/3 + s^5/5 + s^7/7) has a relative truncation error of about s^8 / 9 (1 + s^2), below 5e-8,
   under float's half ulp. Returns that logarithm divided by L, (2 + 2/3 s^2 + 2/5 s^4 + 2/7 s^6) / (R1 + R2) (one
   division, no cancellation), so that the segment's A is f times it with f = 1e-7 w (b - a)
   (CM_SEG_FX); far: s < CM_SEGMENT_FAR_S (false for NaN, for on-wire and near points: those need
   cm_segment_A_from). Inputs R1 = |r - a|, R2 = |r - b| (mm), L = |b - a| (mm); result in 1/mm. */
#define CM_SEGMENT_FAR_S 0.16
typedef struct {
  CM_REAL per_length;
  CM_MASK far;
} cm_segment_far_log;

static inline cm_segment_far_log cm_segment_far_log_ratio_per_length(CM_REAL R1, CM_REAL R2, CM_SCALAR L) {
  cm_segment_far_log out;
  CM_REAL inv = CM_C(1) / (R1 + R2);
  CM_REAL s = (CM_REAL)(L)*inv;
  out.far = s < CM_C(CM_SEGMENT_FAR_S);
  CM_REAL w = s * s;
  CM_REAL p = fma(w, CM_C(2.0 / 7.0), CM_C(2.0 / 5.0));
  p = fma(w, p, CM_C(2.0 / 3.0));
  p = fma(w, p, CM_C(2.0));
  out.per_length = p * inv;
  return out;
}

/* A in T*m per ampere of the segment with geometry g and factor cm_segment_A_factor. Branch-free
   per lane (the on-wire case is masked, not returned early) so that OpenCL compilers vectorise the
   loop over points. */
static inline cm_vec3 cm_segment_A_from(cm_segment_geometry g, cm_vec3 factor) {
  CM_SCALAR Ls = g.L > 0 ? g.L : (CM_SCALAR)(1);
  CM_REAL num = (CM_REAL)(Ls) * (g.R1 + g.R2 + (CM_REAL)(Ls)) * g.S_den;
  CM_REAL den = g.on_wire ? CM_C(1) : g.S_num;
  CM_REAL lnratio = cm_segment_log_ratio(num, den);
  return cm_scale(factor, g.on_wire ? CM_C(0) : lnratio);
}

/* B in T per ampere (lengths in mm, hence the factor 1e3 against SI); w = ampere-turns per ampere. */
static inline cm_vec3 cm_segment_B_from(cm_segment_geometry g, CM_SCALAR w) {
  CM_REAL num = g.on_wire ? CM_C(0) : CM_C(1e-4) * (CM_REAL)(w) * (g.R1 + g.R2) * g.S_den;
  CM_REAL den = g.on_wire ? CM_C(1) : g.R1 * g.R2 * g.S_num;
  return cm_scale(cm_cross(g.d1, g.d2), num / den);
}

#ifndef CM_LANES
/* One segment at one point (host tests and references). */
static inline CM_SCALAR cm_segment_length(cm_vec3 a, cm_vec3 b) {
  cm_vec3 ab = cm_sub(b, a);
  return sqrt(cm_dot(ab, ab));
}

static inline cm_vec3 cm_segment_A(cm_vec3 r, cm_vec3 a, cm_vec3 b, CM_REAL w) {
  CM_SCALAR L = cm_segment_length(a, b);
  return cm_segment_A_from(cm_segment_geometry_at(r, a, b, L), cm_segment_A_factor(a.x, a.y, a.z, b.x, b.y, b.z, w, L));
}

static inline cm_vec3 cm_segment_B(cm_vec3 r, cm_vec3 a, cm_vec3 b, CM_REAL w) {
  return cm_segment_B_from(cm_segment_geometry_at(r, a, b, cm_segment_length(a, b)), w);
}
#endif

#endif
