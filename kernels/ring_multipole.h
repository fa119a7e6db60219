/* Far field of a group of coaxial circular loops (the concentric windings of one wing: common centre c
   and unit normal n, radii a_k, weights w_k) by its exterior multipole expansion. With the spherical
   coordinates (r, theta) of d = r - c about n, x = cos theta = z / r, r_perp the part of d normal to n,
   the Green's function 1/|r - r'| expanded in Legendre functions with the addition theorem
   ([Jackson1999] sections 3.6 and 5.5, the circular loop; only m = 1 survives the integral over the
   loop's azimuth) gives for r > a_max = max_k a_k
     A = mu0/2 (n x r_perp) / r  sum_n c_n S_n u^(2n+2) P'_(2n+1)(x),   u = a_max / r,
     c_n = P^1_(2n+1)(0) / ((2n+1)(2n+2)),  P^1_(2n+1)(0) = (-1)^n (2n+1)!! / (2^n n!),
     S_n = sum_k w_k (a_k / a_max)^(2n+2),
   (n = 0: the dipole term, mu0 m sin(theta) / (4 pi r^2) with m = pi sum_k w_k a_k^2). The host folds
   mu0/2 c_n S_n into one moment M_n per group; the kernel runs the recurrence of the scaled functions
   p_l = u^(l+1) P'_l(x):  p_(l+1) = (2l+1)/l (x u) p_l - (l+1)/l u^2 p_(l-1),  p_0 = 0, p_1 = u^2.
   Truncation: |P'_l| <= l(l+1)/2, so term n is at most T_n = mu0/4 |P^1_(2n+1)(0)| W_n u^(2n+2)
   (W_n = sum_k |w_k| (a_k/a_max)^(2n+2)); the sum stops once 3 T_(n+1) <= CM_EPSILON / 2 * T_0 on
   every lane (T_(j+1) / T_j <= 5/4 u^2 <= 5/9 for j >= 1, so the whole tail is below 3 T_(n+1)). Used
   for r >= CM_RING_FAR_RATIO a_max, where at most CM_RING_MOMENTS terms reach that bound in double (~24
   in float); nearer points get every ring's closed form (ring_field.h). The bound is relative to T_0,
   the dipole term of the group with |w_k|: for windings of one sense, the group's field.
   Units as ring_field.h: mm in, A in T*m per ampere. */
#ifndef CM_RING_MULTIPOLE_H
#define CM_RING_MULTIPOLE_H
#include "cm_real.h"
#include "coil_field_sum.h"
#include "coil_layout.h"
#include "ring_field.h"

#define CM_RING_FAR_RATIO 1.5 /* far: |r - c| >= 1.5 a_max, u^2 <= 4/9 */
#define CM_RING_MOMENTS 60    /* double needs ~50 terms at u^2 = 4/9 */

/* A group: centre, normal, a_max, its rings (first index and count, in the grouped ring array), then
   per term n < CM_RING_MOMENTS six reals: the moment M_n (T*m per ampere), the stopping bound
   b_n = 3 |P^1_(2n+3)(0)| W_(n+1) / W_0, and the recurrence's factors for l = 2n+1 and l = 2n+2,
   (2l+1)/l and (l+1)/l (tabulated: a division per step would cost more than the step). */
#define CM_GROUP_CX 0
#define CM_GROUP_NX 3
#define CM_GROUP_AMAX 6
#define CM_GROUP_FIRST 7
#define CM_GROUP_COUNT 8
#define CM_GROUP_TERMS 9
#define CM_GROUP_TERM_STRIDE 6
#define CM_GROUP_STRIDE (CM_GROUP_TERMS + CM_GROUP_TERM_STRIDE * CM_RING_MOMENTS)

