/* exp for the statistics kernels, in the common subset of C++17 and OpenCL C like cm_real.h.
   On the device cm_exp(x) = 2^(x log2 e) by range reduction to n + f, |f| <= 1/2, and the Cephes
   exp2f polynomial on f ([Moshier1989], Cephes exp2f.c: ~2 ulp), the power 2^n added to the
   exponent bits; n = round(x log2 e) by the 1.5 * 2^23 shifter. The argument is clamped to
   [-87, 87] (|x| log2 e <= 125.6, so 2^n stays a normal float and no overflow, NaN or denormal path
   is needed); the float product x log2 e adds a relative error of up to ~6e-7 for |x| <= 10 and
   ~5e-6 at |x| = 87. It exists because PoCL emulates exp, rint and rounding conversions on vectors
   with compares and blends (read off perf annotate of the regression kernel). On the host: exp. */
#ifndef CM_EXP_H
#define CM_EXP_H

#include "cm_real.h"

#ifdef __OPENCL_VERSION__
static inline CM_REAL cm_exp(CM_REAL x) {
  const CM_REAL z = fmin(fmax(x, -87.0f), 87.0f) * 1.44269504088896341f;
  /* n = round(z) by the 1.5 * 2^23 shifter: conversions with rounding are emulated on PoCL's vectors. */
  const CM_REAL shifted = z + 12582912.0f;
  const CM_REAL f = z - (shifted - 12582912.0f);
  CM_REAL p = 1.535336188319500e-4f;
  p = p * f + 1.339887440266574e-3f;
  p = p * f + 9.618437357674640e-3f;
  p = p * f + 5.550332471162809e-2f;
  p = p * f + 2.402264791363012e-1f;
  p = p * f + 6.931472028550421e-1f;
  p = p * f + 1.0f;
  return CM_AS_REAL(CM_AS_INT(p) + ((CM_AS_INT(shifted) - 0x4B400000) << 23));
}
#else
static inline double cm_exp(double x) { return exp(x); }
#endif

#endif
