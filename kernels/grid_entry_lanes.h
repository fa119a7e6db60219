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

static inline float16 cm_grid_entry_lanes(cm_grid g, __global const float* grid_values, __global const float* pose,
                                          float didt, cm_vec3 p, cm_vec3 n, int kind, CM_MASK* inside) {
  const cm_vec3 a = cm_grid_sample_lanes(g, grid_values, cm_world_to_coil(pose, p), inside);
  /* The magnitude needs no normal: skip its rotation (kind is uniform). */
  const cm_vec3 nc = kind == CM_FIELD_MAGNITUDE ? n : cm_rotate_to_coil(pose, n);
  return cm_field_quantity(cm_scale(a, (float16)(-didt)), nc, kind);
}

#endif
