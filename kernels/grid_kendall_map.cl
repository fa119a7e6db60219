/* Kendall tau-b maps straight from a coil's grid, the mapping engine's fused path (lib/mapping/
   field_matrix_source.cpp): the field matrix never goes to global memory. Each work-item takes
   CM_LANES = 16 consecutive vertices in float16 lanes, evaluates every pulse's entry in the
   responses' y order (pulse order[k]) into private vectors, exactly as field_matrix_grid does
   (cm_grid_entry_lanes), then counts pairs as stats_kendall_pairs does (kendall_pairs_lanes), writing
   out[v]; take_abs != 0 maps |tau|. n_pulses <= CM_KENDALL_PAIRS_MAX_N. A vertex with a pulse
   outside the grid's box gets out[v] = 0 and outside[v] = 1: the host maps those vertices again
   through field_matrix_grid + field_matrix_fixup (the exact field) + stats_kendall_pairs.
   Launch ceil(n_vertices / 16) work-items. */
#define CM_LANES 16
#include "field_matrix_lanes.h"
#include "grid_entry_lanes.h"
#include "stats_kendall_lanes.h"

__kernel void grid_kendall_map(__global const float* grid_values, float4 grid_origin_h, int4 grid_dims,
                               __global const float* poses, __global const float* didt, int n_pulses,
                               __global const float* vertices, __global const float* normals, int n_vertices,
                               int kind, __global const int* order, __global const int* group_start, long n2,
                               int take_abs, __global float* out, __global int* outside) {
  const int v0 = get_global_id(0) * CM_LANES;
  if (v0 >= n_vertices) return;
  const cm_grid g = cm_grid_from(grid_origin_h, grid_dims);
  int rows[CM_LANES];
  cm_consecutive_rows(v0, n_vertices, rows);
  const cm_vec3 p = cm_gather_points(vertices, rows), n = cm_gather_points(normals, rows);
  const int count = min(CM_LANES, n_vertices - v0);
  CM_MASK any_outside = (CM_MASK)(0);
  float16 xs[CM_KENDALL_PAIRS_MAX_N];
  for (int k = 0; k < n_pulses; ++k) {
    const int i = order[k];
    CM_MASK inside;
    xs[k] = cm_grid_entry_lanes(g, grid_values, poses + i * CM_POSE_STRIDE, didt[i], p, n, kind, &inside);
    any_outside |= inside == (CM_MASK)(0);
  }
  float16 tau = kendall_pairs_lanes(xs, group_start, n_pulses, n2, take_abs);
  tau = any_outside ? (float16)(0.0f) : tau;
  cm_store_consecutive_lanes(out, v0, count, tau);
  cm_store_consecutive_flags(outside, v0, count, any_outside);
}
