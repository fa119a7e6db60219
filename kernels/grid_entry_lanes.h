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

/* m . p + b per lane (three multiply-adds). */
static inline float16 cm_affine_row_lanes(float3 m, float b, cm_vec3 p) {
  return fma((float16)(m.z), p.z, fma((float16)(m.y), p.y, fma((float16)(m.x), p.x, (float16)(b))));
}

static inline float16 cm_grid_entry_lanes(cm_grid g, __global const float* grid_values, __global const float* pose,
                                          float didt, cm_vec3 p, cm_vec3 n, int kind, CM_MASK* inside) {
  /* The point in grid units, (R^T (p - t) - origin) / h, as one affine map of p: row k of R^T / h and
     -(R^T t + origin) / h (cm_world_to_coil's transform, then grid_sample.h's scaling). */
  const float ih = 1.0f / g.h.s0;
  const float3 o = (float3)(g.ox.s0, g.oy.s0, g.oz.s0), t = (float3)(pose[9], pose[10], pose[11]);
  const float3 r0 = (float3)(pose[0], pose[3], pose[6]), r1 = (float3)(pose[1], pose[4], pose[7]),
               r2 = (float3)(pose[2], pose[5], pose[8]);
  const float3 m0 = r0 * ih, m1 = r1 * ih, m2 = r2 * ih;
  const float3 b = -((float3)(dot(r0, t), dot(r1, t), dot(r2, t)) + o) * ih;
  const cm_vec3 f =
      cm_v(cm_affine_row_lanes(m0, b.x, p), cm_affine_row_lanes(m1, b.y, p), cm_affine_row_lanes(m2, b.z, p));
  const cm_vec3 a = cm_grid_sample_lanes(g, grid_values, f, inside);
  /* The magnitude needs no normal: skip its rotation (kind is uniform). */
  const cm_vec3 nc = kind == CM_FIELD_MAGNITUDE ? n : cm_rotate_to_coil(pose, n);
  return cm_field_quantity(cm_scale(a, (float16)(-didt)), nc, kind);
}

#endif
