/* One pulse's mapping field-matrix entries (field_matrix_entry.h) at CM_LANES = 16 vertices from a
   coil's grid (grid_sample.h), OpenCL only: p, n the vertices and their unit normals in mesh
   coordinates (float16 lanes), pose the pulse's ^M T_C (12 floats, coil_field_sum.h), didt its
   dI/dt (A/s), grid_values the grid's table of A per ampere. Returns E's quantity (V/m) per lane,
   E = -didt A; inside: -1 where the vertex lies in the grid's box, 0 where the value is not valid
   (the caller's fallback). Shared by field_matrix_grid and grid_kendall_map. */
#ifndef CM_GRID_ENTRY_LANES_H
#define CM_GRID_ENTRY_LANES_H
#include "coil_field_sum.h"
#include "field_matrix_entry.h"
#include "grid_sample.h"

/* mx px + my py + mz pz + b per lane (three multiply-adds). */
static inline float16 cm_affine_row_lanes(float mx, float my, float mz, float b, cm_vec3 p) {
  return fma((float16)(mz), p.z, fma((float16)(my), p.y, fma((float16)(mx), p.x, (float16)(b))));
}

static inline float16 cm_grid_entry_lanes(cm_grid g, __global const float* grid_values, __global const float* pose,
                                          float didt, cm_vec3 p, cm_vec3 n, int kind, CM_MASK* inside) {
  /* The point in grid units, (R^T (p - t) - origin) / h, as one affine map of p: row k of R^T / h and
     -(R^T t + origin) / h (cm_world_to_coil's transform, then grid_sample.h's scaling), in scalars (the
     float3 form compiled to shuffles in every pulse). */
  const float ih = 1.0f / g.h.s0, tx = pose[9], ty = pose[10], tz = pose[11];
  const float b0 = -(fma(pose[6], tz, fma(pose[3], ty, pose[0] * tx)) + g.ox.s0) * ih;
  const float b1 = -(fma(pose[7], tz, fma(pose[4], ty, pose[1] * tx)) + g.oy.s0) * ih;
  const float b2 = -(fma(pose[8], tz, fma(pose[5], ty, pose[2] * tx)) + g.oz.s0) * ih;
  const cm_vec3 f = cm_v(cm_affine_row_lanes(pose[0] * ih, pose[3] * ih, pose[6] * ih, b0, p),
                         cm_affine_row_lanes(pose[1] * ih, pose[4] * ih, pose[7] * ih, b1, p),
                         cm_affine_row_lanes(pose[2] * ih, pose[5] * ih, pose[8] * ih, b2, p));
  const cm_vec3 a = cm_grid_sample_lanes(g, grid_values, f, inside);
  /* The magnitude needs neither the normal nor E's components: |E| = |didt| |A| (kind is uniform). */
  if (kind == CM_FIELD_MAGNITUDE) return sqrt(cm_dot(a, a)) * fabs(didt);
  return cm_field_quantity(cm_scale(a, (float16)(-didt)), cm_rotate_to_coil(pose, n), kind);
}

#endif
