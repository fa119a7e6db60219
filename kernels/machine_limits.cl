/* Limits of the OpenCL device for the cost model of the field paths (bench/machine_limits.h):
   memory bandwidth (the STREAM triad [McCalpin1995]), and the throughput of fused multiply-adds,
   square roots and divisions as the field kernels execute them. The field kernels evaluate 16 points
   per work-item in float16 (kernels/coil_field.cl, CM_LANES), so these loops do too: on a CPU
   driver (PoCL) a float16 operation is two 8-lane AVX instructions, and a kernel written per scalar
   work-item with a loop inside is not vectorised across work-items (PoCL's implicit vectoriser only
   vectorises loop-free work-item bodies; an earlier scalar version measured latency chains of
   SLP-packed scalars, a third of the peak). Each work-item runs NCHAINS independent float16 chains,
   enough to cover the operation's latency on every pipe (12 AVX registers in flight), so the figures
   are throughputs. Results are written so that no work can be removed. */

#define NCHAINS 6

/* a = b + s c: 12 bytes moved per element (two loads, one store; float). */
__kernel void triad(__global float* a, __global const float* b, __global const float* c, float s, int n) {
  int i = get_global_id(0);
  if (i < n) a[i] = b[i] + s * c[i];
}

#define CM_CHAINS_INIT(x)                                                                                \
  float16 v0 = (float16)(x) + (float16)(0.0f, 1e-3f, 2e-3f, 3e-3f, 4e-3f, 5e-3f, 6e-3f, 7e-3f, 8e-3f,   \
                                        9e-3f, 1e-2f, 1.1e-2f, 1.2e-2f, 1.3e-2f, 1.4e-2f, 1.5e-2f);    \
  float16 v1 = v0 + 0.01f, v2 = v0 + 0.02f, v3 = v0 + 0.03f, v4 = v0 + 0.04f, v5 = v0 + 0.05f
#define CM_CHAINS_STEP(op) \
  v0 = op(v0);             \
  v1 = op(v1);             \
  v2 = op(v2);             \
  v3 = op(v3);             \
  v4 = op(v4);             \
  v5 = op(v5)
#define CM_CHAINS_STORE(out) vstore16(v0 + v1 + v2 + v3 + v4 + v5, get_global_id(0), out)

/* NCHAINS float16 chains x `iterations` FMAs: 16 * NCHAINS * iterations FMAs per work-item. */
#define CM_FMA_STEP(v) fma(v, (float16)(0.9999999f), (float16)(1e-7f))
__kernel void fma_peak(__global float* out, float x, int iterations) {
  CM_CHAINS_INIT(x);
  for (int i = 0; i < iterations; ++i) {
    CM_CHAINS_STEP(CM_FMA_STEP);
  }
  CM_CHAINS_STORE(out);
}

/* 16 * NCHAINS * iterations square roots (and as many additions, which run on other pipes) per
   work-item; v = sqrt(v) + 0.5 stays near its fixed point 1.87. */
#define CM_SQRT_STEP(v) (sqrt(v) + 0.5f)
__kernel void sqrt_peak(__global float* out, float x, int iterations) {
  CM_CHAINS_INIT(x);
  for (int i = 0; i < iterations; ++i) {
    CM_CHAINS_STEP(CM_SQRT_STEP);
  }
  CM_CHAINS_STORE(out);
}

/* 16 * NCHAINS * iterations divisions (and additions) per work-item; v = 2 / (v + 1) has the fixed
   point 1. */
#define CM_DIV_STEP(v) (2.0f / (v + 1.0f))
__kernel void div_peak(__global float* out, float x, int iterations) {
  CM_CHAINS_INIT(x);
  for (int i = 0; i < iterations; ++i) {
    CM_CHAINS_STEP(CM_DIV_STEP);
  }
  CM_CHAINS_STORE(out);
}

/* 16 * NCHAINS * iterations (sqrt, then a division) pairs per work-item: whether the two share a
   unit (then 1 / pairs = 1 / sqrts + 1 / divisions). The values stay near 1 (sqrt(v) / (v + 1) + 0.5
   has the fixed point v = 1), never denormal or NaN. */
#define CM_SQRT_DIV_STEP(v) (sqrt(v) / (v + 1.0f) + 0.5f)
__kernel void sqrt_div_peak(__global float* out, float x, int iterations) {
  CM_CHAINS_INIT(x);
  for (int i = 0; i < iterations; ++i) {
    CM_CHAINS_STEP(CM_SQRT_DIV_STEP);
  }
  CM_CHAINS_STORE(out);
}
