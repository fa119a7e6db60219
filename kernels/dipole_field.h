/* Point magnetic dipole m at p (Jackson, Classical Electrodynamics, 3rd ed., Eqs. 5.55, 5.56):
     A = mu0/(4 pi) m x d / |d|^3,   B = mu0/(4 pi) (3 d (m.d) / |d|^2 - m) / |d|^3,  d = r - p.
   Units: r, p in mm, m in A*m^2 per ampere of coil current (as SimNIBS .ccd files);
   A in T*m, B in T. The mm->m conversion gives the factors 1e-7 * 1e6 and 1e-7 * 1e9. */
#ifndef CM_DIPOLE_FIELD_H
#define CM_DIPOLE_FIELD_H
#include "cm_real.h"

/* The factor of A = f (m x d): f = 1e-1 / |d|^3 (1/mm^3, with the units above), from d2 = |d|^2 in
   mm^2. Branch-free: at the dipole d2 is replaced by infinity, which makes f exactly 0 (one select). */
static inline CM_REAL cm_dipole_A_factor(CM_REAL d2) {
  CM_REAL d2s = d2 < CM_WIRE_EPS_MM * CM_WIRE_EPS_MM ? CM_C(INFINITY) : d2;
  return CM_C(1e-1) / (d2s * sqrt(d2s));
}

static inline cm_vec3 cm_dipole_A(cm_vec3 r, cm_vec3 p, cm_vec3 m) {
  cm_vec3 d = cm_sub(r, p);
  return cm_scale(cm_cross(m, d), cm_dipole_A_factor(cm_dot(d, d)));
}

static inline cm_vec3 cm_dipole_B(cm_vec3 r, cm_vec3 p, cm_vec3 m) {
  cm_vec3 d = cm_sub(r, p);
  CM_REAL d2 = cm_dot(d, d);
  CM_MASK at_dipole = d2 < CM_WIRE_EPS_MM * CM_WIRE_EPS_MM;
  CM_REAL d2s = at_dipole ? CM_C(1) : d2;
  cm_vec3 t = cm_sub(cm_scale(d, CM_C(3) * cm_dot(m, d) / d2s), m);
  return cm_scale(t, at_dipole ? CM_C(0) : CM_C(1e2) / (d2s * sqrt(d2s)));
}

#endif
