/* Mapping field matrix with the coil's exact elements: X[i * V + v] = quantity of E (V/m) of pulse
   i at vertex v, E = -didt_i * A. Each work-item takes CM_LANES = 16 consecutive vertices in float16
   lanes (see cm_real.h) and loops over pulses and elements. Launch ceil(V / 16) work-items. */
#define CM_LANES 16
#include "coil_field_sum.h"
#include "field_matrix_entry.h"
#include "sphere_field.h"

/* centres: the sphere centre in each pulse's coil frame (3 floats per pulse) for the sphere
   model (kernels/sphere_field.h), unused in air. `sphere` is a compile-time constant per entry. */
static inline void field_matrix_lanes(__global const float* segments, int n_segments, __global const float* rings,
                                      int n_rings, __global const float* dipoles, int n_dipoles,
                                      __global const float* centres, const int sphere, __global const float* poses,
                                      __global const float* didt, int n_pulses, __global const float* vertices,
                                      __global const float* normals, int n_vertices, int kind, __global float* X) {
  const int v0 = get_global_id(0) * CM_LANES;
  if (v0 >= n_vertices) return;
  float c[6][CM_LANES];
  for (int k = 0; k < CM_LANES; ++k) {
    int v = min(v0 + k, n_vertices - 1); /* the tail repeats the last vertex */
    for (int j = 0; j < 3; ++j) {
      c[j][k] = vertices[3 * v + j];
      c[3 + j][k] = normals[3 * v + j];
    }
  }
  cm_vec3 p = cm_v(vload16(0, c[0]), vload16(0, c[1]), vload16(0, c[2]));
  cm_vec3 n = cm_v(vload16(0, c[3]), vload16(0, c[4]), vload16(0, c[5]));
  const int full = v0 + CM_LANES <= n_vertices;
  for (int i = 0; i < n_pulses; ++i) {
    __global const float* pose = poses + i * CM_POSE_STRIDE;
    cm_vec3 q = cm_world_to_coil(pose, p);
    cm_vec3 a = sphere ? cm_coil_sphere_A_at(q, centres[3 * i], centres[3 * i + 1], centres[3 * i + 2], segments,
                                             n_segments, rings, n_rings, dipoles, n_dipoles)
                       : cm_coil_field_at(q, segments, n_segments, rings, n_rings, dipoles, n_dipoles, CM_QUANTITY_A);
    float16 x = cm_field_quantity(cm_scale(a, (float16)(-didt[i])), cm_rotate_to_coil(pose, n), kind);
    __global float* row = X + (long)i * n_vertices + v0;
    if (full) {
      vstore16(x, 0, row);
    } else {
      vstore16(x, 0, c[0]);
      for (int k = 0; v0 + k < n_vertices; ++k) row[k] = c[0][k];
    }
  }
}

__kernel void field_matrix_exact(__global const float* segments, int n_segments, __global const float* rings,
                                 int n_rings, __global const float* dipoles, int n_dipoles,
                                 __global const float* poses, __global const float* didt, int n_pulses,
                                 __global const float* vertices, __global const float* normals, int n_vertices,
                                 int kind, __global float* X) {
  field_matrix_lanes(segments, n_segments, rings, n_rings, dipoles, n_dipoles, poses, 0, poses, didt, n_pulses,
                     vertices, normals, n_vertices, kind, X);
}

/* The total E in a homogeneous sphere; centres as above. */
__kernel void field_matrix_exact_sphere(__global const float* segments, int n_segments, __global const float* rings,
                                        int n_rings, __global const float* dipoles, int n_dipoles,
                                        __global const float* centres, __global const float* poses,
                                        __global const float* didt, int n_pulses, __global const float* vertices,
                                        __global const float* normals, int n_vertices, int kind, __global float* X) {
  field_matrix_lanes(segments, n_segments, rings, n_rings, dipoles, n_dipoles, centres, 1, poses, didt, n_pulses,
                     vertices, normals, n_vertices, kind, X);
}
