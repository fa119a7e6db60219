/* Vertex lanes of the mapping field-matrix kernels (field_matrix.cl, field_matrix_exact.cl): each
   work-item holds CM_LANES = 16 vertices in float16 lanes (cm_real.h), given by their row numbers in
   a private array (a tail work-item repeats its last vertex). OpenCL only. */
#ifndef CM_FIELD_MATRIX_LANES_H
#define CM_FIELD_MATRIX_LANES_H
#include "cm_real.h"

/* The rows xyz[3 * rows[k] + 0..2] of the 16 lanes. */
static inline cm_vec3 cm_gather_points(__global const float* xyz, __private const int* rows) {
  float c[3][CM_LANES];
  for (int k = 0; k < CM_LANES; ++k)
    for (int j = 0; j < 3; ++j) c[j][k] = xyz[3 * rows[k] + j];
  return cm_v(vload16(0, c[0]), vload16(0, c[1]), vload16(0, c[2]));
}

/* values[rows[k]] of the 16 lanes. */
static inline float16 cm_gather_lanes(__global const float* values, __private const int* rows) {
  float c[CM_LANES];
  for (int k = 0; k < CM_LANES; ++k) c[k] = values[rows[k]];
  return vload16(0, c);
}

/* values[rows[k]] = lane k of x, for the first `count` lanes. */
static inline void cm_scatter_lanes(__global float* values, __private const int* rows, int count, float16 x) {
  float c[CM_LANES];
  vstore16(x, 0, c);
  for (int k = 0; k < count; ++k) values[rows[k]] = c[k];
}

/* rows[k] = min(first + k, n - 1): the lanes of consecutive vertices from `first`. */
static inline void cm_consecutive_rows(int first, int n, __private int* rows) {
  for (int k = 0; k < CM_LANES; ++k) rows[k] = min(first + k, n - 1);
}

/* values[first + k] = lane k of x for the first `count` lanes (the lanes of cm_consecutive_rows). */
static inline void cm_store_consecutive_lanes(__global float* values, int first, int count, float16 x) {
  if (count == CM_LANES) {
    vstore16(x, 0, values + first);
    return;
  }
  float c[CM_LANES];
  vstore16(x, 0, c);
  for (int k = 0; k < count; ++k) values[first + k] = c[k];
}

/* flags[first + k] = 1 where lane k of mask is set, else 0, for the first `count` lanes. */
static inline void cm_store_consecutive_flags(__global int* flags, int first, int count, CM_MASK mask) {
  int c[CM_LANES];
  vstore16(mask & (CM_MASK)(1), 0, c);
  for (int k = 0; k < count; ++k) flags[first + k] = c[k];
}

#endif
