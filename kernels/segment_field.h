/* Exact vector potential and flux density of a straight current filament from a to b.
   Source: J. D. Hanson and S. P. Hirshman, "Compact expressions for the Biot-Savart fields of a
   filamentary segment", Phys. Plasmas 9, 4410 (2002), Eqs. (5) and (8):
     A = mu0 w / (4 pi) * u * ln((R1 + R2 + L) / (R1 + R2 - L))
     B = mu0 w / (4 pi) * (d1 x d2) (R1 + R2) / (R1 R2 (R1 R2 + d1.d2))
   with d1 = r - a, d2 = r - b, R1 = |d1|, R2 = |d2|, L = |b - a|, u = (b - a) / L.
   S = R1 R2 + d1.d2 cancels next to the wire; it is evaluated as |d1 x d2|^2 / (R1 R2 - d1.d2)
   there. With R1 + R2 - L = 2 S / (R1 + R2 + L) the logarithm is ln(1 + L (R1 + R2 + L) / S),
   evaluated with cm_log1p so that short segments seen from far away (ratio near 1) keep full
   relative precision in float as well. Units: r, a, b in mm; A in T*m and B in T, per ampere of coil current. */
#ifndef CM_SEGMENT_FIELD_H
#define CM_SEGMENT_FIELD_H
#include "cm_real.h"

typedef struct {
  cm_vec3 d1, d2, d1xd2;
  CM_REAL R1, R2, L;
  /* S = R1 R2 + d1.d2 = S_num / S_den: the near-wire form |d1 x d2|^2 / (R1 R2 - d1.d2) is kept as a
     fraction so that A needs a single division per element. */
  CM_REAL S_num, S_den;
  CM_MASK on_wire;
} cm_segment_geometry;

/* d1 = r - a and R1 = |d1| are passed in so that consecutive segments of a polyline reuse the
   previous segment's d2 and R2 (one square root per segment instead of two); L = |b - a| is
   precomputed by the coil packer. */
static inline cm_segment_geometry cm_segment_geometry_chained(cm_vec3 d1, CM_REAL R1, cm_vec3 r, cm_vec3 b, CM_REAL L) {
  cm_segment_geometry g;
  g.d1 = d1;
  g.d2 = cm_sub(r, b);
  g.d1xd2 = cm_cross(g.d1, g.d2);
  g.R1 = R1;
  g.R2 = sqrt(cm_dot(g.d2, g.d2));
  g.L = L;
  CM_REAL q = cm_dot(g.d1, g.d2);
  CM_REAL c = cm_dot(g.d1xd2, g.d1xd2); /* = L^2 * (distance to the line)^2 */
  CM_REAL P = g.R1 * g.R2;
  CM_MASK far_side = q >= CM_C(0);
  g.S_num = far_side ? P + q : c;
  g.S_den = far_side ? CM_C(1) : P - q;
  g.on_wire = g.R1 < CM_WIRE_EPS_MM || g.R2 < CM_WIRE_EPS_MM || L <= CM_C(0) ||
              (!far_side && c < CM_WIRE_EPS_MM * CM_WIRE_EPS_MM * L * L);
  return g;
}

static inline cm_segment_geometry cm_segment_geometry_at(cm_vec3 r, cm_vec3 a, cm_vec3 b, CM_REAL L) {
  cm_vec3 d1 = cm_sub(r, a);
  return cm_segment_geometry_chained(d1, sqrt(cm_dot(d1, d1)), r, b, L);
}

static inline CM_REAL cm_segment_length(cm_vec3 a, cm_vec3 b) {
  cm_vec3 ab = cm_sub(b, a);
  return sqrt(cm_dot(ab, ab));
}

/* A in T*m per ampere of the segment a -> b with geometry g; w = ampere-turns per ampere of coil
   current. Branch-free (the on-wire case is masked, not returned early) so that OpenCL compilers
   vectorise the loop over points. */
static inline cm_vec3 cm_segment_A_from(cm_segment_geometry g, cm_vec3 a, cm_vec3 b, CM_REAL w) {
  CM_REAL Ls = g.L > CM_C(0) ? g.L : CM_C(1);
  CM_REAL num = Ls * (g.R1 + g.R2 + Ls) * g.S_den;
  CM_REAL den = g.on_wire ? CM_C(1) : g.S_num;
  CM_REAL lnratio = cm_log1p(num / den);
  return cm_scale(cm_sub(b, a), g.on_wire ? CM_C(0) : CM_C(1e-7) * w / Ls * lnratio);
}

/* B in T per ampere (lengths in mm, hence the factor 1e3 against SI). */
static inline cm_vec3 cm_segment_B_from(cm_segment_geometry g, CM_REAL w) {
  CM_REAL num = g.on_wire ? CM_C(0) : CM_C(1e-4) * w * (g.R1 + g.R2) * g.S_den;
  CM_REAL den = g.on_wire ? CM_C(1) : g.R1 * g.R2 * g.S_num;
  return cm_scale(g.d1xd2, num / den);
}

static inline cm_vec3 cm_segment_A(cm_vec3 r, cm_vec3 a, cm_vec3 b, CM_REAL w) {
  return cm_segment_A_from(cm_segment_geometry_at(r, a, b, cm_segment_length(a, b)), a, b, w);
}

static inline cm_vec3 cm_segment_B(cm_vec3 r, cm_vec3 a, cm_vec3 b, CM_REAL w) {
  return cm_segment_B_from(cm_segment_geometry_at(r, a, b, cm_segment_length(a, b)), w);
}

#endif
