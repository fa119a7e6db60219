/* Limits of the OpenCL device for the cost model of the field paths (bench/machine_limits.h):
   memory bandwidth (the STREAM triad [McCalpin1995]), fused multiply-add throughput, and the
   throughput of one square root followed by one division (the two long-latency operations of every
   field kernel). Each work-item runs independent chains, so latency is hidden and the figures are
   throughputs; results are written so that no work can be removed. */

/* a = b + s c: 12 bytes moved per element (two loads, one store; float). */
__kernel void triad(__global float* a, __global const float* b, __global const float* c, float s, int n) {
  int i = get_global_id(0);
  if (i < n) a[i] = b[i] + s * c[i];
}

/* 16 chains x `iterations` FMAs per work-item: 32 * iterations flops. */
__kernel void fma_peak(__global float* out, float x, int iterations) {
  float v0 = x, v1 = x + 1e-3f, v2 = x + 2e-3f, v3 = x + 3e-3f, v4 = x + 4e-3f, v5 = x + 5e-3f, v6 = x + 6e-3f,
        v7 = x + 7e-3f, v8 = x + 8e-3f, v9 = x + 9e-3f, v10 = x + 1e-2f, v11 = x + 1.1e-2f, v12 = x + 1.2e-2f,
        v13 = x + 1.3e-2f, v14 = x + 1.4e-2f, v15 = x + 1.5e-2f;
  const float m = 0.9999999f, c = 1e-7f;
  for (int i = 0; i < iterations; ++i) {
    v0 = fma(v0, m, c); v1 = fma(v1, m, c); v2 = fma(v2, m, c); v3 = fma(v3, m, c);
    v4 = fma(v4, m, c); v5 = fma(v5, m, c); v6 = fma(v6, m, c); v7 = fma(v7, m, c);
    v8 = fma(v8, m, c); v9 = fma(v9, m, c); v10 = fma(v10, m, c); v11 = fma(v11, m, c);
    v12 = fma(v12, m, c); v13 = fma(v13, m, c); v14 = fma(v14, m, c); v15 = fma(v15, m, c);
  }
  out[get_global_id(0)] = v0 + v1 + v2 + v3 + v4 + v5 + v6 + v7 + v8 + v9 + v10 + v11 + v12 + v13 + v14 + v15;
}

/* 4 chains x `iterations` (sqrt, then a division) per work-item: 4 * iterations pairs. The values
   stay near 1 (sqrt(v) / (v + 1) + 0.5 has the fixed point v = 1), never denormal or NaN. */
__kernel void sqrt_div_peak(__global float* out, float x, int iterations) {
  float v0 = x, v1 = x + 0.1f, v2 = x + 0.2f, v3 = x + 0.3f;
  for (int i = 0; i < iterations; ++i) {
    v0 = sqrt(v0) / (v0 + 1.0f) + 0.5f;
    v1 = sqrt(v1) / (v1 + 1.0f) + 0.5f;
    v2 = sqrt(v2) / (v2 + 1.0f) + 0.5f;
    v3 = sqrt(v3) / (v3 + 1.0f) + 0.5f;
  }
  out[get_global_id(0)] = v0 + v1 + v2 + v3;
}