/* The multipole sum of group g at d = r - c (coil frame, mm); z = d.n, r2 = |d|^2 > 0. */
static inline cm_vec3 cm_ring_group_far_A(CM_GLOBAL const CM_SCALAR* g, cm_vec3 d, cm_vec3 n, CM_REAL z, CM_REAL r2) {
  const CM_REAL amax = (CM_REAL)(g[CM_GROUP_AMAX]);
  const CM_REAL inv_r2 = CM_C(1) / r2;
  const CM_REAL u2 = amax * amax * inv_r2, xu = amax * z * inv_r2;
  CM_REAL p_prev = CM_C(0), p = u2, pw = u2, sum = CM_C(0); /* p = p_(2n+1), p_prev = p_(2n) */
  for (int k = 0; k < CM_RING_MOMENTS; ++k) {
    CM_GLOBAL const CM_SCALAR* t = g + CM_GROUP_TERMS + CM_GROUP_TERM_STRIDE * k;
    sum += (CM_REAL)(t[0]) * p;
    if (CM_ALL((CM_REAL)(t[1]) * pw <= CM_C(0.5) * CM_EPSILON)) break;
    CM_REAL p1 = (CM_REAL)(t[2]) * xu * p - (CM_REAL)(t[3]) * u2 * p_prev; /* p_(2n+2) */
    CM_REAL p2 = (CM_REAL)(t[4]) * xu * p1 - (CM_REAL)(t[5]) * u2 * p;     /* p_(2n+3) */
    p_prev = p1;
    p = p2;
    pw *= u2;
  }
  cm_vec3 rperp = cm_sub(d, cm_scale(n, z));
  return cm_scale(cm_cross(n, rperp), sum * sqrt(inv_r2));
}

/* A of every ring, group by group: the multipole sum where all lanes are far from the group, else the
   closed form of each of its rings (rings: the grouped array, CM_ELEMENT_STRIDE reals per ring). */
static inline cm_vec3 cm_ring_groups_A(cm_vec3 r, CM_GLOBAL const CM_SCALAR* rings, CM_GLOBAL const CM_SCALAR* groups,
                                       int n_groups) {
  cm_vec3 sum = cm_zero3();
  for (int i = 0; i < n_groups; ++i) {
    CM_GLOBAL const CM_SCALAR* g = groups + i * CM_GROUP_STRIDE;
    cm_vec3 c = cm_v((CM_REAL)(g[CM_GROUP_CX]), (CM_REAL)(g[CM_GROUP_CX + 1]), (CM_REAL)(g[CM_GROUP_CX + 2]));
    cm_vec3 n = cm_v((CM_REAL)(g[CM_GROUP_NX]), (CM_REAL)(g[CM_GROUP_NX + 1]), (CM_REAL)(g[CM_GROUP_NX + 2]));
    cm_vec3 d = cm_sub(r, c);
    CM_REAL r2 = cm_dot(d, d);
    const CM_SCALAR far = (CM_SCALAR)(CM_RING_FAR_RATIO)*g[CM_GROUP_AMAX];
    if (CM_ALL(r2 >= (CM_REAL)(far * far))) {
      sum = cm_add(sum, cm_ring_group_far_A(g, d, n, cm_dot(d, n), r2));
    } else {
      const int first = (int)(g[CM_GROUP_FIRST]), count = (int)(g[CM_GROUP_COUNT]);
      for (int k = first; k < first + count; ++k) {
        CM_GLOBAL const CM_SCALAR* e = rings + k * CM_ELEMENT_STRIDE;
        sum = cm_add(sum, cm_ring_A(r, c, n, (CM_REAL)(e[CM_RING_RADIUS]), (CM_REAL)(e[CM_RING_W])));
      }
    }
  }
  return sum;
}

/* A (T*m per ampere) of a whole coil at q (coil frame, mm), as cm_coil_field_at: with far_field = 0
   every ring by its closed form (rings, n_rings), with far_field = 1 the rings by group (grouped_rings,
   groups, n_groups: the same rings packed by the host's pack_ring_groups). */
static inline cm_vec3 cm_coil_A_far_field(cm_vec3 q, CM_GLOBAL const CM_SCALAR* segments, int n_segments,
                                          CM_GLOBAL const CM_SCALAR* rings, int n_rings,
                                          CM_GLOBAL const CM_SCALAR* dipoles, int n_dipoles,
                                          CM_GLOBAL const CM_SCALAR* grouped_rings, CM_GLOBAL const CM_SCALAR* groups,
                                          int n_groups, int far_field) {
  cm_vec3 a =
      cm_coil_field_at(q, segments, n_segments, rings, far_field ? 0 : n_rings, dipoles, n_dipoles, CM_QUANTITY_A);
  return far_field ? cm_add(a, cm_ring_groups_A(q, grouped_rings, groups, n_groups)) : a;
}

#endif
