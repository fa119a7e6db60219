/* The field of a whole coil at one point: the sum over its packed segments, rings and dipoles
   (layout in coil_layout.h). Used by the OpenCL kernels and, with CM_REAL = double, by the CPU
   reference, so both evaluate literally the same expressions. */
#ifndef CM_COIL_FIELD_SUM_H
#define CM_COIL_FIELD_SUM_H
#include "cm_real.h"
#include "coil_layout.h"
#include "dipole_field.h"
#include "ring_field.h"
#include "segment_field.h"

static inline cm_vec3 cm_element_vec(CM_GLOBAL const CM_SCALAR* e, int offset) {
  return cm_v((CM_REAL)(e[offset]), (CM_REAL)(e[offset + 1]), (CM_REAL)(e[offset + 2]));
}

/* r in the coil frame (mm); quantity CM_QUANTITY_A (T*m/A) or CM_QUANTITY_B (T/A). */
static inline cm_vec3 cm_coil_field_at(cm_vec3 r, CM_GLOBAL const CM_SCALAR* segments, int n_segments,
                                       CM_GLOBAL const CM_SCALAR* rings, int n_rings,
                                       CM_GLOBAL const CM_SCALAR* dipoles, int n_dipoles, int quantity) {
  cm_vec3 sum = cm_zero3();
  /* Polylines: while a segment starts where the previous one ended (a uniform test on the element
     data), its d1 and R1 are the previous d2 and R2, so only the first segment of a run takes the
     square root of its start point. */
  for (int i = 0; i < n_segments;) {
    CM_GLOBAL const CM_SCALAR* e = segments + i * CM_ELEMENT_STRIDE;
    cm_vec3 d1 = cm_sub(r, cm_element_vec(e, CM_SEG_AX));
    CM_REAL R1 = sqrt(cm_dot(d1, d1));
    int chained;
    do {
      e = segments + i * CM_ELEMENT_STRIDE;
      cm_segment_geometry g = cm_segment_geometry_chained(d1, R1, r, cm_element_vec(e, CM_SEG_BX), e[CM_SEG_L]);
      sum = cm_add(
          sum, quantity == CM_QUANTITY_A
                   ? cm_segment_A_from(g, cm_segment_A_factor(e[CM_SEG_AX], e[CM_SEG_AY], e[CM_SEG_AZ], e[CM_SEG_BX],
                                                              e[CM_SEG_BY], e[CM_SEG_BZ], e[CM_SEG_W], e[CM_SEG_L]))
                   : cm_segment_B_from(g, e[CM_SEG_W]));
      d1 = g.d2;
      R1 = g.R2;
      CM_GLOBAL const CM_SCALAR* next = e + CM_ELEMENT_STRIDE;
      ++i;
      chained = i < n_segments && next[CM_SEG_AX] == e[CM_SEG_BX] && next[CM_SEG_AY] == e[CM_SEG_BY] &&
                next[CM_SEG_AZ] == e[CM_SEG_BZ];
    } while (chained);
  }
  for (int i = 0; i < n_rings; ++i) {
    CM_GLOBAL const CM_SCALAR* e = rings + i * CM_ELEMENT_STRIDE;
    cm_vec3 c = cm_element_vec(e, CM_RING_CX), n = cm_element_vec(e, CM_RING_NX);
    CM_REAL radius = (CM_REAL)(e[CM_RING_RADIUS]), w = (CM_REAL)(e[CM_RING_W]);
    sum = cm_add(sum, quantity == CM_QUANTITY_A ? cm_ring_A(r, c, n, radius, w) : cm_ring_B(r, c, n, radius, w));
  }
  for (int i = 0; i < n_dipoles; ++i) {
    CM_GLOBAL const CM_SCALAR* e = dipoles + i * CM_ELEMENT_STRIDE;
    cm_vec3 p = cm_element_vec(e, CM_DIP_PX), m = cm_element_vec(e, CM_DIP_MX);
    sum = cm_add(sum, quantity == CM_QUANTITY_A ? cm_dipole_A(r, p, m) : cm_dipole_B(r, p, m));
  }
  return sum;
}

/* Pose helpers: pose = 12 reals, R row-major then t, mapping coil -> world. */
static inline cm_vec3 cm_world_to_coil(CM_GLOBAL const CM_SCALAR* pose, cm_vec3 pw) {
  cm_vec3 d = cm_sub(pw, cm_v((CM_REAL)(pose[9]), (CM_REAL)(pose[10]), (CM_REAL)(pose[11])));
  return cm_v(pose[0] * d.x + pose[3] * d.y + pose[6] * d.z, pose[1] * d.x + pose[4] * d.y + pose[7] * d.z,
              pose[2] * d.x + pose[5] * d.y + pose[8] * d.z);
}
static inline cm_vec3 cm_coil_to_world_vector(CM_GLOBAL const CM_SCALAR* pose, cm_vec3 v) {
  return cm_v(pose[0] * v.x + pose[1] * v.y + pose[2] * v.z, pose[3] * v.x + pose[4] * v.y + pose[5] * v.z,
              pose[6] * v.x + pose[7] * v.y + pose[8] * v.z);
}

#endif
