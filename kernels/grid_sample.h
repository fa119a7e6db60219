/* Trilinear interpolation in a field tabulated on a regular grid in the coil frame.
   Grid: origin (mm) of node (0,0,0), spacing h (mm), nx*ny*nz nodes, CM_GRID_NODE_STRIDE floats per
   node (x, y, z, unused: 16-byte nodes load as one vector), x fastest.
   Returns 1 and the interpolated vector for points inside the grid's box, 0 outside. */
#ifndef CM_GRID_SAMPLE_H
#define CM_GRID_SAMPLE_H
#include "cm_real.h"

#define CM_GRID_NODE_STRIDE 4

typedef struct {
  CM_REAL ox, oy, oz, h;
  int nx, ny, nz;
} cm_grid;

#ifdef __OPENCL_VERSION__
/* The grid as kernels receive it: (origin, spacing) and (nx, ny, nz, unused). */
static inline cm_grid cm_grid_from(float4 origin_h, int4 dims) {
  cm_grid g;
  g.ox = origin_h.x;
  g.oy = origin_h.y;
  g.oz = origin_h.z;
  g.h = origin_h.w;
  g.nx = dims.x;
  g.ny = dims.y;
  g.nz = dims.z;
  return g;
}
#endif

#ifndef CM_LANES
/* Branch-free (vectorises across work-items): the position is clamped into the box and always
   interpolated; the return value says whether it was inside. */
static inline cm_vec3 cm_grid_sample_clamped(cm_grid g, CM_GLOBAL const float* values, cm_vec3 p, int* inside) {
  /* One reciprocal (hoisted out of the callers' pulse loops) instead of three divisions per lookup. */
  const CM_REAL inv_h = CM_C(1) / g.h;
  CM_REAL fx = (p.x - g.ox) * inv_h, fy = (p.y - g.oy) * inv_h, fz = (p.z - g.oz) * inv_h;
  const CM_REAL mx = (CM_REAL)(g.nx - 1), my = (CM_REAL)(g.ny - 1), mz = (CM_REAL)(g.nz - 1);
  *inside = fx >= CM_C(0) && fy >= CM_C(0) && fz >= CM_C(0) && fx <= mx && fy <= my && fz <= mz;
  fx = fmin(fmax(fx, CM_C(0)), mx);
  fy = fmin(fmax(fy, CM_C(0)), my);
  fz = fmin(fmax(fz, CM_C(0)), mz);
  int ix = (int)fx, iy = (int)fy, iz = (int)fz;
  ix = ix > g.nx - 2 ? g.nx - 2 : ix;
  iy = iy > g.ny - 2 ? g.ny - 2 : iy;
  iz = iz > g.nz - 2 ? g.nz - 2 : iz;
  CM_REAL tx = fx - (CM_REAL)ix, ty = fy - (CM_REAL)iy, tz = fz - (CM_REAL)iz;
  const long sx = CM_GRID_NODE_STRIDE, sy = sx * g.nx, sz = sy * g.ny;
  CM_GLOBAL const float* v = values + ix * sx + iy * sy + iz * sz;
#ifdef __OPENCL_VERSION__
  float4 c00 = mix(vload4(0, v), vload4(0, v + sx), tx);
  float4 c10 = mix(vload4(0, v + sy), vload4(0, v + sy + sx), tx);
  float4 c01 = mix(vload4(0, v + sz), vload4(0, v + sz + sx), tx);
  float4 c11 = mix(vload4(0, v + sz + sy), vload4(0, v + sz + sy + sx), tx);
  float4 r = mix(mix(c00, c10, ty), mix(c01, c11, ty), tz);
  return cm_v(r.x, r.y, r.z);
}
#else
  CM_REAL r[3];
  for (int k = 0; k < 3; ++k) {
    CM_REAL c00 = v[k] + tx * (v[sx + k] - v[k]);
    CM_REAL c10 = v[sy + k] + tx * (v[sy + sx + k] - v[sy + k]);
    CM_REAL c01 = v[sz + k] + tx * (v[sz + sx + k] - v[sz + k]);
    CM_REAL c11 = v[sz + sy + k] + tx * (v[sz + sy + sx + k] - v[sz + sy + k]);
    CM_REAL c0 = c00 + ty * (c10 - c00);
    CM_REAL c1 = c01 + ty * (c11 - c01);
    r[k] = c0 + tz * (c1 - c0);
  }
  return cm_v(r[0], r[1], r[2]);
}
#endif

/* 1 and the interpolated vector for points inside the grid's box, 0 outside. */
static inline int cm_grid_sample(cm_grid g, CM_GLOBAL const float* values, cm_vec3 p, cm_vec3* out) {
  int inside;
  *out = cm_grid_sample_clamped(g, values, p, &inside);
  return inside;
}

