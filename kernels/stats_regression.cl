/* Regression maps, exp and sigmoid4 (kernels/stats_regression.h): one work-item per 16
   consecutive vertices of the pulse-major chunk X[i * V + v], one vertex per float16 lane. R^2 into
   out[out_offset + v], the parameters (original units) into params[k * V + v]. The last work-item's
   lanes beyond V read up to 15 values past the chunk (the buffers are allocated with that slack,
   kRegressionPadding in lib/stats/regression.h) and are not stored. One kernel per model, so that
   the model is a compile-time constant of the inlined fit (its parameter loops unroll and the
   private arrays stay in registers; one kernel choosing at run time let the compiler merge both
   calls into one with a run-time model). */
#define CM_LANES 16
#include "stats_regression.h"

static inline void regression_store(float16 r2, const float16* p, int np, int V, int v0, __global float* out,
                                    int out_offset, __global float* params) {
  if (v0 + 16 <= V) {
    vstore16(r2, 0, out + out_offset + v0);
    for (int k = 0; k < np; ++k) vstore16(p[k], 0, params + (long)k * V + v0);
    return;
  }
  float tmp[16];
  vstore16(r2, 0, tmp);
  for (int l = 0; v0 + l < V; ++l) out[out_offset + v0 + l] = tmp[l];
  for (int k = 0; k < np; ++k) {
    vstore16(p[k], 0, tmp);
    for (int l = 0; v0 + l < V; ++l) params[(long)k * V + v0 + l] = tmp[l];
  }
}

__kernel void stats_regression_sigmoid4(__global const float* X, int V, __global const float* t, float syy,
                                        float ymean, float yscale, float tmin, float tmax, int n, __global float* out,
                                        int out_offset, __global float* params) {
  const int v0 = get_global_id(0) * 16;
  if (v0 >= V) return;
  float16 p[CM_REG_MAX_PARAMS];
  const float16 r2 = cm_regression_nonlinear(CM_REG_SIGMOID4, X + v0, V, t, syy, ymean, yscale, tmin, tmax, n, p);
  regression_store(r2, p, 4, V, v0, out, out_offset, params);
}

__kernel void stats_regression_exp(__global const float* X, int V, __global const float* t, float syy, float ymean,
                                   float yscale, float tmin, float tmax, int n, __global float* out, int out_offset,
                                   __global float* params) {
  const int v0 = get_global_id(0) * 16;
  if (v0 >= V) return;
  float16 p[CM_REG_MAX_PARAMS];
  const float16 r2 = cm_regression_nonlinear(CM_REG_EXP, X + v0, V, t, syy, ymean, yscale, tmin, tmax, n, p);
  regression_store(r2, p, 3, V, v0, out, out_offset, params);
}
