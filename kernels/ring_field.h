/* Exact vector potential and flux density of a circular current loop (radius a, centre c, unit
   normal n, weight w in ampere-turns per ampere). Classical closed forms (Smythe, Static and
   Dynamic Electricity, 3rd ed., 7.10; Jackson 5.37) rewritten with the cancellation-free terms of
   loop_elliptic.h. With z = n.(r - c), r_perp the part of r - c normal to n, rho = |r_perp|,
   D^2 = (a + rho)^2 + z^2, Q^2 = (a - rho)^2 + z^2, m = 4 a rho / D^2, mc = Q^2 / D^2:
     A       = mu0 w / pi * 4 a^2 F1(m) / D^3 * (n x r_perp)
     B_z     = mu0 w / pi * a ((a + rho) E(m) - 2 rho G(m)) / (D Q^2)
     B_perp  = mu0 w / pi * 8 a^2 z H(m) / (D^3 Q^2) * r_perp
   None divides by rho, so the axis needs no special case. Units: mm in, A in T*m and B in T per
   ampere; mu0/pi = 4e-7, times 1e3 for the 1/mm of B. */
#ifndef CM_RING_FIELD_H
#define CM_RING_FIELD_H
#include "cm_real.h"
#include "loop_elliptic.h"

typedef struct {
  cm_vec3 n, rperp;
  CM_REAL z, rho, D2, D, Q2; /* Q2 is replaced by 1 on the wire, where on_wire masks the result */
  CM_MASK on_wire;
} cm_ring_geometry;

static inline cm_ring_geometry cm_ring_geometry_at(cm_vec3 r, cm_vec3 c, cm_vec3 n, CM_REAL a) {
  cm_ring_geometry g;
  cm_vec3 d = cm_sub(r, c);
  g.n = n;
  g.z = cm_dot(d, n);
  g.rperp = cm_sub(d, cm_scale(n, g.z));
  g.rho = sqrt(cm_dot(g.rperp, g.rperp));
  CM_REAL ap = a + g.rho, am = a - g.rho;
  g.D2 = ap * ap + g.z * g.z;
  g.D = sqrt(g.D2);
  g.Q2 = am * am + g.z * g.z;
  g.on_wire = g.Q2 < CM_WIRE_EPS_MM * CM_WIRE_EPS_MM;
  g.Q2 = g.on_wire ? CM_C(1) : g.Q2;
  return g;
}

/* Branch-free: points on the wire (Q < 1e-6 mm) are masked to zero, not returned early. */
static inline cm_vec3 cm_ring_A(cm_vec3 r, cm_vec3 c, cm_vec3 n, CM_REAL a, CM_REAL w) {
  cm_ring_geometry g = cm_ring_geometry_at(r, c, n, a);
  cm_loop_terms t = cm_loop_terms_at(CM_C(4) * a * g.rho / g.D2, g.Q2 / g.D2);
  CM_REAL f = g.on_wire ? CM_C(0) : CM_C(16e-7) * w * a * a * t.F1 / (g.D2 * g.D);
  return cm_scale(cm_cross(g.n, g.rperp), f);
}

static inline cm_vec3 cm_ring_B(cm_vec3 r, cm_vec3 c, cm_vec3 n, CM_REAL a, CM_REAL w) {
  cm_ring_geometry g = cm_ring_geometry_at(r, c, n, a);
  cm_loop_terms t = cm_loop_terms_at(CM_C(4) * a * g.rho / g.D2, g.Q2 / g.D2);
  CM_REAL bz = CM_C(4e-4) * w * a * ((a + g.rho) * t.E - CM_C(2) * g.rho * t.G) / (g.D * g.Q2);
  CM_REAL bp = CM_C(32e-4) * w * a * a * g.z * t.H / (g.D2 * g.D * g.Q2);
  bz = g.on_wire ? CM_C(0) : bz;
  bp = g.on_wire ? CM_C(0) : bp;
  return cm_add(cm_scale(g.n, bz), cm_scale(g.rperp, bp));
}

#endif
