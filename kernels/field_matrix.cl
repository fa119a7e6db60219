/* Mapping field matrices for a chunk of V vertices and n pulses, PULSE-MAJOR:
   X[i * V + v] = quantity of E (V/m) of pulse i at vertex v, E = -didt_i * A.
   Each work-item takes CM_LANES = 16 vertices in float16 lanes (field_matrix_lanes.h) and loops over
   the pulses (pose loads are uniform): PoCL does not vectorise the per-vertex pulse loop across
   work-items, explicit lanes do. Launch ceil(count / 16) work-items. */
#define CM_LANES 16
#include "coil_field_sum.h"
#include "field_matrix_entry.h"
#include "field_matrix_lanes.h"
#include "grid_entry_lanes.h"
#include "ring_multipole.h"

/* Grid variant: the entries from the coil's tabulated A (grid_entry_lanes.h). Entries outside the grid
   are marked NaN, and outside[v] = 1 flags the vertices that have any; field_matrix_fixup then fills
   those vertices (listed by the host) from the exact elements: keeping the element loop out of this
   kernel keeps it short, and the list keeps the fixup off the vertices that need none. */
__kernel void field_matrix_grid(__global const float* grid_values, float4 grid_origin_h, int4 grid_dims,
                                __global const float* poses, __global const float* didt, int n_pulses,
                                __global const float* vertices, __global const float* normals, int n_vertices,
                                int kind, __global float* X, __global int* outside) {
  const int v0 = get_global_id(0) * CM_LANES;
  if (v0 >= n_vertices) return;
  const cm_grid g = cm_grid_from(grid_origin_h, grid_dims);
  int rows[CM_LANES];
  cm_consecutive_rows(v0, n_vertices, rows);
  const cm_vec3 p = cm_gather_points(vertices, rows), n = cm_gather_points(normals, rows);
  const int count = min(CM_LANES, n_vertices - v0);
  CM_MASK any_outside = (CM_MASK)(0);
  for (int i = 0; i < n_pulses; ++i) {
    CM_MASK inside;
    float16 x = cm_grid_entry_lanes(g, grid_values, poses + i * CM_POSE_STRIDE, didt[i], p, n, kind, &inside);
    x = inside ? x : (float16)(NAN);
    any_outside |= inside == (CM_MASK)(0);
    cm_store_consecutive_lanes(X + (long)i * n_vertices, v0, count, x);
  }
  cm_store_consecutive_flags(outside, v0, count, any_outside);
}

/* The exact field for the entries field_matrix_grid left NaN (points outside the grid), at the
   n_list vertices list[k], 16 per work-item; rings by coaxial group with far_field = 1 (as
   field_matrix_exact.cl). A pulse is evaluated for all 16 lanes when any of them needs it. */
__kernel void field_matrix_fixup(__global const float* segments, int n_segments, __global const float* rings,
                                 int n_rings, __global const float* dipoles, int n_dipoles,
                                 __global const float* grouped_rings, __global const float* groups, int n_groups,
                                 int far_field, __global const float* poses, __global const float* didt, int n_pulses,
                                 __global const float* vertices, __global const float* normals, int n_vertices,
                                 int kind, __global float* X, __global const int* list, int n_list) {
  const int k0 = get_global_id(0) * CM_LANES;
  if (k0 >= n_list) return;
  int rows[CM_LANES];
  for (int k = 0; k < CM_LANES; ++k) rows[k] = list[min(k0 + k, n_list - 1)];
  const cm_vec3 p = cm_gather_points(vertices, rows), n = cm_gather_points(normals, rows);
  const int count = min(CM_LANES, n_list - k0);
  for (int i = 0; i < n_pulses; ++i) {
    __global float* row = X + (long)i * n_vertices;
    float16 x = cm_gather_lanes(row, rows);
    CM_MASK missing = isnan(x);
    if (!any(missing)) continue;
    __global const float* pose = poses + i * CM_POSE_STRIDE;
    cm_vec3 a = cm_coil_A_far_field(cm_world_to_coil(pose, p), segments, n_segments, rings, n_rings, dipoles,
                                    n_dipoles, grouped_rings, groups, n_groups, far_field);
    float16 e = cm_field_quantity(cm_scale(a, (float16)(-didt[i])), cm_rotate_to_coil(pose, n), kind);
    cm_scatter_lanes(row, rows, count, missing ? e : x);
  }
}
