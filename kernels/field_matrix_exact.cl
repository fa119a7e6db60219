/* Mapping field matrix with the coil's exact elements: X[i * V + v] = quantity of E (V/m) of pulse
   i at vertex v, E = -didt_i * A. Each work-item takes CM_LANES = 16 consecutive vertices in float16
   lanes (see cm_real.h) and loops over pulses and elements. Launch ceil(V / 16) work-items.
   far_field = 1: the rings by coaxial group (kernels/ring_multipole.h: the multipole sum where all 16
   lanes are far from a group, else each ring's closed form); 0: every ring's closed form. */
#define CM_LANES 16
#include "coil_field_sum.h"
#include "field_matrix_entry.h"
#include "field_matrix_lanes.h"
#include "ring_multipole.h"
#include "sphere_field.h"

/* centres: the sphere centre in each pulse's coil frame (3 floats per pulse) for the sphere
   model (kernels/sphere_field.h), unused in air. `sphere` is a compile-time constant per entry. */
static inline void field_matrix_lanes(__global const float* segments, int n_segments, __global const float* rings,
                                      int n_rings, __global const float* dipoles, int n_dipoles,
                                      __global const float* grouped_rings, __global const float* groups,
                                      int n_groups, int far_field, __global const float* centres, const int sphere,
                                      __global const float* poses,
                                      __global const float* didt, int n_pulses, __global const float* vertices,
                                      __global const float* normals, int n_vertices, int kind, __global float* X) {
  const int v0 = get_global_id(0) * CM_LANES;
  if (v0 >= n_vertices) return;
  int rows[CM_LANES];
  cm_consecutive_rows(v0, n_vertices, rows);
  cm_vec3 p = cm_gather_points(vertices, rows);
  cm_vec3 n = cm_gather_points(normals, rows);
  const int count = min(CM_LANES, n_vertices - v0);
  for (int i = 0; i < n_pulses; ++i) {
    __global const float* pose = poses + i * CM_POSE_STRIDE;
    cm_vec3 q = cm_world_to_coil(pose, p);
    cm_vec3 a = sphere ? cm_coil_sphere_A_at(q, centres[3 * i], centres[3 * i + 1], centres[3 * i + 2], segments,
                                             n_segments, rings, n_rings, dipoles, n_dipoles)
                       : cm_coil_A_far_field(q, segments, n_segments, rings, n_rings, dipoles, n_dipoles,
                                             grouped_rings, groups, n_groups, far_field);
    float16 x = cm_field_quantity(cm_scale(a, (float16)(-didt[i])), cm_rotate_to_coil(pose, n), kind);
    cm_store_consecutive_lanes(X + (long)i * n_vertices, v0, count, x);
  }
}

__kernel void field_matrix_exact(__global const float* segments, int n_segments, __global const float* rings,
                                 int n_rings, __global const float* dipoles, int n_dipoles,
                                 __global const float* grouped_rings, __global const float* groups, int n_groups,
                                 int far_field, __global const float* poses, __global const float* didt,
                                 int n_pulses, __global const float* vertices, __global const float* normals,
                                 int n_vertices, int kind, __global float* X) {
  field_matrix_lanes(segments, n_segments, rings, n_rings, dipoles, n_dipoles, grouped_rings, groups, n_groups,
                     far_field, poses, 0, poses, didt, n_pulses, vertices, normals, n_vertices, kind, X);
}

/* The total E in a homogeneous sphere; centres as above. */
__kernel void field_matrix_exact_sphere(__global const float* segments, int n_segments, __global const float* rings,
                                        int n_rings, __global const float* dipoles, int n_dipoles,
                                        __global const float* centres, __global const float* poses,
                                        __global const float* didt, int n_pulses, __global const float* vertices,
                                        __global const float* normals, int n_vertices, int kind, __global float* X) {
  field_matrix_lanes(segments, n_segments, rings, n_rings, dipoles, n_dipoles, rings, rings, 0, 0, centres, 1, poses,
                     didt, n_pulses, vertices, normals, n_vertices, kind, X);
}
