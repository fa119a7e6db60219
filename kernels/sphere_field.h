/* The total E in a homogeneous spherical conductor (quasi-static: primary -dA/dt plus the field of
   the surface charges), as an "effective vector potential" A_s per ampere of coil current, so that
   E = -dI/dt * A_s exactly as E = -dI/dt * A in air. Positions in mm; A_s in T*m per ampere.
   The sphere's radius does not enter: for sources outside and points inside, the total E depends
   only on the centre (the callers check that points lie inside and elements outside).

   Magnetic dipole m at p, field point r, both relative to the sphere centre: the closed form of
   [HellerVanHulsteyn1992] (Eq. 14 with the roles of source and field point of Sarvas' formula
   swapped by reciprocity; SimNIBS' analytical sphere solution uses the same form):
     a = p - r,  F = |a| (|p| |a| + p.a),
     grad F = (|a|^2/|p| + 2|a| + 2|p| + p.a/|a|) p - (|a| + 2|p| + p.a/|a|) r,
     A_s = mu0/(4 pi) / F^2 [F r x m - (m . grad F) r x p].
   Any coil (segments, rings): the Poincare-gauge form [Eaton1992] (E has no radial component in
   a spherical conductor and is divergence free, so E = -d/dt of the radial-free potential)
     A_s(r) = (integral_0^1 lambda B(c + lambda (r - c)) d lambda) x (r - c),
   integrated by composite Gauss-Legendre over the panels [0, .6], [.6, .9], [.9, 1] (8 nodes each,
   graded towards lambda = 1, where the ray is closest to the coil); docs/field-accuracy.md states
   the measured error. Branch-free like the other formula headers. */
#ifndef CM_SPHERE_FIELD_H
#define CM_SPHERE_FIELD_H
#include "cm_real.h"
#include "coil_field_sum.h"

#ifdef __OPENCL_VERSION__
#define CM_RSQRT(x) rsqrt(x)
#define CM_RECIP(x) native_recip(x)
#else
#define CM_RSQRT(x) (1.0 / sqrt(x))
#define CM_RECIP(x) (1.0 / (x))
#endif

/* r: field point minus centre (per lane); p: dipole position minus centre, |p|^2, |p|, 1/|p| and m.p
   (uniform); m: moment (A*m^2 per ampere). F r x m - (m.grad F) r x p is evaluated as one cross
   product r x (m - (m.grad F / F) p). */
static inline cm_vec3 cm_dipole_sphere_A(cm_vec3 r, cm_vec3 p, CM_REAL rp2, CM_REAL rp, CM_REAL inv_rp, CM_REAL mp,
                                         cm_vec3 m) {
  cm_vec3 av = cm_sub(p, r);
  CM_REAL a2 = cm_dot(av, av);
  CM_MASK at_dipole = a2 < CM_WIRE_EPS_MM * CM_WIRE_EPS_MM;
  CM_REAL a2s = at_dipole ? CM_C(1) : a2;
  CM_REAL inv_a = CM_RSQRT(a2s);
  CM_REAL a = a2s * inv_a;
  CM_REAL pa = rp2 - cm_dot(p, r); /* p . a */
  CM_REAL F = a * (rp * a + pa);
  CM_REAL inv_F = at_dipole ? CM_C(0) : CM_RECIP(F);
  CM_REAL t = pa * inv_a;
  CM_REAL cr = a + CM_C(2) * rp + t;
  CM_REAL cp = cr + a2s * inv_rp + a;
  CM_REAL k = (cp * mp - cr * cm_dot(m, r)) * inv_F;                           /* (m . grad F) / F */
  return cm_scale(cm_cross(r, cm_sub(m, cm_scale(p, k))), CM_C(1e-1) * inv_F); /* mu0/(4 pi) = 1e-7; 1/mm^2 = 1e6/m^2 */
}

