/* Portable scalar and 3-vector helpers shared by the C++ reference (CM_REAL = double) and the
   OpenCL kernels (CM_REAL = float). Written in the common subset of C++17 and OpenCL C 1.2 so that
   every field formula exists exactly once. */
#ifndef CM_REAL_H
#define CM_REAL_H

/* CM_SCALAR is the storage type of coil elements, poses and grids; CM_REAL the type of values that
   depend on the field point. Kernels that define CM_LANES (before including this header) evaluate
   CM_LANES field points at once in float vectors, which vectorises on CPU OpenCL drivers (PoCL)
   where the implicit work-item vectoriser does not; the same formulas then run per lane.
   CM_MASK holds comparison results (1/0 on scalars, -1/0 per lane on vectors): use it only in
   conditions and ?: selections. */
#ifdef __OPENCL_VERSION__
#define CM_SCALAR float
#define CM_GLOBAL __global
#if defined(CM_LANES) && CM_LANES == 16
#define CM_REAL float16
#define CM_MASK int16
#define CM_INT int16
#define CM_AS_INT as_int16
#define CM_AS_REAL as_float16
#define CM_INT_TO_REAL convert_float16
#define CM_ALL(x) all(x)
#elif defined(CM_LANES)
#error "CM_LANES must be 16 or undefined"
#else
#define CM_REAL float
#define CM_MASK int
#define CM_INT int
#define CM_AS_INT as_int
#define CM_AS_REAL as_float
#define CM_INT_TO_REAL(x) ((float)(x))
#define CM_ALL(x) (x)
#endif
#else
#include <math.h>
#ifndef CM_REAL
#define CM_REAL double
#endif
#define CM_SCALAR double
#define CM_MASK int
#define CM_ALL(x) (x)
#define CM_GLOBAL
#endif

/* Literals in the precision of CM_REAL: a bare 0.5 would make an OpenCL kernel compute in double. */
#define CM_C(x) ((CM_REAL)((CM_SCALAR)(x)))
#define CM_PI CM_C(3.14159265358979323846)
#ifdef __OPENCL_VERSION__
#define CM_EPSILON FLT_EPSILON
#else
#define CM_EPSILON 2.220446049250313e-16
#endif

typedef struct {
  CM_REAL x, y, z;
} cm_vec3;

/* log1p. PoCL's library log/log1p are scalar calls that cost more than the rest of a segment
   evaluation, and a float division costs ~6 FMAs of throughput (bench machine), so the device uses its
   own, division-free: u = 1 + x = m 2^e with m in [sqrt(1/2), sqrt(2)), ln m by the Cephes logf
   polynomial (S. L. Moshier, Cephes Math Library, logf.c: relative error ~1 ulp on that range;
   [Moshier1989]) evaluated in Estrin's scheme (depth 4 instead of Horner's 8: the loop over segments
   is latency-bound otherwise), ln u = ln m + e ln 2 (ln 2 split in two parts), and the rounding of
   1 + x corrected to first order, log1p(x) = ln u - ((u - 1) - x) / u. The correction is itself at
   most eps/2, so 1/u to 12 % suffices: 1.5 - 0.5 u on [1, 3] (dropped beyond, where ln u > 1).
   Valid for x >= 0 (what the segment formula needs). */
#ifdef __OPENCL_VERSION__
static inline CM_REAL cm_log1p(CM_REAL x) {
  CM_REAL u = 1.0f + x;
  CM_REAL rounding = (u - 1.0f) - x;
  CM_INT bits = CM_AS_INT(u);
  CM_INT e = ((bits >> 23) & 0xff) - 126;
  CM_REAL m = CM_AS_REAL((bits & 0x007fffff) | 0x3f000000); /* [0.5, 1) */
  CM_MASK low = m < 0.70710678f;
  e = e - (low ? (CM_INT)1 : (CM_INT)0);
  CM_REAL t = low ? m + m - 1.0f : m - 1.0f; /* [-0.2929, 0.4142] */
  CM_REAL z = t * t, z2 = z * z;
  CM_REAL p01 = fma(t, CM_C(-2.4999993993e-1f), CM_C(3.3333331174e-1f)),
          p23 = fma(t, CM_C(-1.6668057665e-1f), CM_C(2.0000714765e-1f));
  CM_REAL p45 = fma(t, CM_C(-1.2420140846e-1f), CM_C(1.4249322787e-1f)),
          p67 = fma(t, CM_C(-1.1514610310e-1f), CM_C(1.1676998740e-1f));
  CM_REAL p = fma(z2, fma(z2, CM_C(7.0376836292e-2f), fma(z, p67, p45)), fma(z, p23, p01));
  CM_REAL fe = CM_INT_TO_REAL(e);
  CM_REAL y = t * z * p - 2.12194440e-4f * fe - 0.5f * z;
  CM_REAL ln_u = t + y + 0.693359375f * fe;
  CM_REAL inv_u = 1.5f - 0.5f * u;
  return ln_u - rounding * (inv_u > 0.0f ? inv_u : 0.0f);
}
#else
static inline double cm_log1p(double x) { return log1p(x); }
#endif

static inline cm_vec3 cm_v(CM_REAL x, CM_REAL y, CM_REAL z) {
  cm_vec3 r;
  r.x = x;
  r.y = y;
  r.z = z;
  return r;
}
static inline cm_vec3 cm_add(cm_vec3 a, cm_vec3 b) { return cm_v(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline cm_vec3 cm_sub(cm_vec3 a, cm_vec3 b) { return cm_v(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline cm_vec3 cm_scale(cm_vec3 a, CM_REAL s) { return cm_v(a.x * s, a.y * s, a.z * s); }
static inline CM_REAL cm_dot(cm_vec3 a, cm_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline cm_vec3 cm_cross(cm_vec3 a, cm_vec3 b) {
  return cm_v(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline cm_vec3 cm_zero3(void) { return cm_v(CM_C(0), CM_C(0), CM_C(0)); }

/* A field point closer than this to a filament (segment, ring) or dipole gets no contribution
   from that element: the ideal filament's field is singular there, and zero is the documented,
   deterministic, finite answer. */
#define CM_WIRE_EPS_MM CM_C(1e-6)

#endif