#else
/* cm_grid_sample_clamped for CM_LANES points in float16 lanes, given in grid units: f = (p - origin) / h
   (the caller folds that into its transform). The cell positions and weights are computed across
   lanes, then each lane reads its cell's 8 nodes as 4 float8 (a node and its +x neighbour are adjacent
   in the table), interpolates them in y and z with the 4 weights (1-ty)(1-tz), ty(1-tz), (1-ty)tz,
   ty tz (two independent multiply-add pairs: a short dependency chain), then in x: the same trilinear
   interpolation as the nested mixes; inside: -1 / 0 per lane. */
static inline cm_vec3 cm_grid_sample_lanes(cm_grid g, __global const float* values, cm_vec3 f, CM_MASK* inside) {
  CM_REAL fx = f.x, fy = f.y, fz = f.z;
  const float mx = (float)(g.nx - 1), my = (float)(g.ny - 1), mz = (float)(g.nz - 1);
  /* Inside iff f (m - f) >= 0 on every axis: the sign of a rounded difference and of a product is exact
     (an underflow to 0 aside, for coordinates within ~1e-45 of the box). One compare of their minimum,
     not six compares and five ands of lane masks (which compiled to packs and blends); the sum times 0
     is NaN, hence outside, when a product is NaN, a case the selects of the minimum may drop. */
  {
    const CM_REAL px = fx * (mx - fx), py = fy * (my - fy), pz = fz * (mz - fz);
    const CM_REAL pxy = px < py ? px : py, p = pxy < pz ? pxy : pz;
    *inside = p + 0.0f * (px + py + pz) >= 0.0f;
  }
  /* Clamped by selects, not fmin / fmax (whose NaN rule costs a compare and a blend each): a NaN
     coordinate (outside) fails both tests and becomes 0, as with fmax. */
  fx = fx > 0.0f ? fx : 0.0f;
  fy = fy > 0.0f ? fy : 0.0f;
  fz = fz > 0.0f ? fz : 0.0f;
  fx = fx < mx ? fx : mx;
  fy = fy < my ? fy : my;
  fz = fz < mz ? fz : mz;
  CM_INT ix = min(convert_int16(fx), g.nx - 2), iy = min(convert_int16(fy), g.ny - 2),
         iz = min(convert_int16(fz), g.nz - 2);
  const int sx = CM_GRID_NODE_STRIDE, sy = sx * g.nx, sz = sy * g.ny;
  CM_REAL tx = fx - convert_float16(ix), ty = fy - convert_float16(iy), tz = fz - convert_float16(iz);
  CM_REAL uy = 1.0f - ty, uz = 1.0f - tz;
  int base[CM_LANES] __attribute__((aligned(64)));
  float w[4][CM_LANES] __attribute__((aligned(64))), t[CM_LANES] __attribute__((aligned(64)));
  float4 e[CM_LANES];
  vstore16(ix * sx + iy * sy + iz * sz, 0, base);
  vstore16(uy * uz, 0, w[0]); /* nodes (0,0,0), (1,0,0) */
  vstore16(ty * uz, 0, w[1]); /* (0,1,0), (1,1,0) */
  vstore16(uy * tz, 0, w[2]); /* (0,0,1), (1,0,1) */
  vstore16(ty * tz, 0, w[3]); /* (0,1,1), (1,1,1) */
  vstore16(tx, 0, t);
  for (int k = 0; k < CM_LANES; ++k) {
    __global const float* v = values + base[k];
    const float8 c = (w[0][k] * vload8(0, v) + w[1][k] * vload8(0, v + sy)) +
                     (w[2][k] * vload8(0, v + sz) + w[3][k] * vload8(0, v + sz + sy));
    e[k] = fma(t[k], c.hi - c.lo, c.lo);
  }
  /* The lanes' (x, y, z, -) as x, y and z vectors by 4 x 4 transposes: one 16-byte store per lane, read
     back whole (measured faster than three 4-byte stores per lane read back as vectors, loads that store
     forwarding cannot serve). */
  float4 q[3][CM_LANES / 4];
  for (int j = 0; j < CM_LANES / 4; ++j) {
    const float4 a = e[4 * j], b = e[4 * j + 1], c = e[4 * j + 2], d = e[4 * j + 3];
    const float4 ab = (float4)(a.x, b.x, a.y, b.y), cd = (float4)(c.x, d.x, c.y, d.y);
    q[0][j] = (float4)(ab.s01, cd.s01);
    q[1][j] = (float4)(ab.s23, cd.s23);
    q[2][j] = (float4)(a.z, b.z, c.z, d.z);
  }
  return cm_v((float16)(q[0][0], q[0][1], q[0][2], q[0][3]), (float16)(q[1][0], q[1][1], q[1][2], q[1][3]),
              (float16)(q[2][0], q[2][1], q[2][2], q[2][3]));
}
#endif

#endif