/* The Poincare-gauge integral for the given elements (any of them; the coil sum passes segments
   and rings, tests pass dipoles too to check it against the closed form). r and c in the coil
   frame. */
static inline cm_vec3 cm_sphere_A_quadrature(cm_vec3 r, cm_vec3 c, CM_GLOBAL const CM_SCALAR* segments, int n_segments,
                                             CM_GLOBAL const CM_SCALAR* rings, int n_rings,
                                             CM_GLOBAL const CM_SCALAR* dipoles, int n_dipoles) {
  const CM_SCALAR gl_x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  const CM_SCALAR gl_w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const CM_SCALAR edges[4] = {0.0, 0.6, 0.9, 1.0};
  cm_vec3 d = cm_sub(r, c);
  cm_vec3 I = cm_zero3();
  for (int panel = 0; panel < 3; ++panel) {
    CM_SCALAR mid = (CM_SCALAR)0.5 * (edges[panel] + edges[panel + 1]);
    CM_SCALAR hw = (CM_SCALAR)0.5 * (edges[panel + 1] - edges[panel]);
    for (int k = 0; k < 8; ++k) {
      CM_SCALAR lam = mid + (k < 4 ? -hw : hw) * gl_x[k & 3];
      CM_SCALAR w = hw * gl_w[k & 3] * lam;
      cm_vec3 q = cm_add(c, cm_scale(d, (CM_REAL)lam));
      cm_vec3 B = cm_coil_field_at(q, segments, n_segments, rings, n_rings, dipoles, n_dipoles, CM_QUANTITY_B);
      I = cm_add(I, cm_scale(B, (CM_REAL)w));
    }
  }
  return cm_scale(cm_cross(I, d), CM_C(1e-3)); /* T*mm -> T*m */
}

/* The whole coil: r in the coil frame, the centre (cx, cy, cz) in the coil frame (uniform over
   lanes). Segments and rings by the quadrature, dipoles by the closed form. */
static inline cm_vec3 cm_coil_sphere_A_at(cm_vec3 r, CM_SCALAR cx, CM_SCALAR cy, CM_SCALAR cz,
                                          CM_GLOBAL const CM_SCALAR* segments, int n_segments,
                                          CM_GLOBAL const CM_SCALAR* rings, int n_rings,
                                          CM_GLOBAL const CM_SCALAR* dipoles, int n_dipoles) {
  cm_vec3 c = cm_v((CM_REAL)cx, (CM_REAL)cy, (CM_REAL)cz);
  cm_vec3 sum = cm_zero3();
  if (n_segments + n_rings > 0) sum = cm_sphere_A_quadrature(r, c, segments, n_segments, rings, n_rings, dipoles, 0);
  cm_vec3 rc = cm_sub(r, c);
  for (int i = 0; i < n_dipoles; ++i) {
    CM_GLOBAL const CM_SCALAR* e = dipoles + i * CM_ELEMENT_STRIDE;
    CM_SCALAR px = e[CM_DIP_PX] - cx, py = e[CM_DIP_PY] - cy, pz = e[CM_DIP_PZ] - cz;
    CM_SCALAR mx = e[CM_DIP_MX], my = e[CM_DIP_MY], mz = e[CM_DIP_MZ];
    /* uniform: once per element, not per lane */
    CM_SCALAR rp2 = px * px + py * py + pz * pz, rp = sqrt(rp2), inv_rp = (CM_SCALAR)1 / rp;
    CM_SCALAR mp = mx * px + my * py + mz * pz;
    sum = cm_add(sum, cm_dipole_sphere_A(rc, cm_v((CM_REAL)px, (CM_REAL)py, (CM_REAL)pz), (CM_REAL)rp2, (CM_REAL)rp,
                                         (CM_REAL)inv_rp, (CM_REAL)mp, cm_v((CM_REAL)mx, (CM_REAL)my, (CM_REAL)mz)));
  }
  return sum;
}

#endif
