/* Field of a coil at points given in world coordinates, for one coil pose.
   Each work-item evaluates CM_LANES = 16 points at once in float16 lanes (see cm_real.h): PoCL's
   implicit vectoriser does not vectorise the per-point element loop, explicit lanes do (7x on the
   segment kernel). Every lane loops over all elements (uniform loads). */
#define CM_LANES 16
#include "coil_field_sum.h"
#include "sphere_field.h"

/* CM_QUANTITY_E_SPHERE: the total E in a homogeneous sphere (kernels/sphere_field.h) whose centre
   in the coil frame is `centre`, as an effective A (scale = -dI/dt gives E). */
#define CM_QUANTITY_E_SPHERE 2

/* The quantity is a compile-time constant in each entry point, so the element loops contain only
   the formulas actually needed (a runtime switch would be if-converted into computing both). */
static inline void coil_field_lanes(__global const float* segments, int n_segments, __global const float* rings,
                                    int n_rings, __global const float* dipoles, int n_dipoles,
                                    __global const float* pose, __global const float* points, int n_points,
                                    const int quantity, float4 centre, float scale, __global float* out) {
  const int i0 = get_global_id(0) * CM_LANES;
  if (i0 >= n_points) return;
  float px[CM_LANES], py[CM_LANES], pz[CM_LANES];
  for (int k = 0; k < CM_LANES; ++k) {
    int i = min(i0 + k, n_points - 1); /* the tail repeats the last point */
    px[k] = points[3 * i];
    py[k] = points[3 * i + 1];
    pz[k] = points[3 * i + 2];
  }
  cm_vec3 pw = cm_v(vload16(0, px), vload16(0, py), vload16(0, pz));
  cm_vec3 pc = cm_world_to_coil(pose, pw);
  cm_vec3 f = quantity == CM_QUANTITY_E_SPHERE
                  ? cm_coil_sphere_A_at(pc, centre.x, centre.y, centre.z, segments, n_segments, rings, n_rings,
                                        dipoles, n_dipoles)
                  : cm_coil_field_at(pc, segments, n_segments, rings, n_rings, dipoles, n_dipoles, quantity);
  cm_vec3 fw = cm_scale(cm_coil_to_world_vector(pose, f), (float16)(scale));
  vstore16(fw.x, 0, px);
  vstore16(fw.y, 0, py);
  vstore16(fw.z, 0, pz);
  for (int k = 0; k < CM_LANES && i0 + k < n_points; ++k) {
    out[3 * (i0 + k)] = px[k];
    out[3 * (i0 + k) + 1] = py[k];
    out[3 * (i0 + k) + 2] = pz[k];
  }
}

#define CM_COIL_FIELD_ARGS                                                                                  \
  __global const float *segments, int n_segments, __global const float *rings, int n_rings,                 \
      __global const float *dipoles, int n_dipoles, __global const float *pose, __global const float *points, \
      int n_points, float scale, __global float *out

/* Launch with ceil(n_points / CM_LANES) work-items. */
__kernel void coil_field_A(CM_COIL_FIELD_ARGS) {
  coil_field_lanes(segments, n_segments, rings, n_rings, dipoles, n_dipoles, pose, points, n_points, CM_QUANTITY_A,
                   (float4)(0), scale, out);
}

__kernel void coil_field_B(CM_COIL_FIELD_ARGS) {
  coil_field_lanes(segments, n_segments, rings, n_rings, dipoles, n_dipoles, pose, points, n_points, CM_QUANTITY_B,
                   (float4)(0), scale, out);
}


/* centre: the sphere's centre in the coil frame (w unused). */
__kernel void coil_field_E_sphere(__global const float* segments, int n_segments, __global const float* rings,
                                  int n_rings, __global const float* dipoles, int n_dipoles, float4 centre,
                                  __global const float* pose, __global const float* points, int n_points,
                                  float scale, __global float* out) {
  coil_field_lanes(segments, n_segments, rings, n_rings, dipoles, n_dipoles, pose, points, n_points,
                   CM_QUANTITY_E_SPHERE, centre, scale, out);
}
