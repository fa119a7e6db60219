/* Per-vertex regression of the responses on the field, the models of pyNIBS [Numssen2021]:
     linear    y = intercept + slope x
     exp       y = y0 + exp(r (x - x0))                       (pyNIBS "exp")
     sigmoid4  y = y0 + (amp - y0) / (1 + exp(-r (x - x0)))   (pyNIBS "sigmoid4")
   fitted by least squares, and the coefficient of determination R^2 = 1 - SS_res / SS_tot of the
   best fit. The fit runs in normalised coordinates, u = (x - lo) / (hi - lo) in [0, 1] with the
   vertex's field range [lo, hi], and t = (y - mean y) / s (the per-muscle centred, scaled
   responses yc of PreparedResponses, in [-1, 1]); R^2 is invariant to both. Normalised models and
   their box bounds (what the fit, its tests and the SciPy reference use):
     exp       t = b0 + a exp(c u),                c in [0, 20], a in [0, 4], b0 in [-2, 2]
     sigmoid4  t = b0 + (b1 - b0) / (1 + exp(-c (u - u0))),
                                                   u0 in [0, 1], c in [0, 100], b1, b0 in [-2, 2]
   (x0 of the sigmoid lies within the vertex's field range; r >= 0: the MEP rises with the field.)
   Linear has the closed form. The others: bounded Levenberg-Marquardt (cm_reg_lm) from several
   starts, CM_REG_ITERATIONS steps at most from each, one model evaluation per step: exp from its three
   fixed starts; sigmoid4 from two fixed ones (u0 = 0.5, 0.25), the best step function over
   CM_REG_SPLITS thresholds and the best sigmoid of a (c, u0) grid. The best start wins. A vertex stops
   early once a step lowers the cost by less than CM_REG_FTOL of it (SciPy's ftol) or its damping exceeds 1e4.
   Parameters are returned in the original units (x in the field unit, y in the response unit):
     linear    p = (slope, intercept)
     exp       p = (x0, r, y0)       (r = 0, x0 = lo when the fit is a constant: a = 0 or c = 0)
     sigmoid4  p = (x0, r, amp, y0)
   A constant field at the vertex (!(hi > lo)) gives R^2 = 0 and zero parameters.
   The nonlinear fit is branch-free per vertex (masks and ?: selections; a vertex that has stopped
   keeps its parameters while the others in its vector go on), so the OpenCL kernel
   kernels/stats_regression.cl runs it with CM_LANES 16: 16 vertices per work-item, one per float16
   lane (PoCL does not vectorise it otherwise: 40x slower). Samples are read with CM_REG_X(x, k,
   stride): x[k * stride] on scalars, the 16 neighbouring vertices in lanes. Choices and their
   measurements: docs/mapping.md, "Regression maps". */
#ifndef CM_STATS_REGRESSION_H
#define CM_STATS_REGRESSION_H

#include "cm_exp.h"
#include "stats_common.h"

#define CM_REG_LINEAR 0
#define CM_REG_EXP 1
#define CM_REG_SIGMOID4 2
#define CM_REG_MAX_PARAMS 4
#define CM_REG_ITERATIONS 40
#define CM_REG_FTOL 1e-6
#define CM_REG_SPLITS 256
#define CM_REG_GRID_C 3
#define CM_REG_GRID_U 16

#ifdef CM_LANES
#define CM_REG_X(x, k, stride) vload16(0, (x) + (long)(k) * (stride))
#else
#define CM_REG_X(x, k, stride) ((x)[(k) * (stride)])
#endif

static inline int cm_reg_n_params(int model) { return model == CM_REG_LINEAR ? 2 : model == CM_REG_EXP ? 3 : 4; }

/* Box bounds of the normalised parameters (see above). */
static inline void cm_reg_bounds(int model, CM_SCALAR* lo, CM_SCALAR* hi) {
  if (model == CM_REG_EXP) {
    lo[0] = 0, hi[0] = 20; /* c */
    lo[1] = 0, hi[1] = 4;  /* a */
    lo[2] = -2, hi[2] = 2; /* b0 */
  } else {
    lo[0] = 0, hi[0] = 1;   /* u0 */
    lo[1] = 0, hi[1] = 100; /* c */
    lo[2] = -2, hi[2] = 2;  /* b1 */
    lo[3] = -2, hi[3] = 2;  /* b0 */
  }
}

/* Start k of a model, from the range [tmin, tmax] of t (inside the bounds). */
static inline void cm_reg_start(int model, int k, CM_SCALAR tmin, CM_SCALAR tmax, CM_SCALAR* p) {
  if (model == CM_REG_EXP) {
    const CM_SCALAR c = k == 0 ? 1 : k == 1 ? 4 : 10;
    const CM_SCALAR a = (tmax - tmin) / (exp(c) - 1);
    p[0] = c;
    p[1] = a;
    p[2] = tmin - a;
  } else {
    p[0] = k == 0 ? 0.5f : k == 1 ? 0.25f : 0.75f;
    p[1] = 10;
    p[2] = tmax;
    p[3] = tmin;
  }
}

/* Loops over the parameters have compile-time bounds once the model is fixed (one kernel per model);
   the pragma makes sure they unroll, so J'J, J'r and the step stay in registers. */
#ifdef __OPENCL_VERSION__
#define CM_UNROLL _Pragma("unroll")
#define CM_INLINE static inline __attribute__((always_inline))
#else
#define CM_UNROLL
#define CM_INLINE static inline
#endif

/* Cost sum r^2 (r = f - t), J'J (row-major np x np) and J'r at p over the samples; exp. */
CM_INLINE CM_REAL cm_reg_eval_exp(CM_GLOBAL const CM_SCALAR* x, CM_LONG stride, CM_REAL lo, CM_REAL inv_range,
                                  CM_GLOBAL const CM_SCALAR* t, int n, const CM_REAL* p, CM_REAL* A, CM_REAL* g) {
  CM_UNROLL for (int i = 0; i < 9; ++i) A[i] = CM_C(0);
  CM_UNROLL for (int i = 0; i < 3; ++i) g[i] = CM_C(0);
  CM_REAL cost = CM_C(0);
  for (int k = 0; k < n; ++k) {
    const CM_REAL u = (CM_REG_X(x, k, stride) - lo) * inv_range;
    const CM_REAL e = cm_exp(p[0] * u);
    const CM_REAL j[3] = {p[1] * u * e, e, CM_C(1)};
    const CM_REAL r = p[2] + p[1] * e - t[k];
    cost += r * r;
    CM_UNROLL for (int a = 0; a < 3; ++a) {
      g[a] += j[a] * r;
      CM_UNROLL for (int b = 0; b <= a; ++b) A[a * 3 + b] += j[a] * j[b];
    }
  }
  CM_UNROLL for (int a = 0; a < 3; ++a) CM_UNROLL for (int b = a + 1; b < 3; ++b) A[a * 3 + b] = A[b * 3 + a];
  return cost;
}

/* The same for sigmoid4, p = (u0, c, b1, b0): f = b0 + (b1 - b0) s, s = 1 / (1 + e^(-c (u - u0))),
   J = (-c D s (1 - s), (u - u0) D s (1 - s), s, 1 - s) with D = b1 - b0; the 10 distinct entries of J'J
   in named accumulators. */
CM_INLINE CM_REAL cm_reg_eval_sigmoid4(CM_GLOBAL const CM_SCALAR* x, CM_LONG stride, CM_REAL lo, CM_REAL inv_range,
                                       CM_GLOBAL const CM_SCALAR* t, int n, const CM_REAL* p, CM_REAL* A, CM_REAL* g) {
  const CM_REAL u0 = p[0], c = p[1], D = p[2] - p[3];
  const CM_REAL nc = -c, ncD = -c * D;
  CM_REAL cost = CM_C(0), g0 = CM_C(0), g1 = CM_C(0), g2 = CM_C(0), g3 = CM_C(0);
  CM_REAL a00 = CM_C(0), a10 = CM_C(0), a11 = CM_C(0), a20 = CM_C(0), a21 = CM_C(0), a22 = CM_C(0), a30 = CM_C(0),
          a31 = CM_C(0), a32 = CM_C(0), a33 = CM_C(0);
  for (int k = 0; k < n; ++k) {
    const CM_REAL d = (CM_REG_X(x, k, stride) - lo) * inv_range - u0;
    const CM_REAL s = CM_C(1) / (CM_C(1) + cm_exp(nc * d));
    const CM_REAL q = CM_C(1) - s, sq = s * q;
    const CM_REAL j0 = ncD * sq, j1 = d * D * sq;
    const CM_REAL r = p[3] + D * s - t[k];
    cost += r * r;
    g0 += j0 * r;
    g1 += j1 * r;
    g2 += s * r;
    g3 += q * r;
    a00 += j0 * j0;
    a10 += j1 * j0;
    a11 += j1 * j1;
    a20 += s * j0;
    a21 += s * j1;
    a22 += s * s;
    a30 += q * j0;
    a31 += q * j1;
    a32 += q * s;
    a33 += q * q;
  }
  g[0] = g0, g[1] = g1, g[2] = g2, g[3] = g3;
  A[0] = a00, A[1] = a10, A[2] = a20, A[3] = a30;
  A[4] = a10, A[5] = a11, A[6] = a21, A[7] = a31;
  A[8] = a20, A[9] = a21, A[10] = a22, A[11] = a32;
  A[12] = a30, A[13] = a31, A[14] = a32, A[15] = a33;
  return cost;
}

CM_INLINE CM_REAL cm_reg_eval(int model, CM_GLOBAL const CM_SCALAR* x, CM_LONG stride, CM_REAL lo, CM_REAL inv_range,
                              CM_GLOBAL const CM_SCALAR* t, int n, const CM_REAL* p, CM_REAL* A, CM_REAL* g) {
  return model == CM_REG_EXP ? cm_reg_eval_exp(x, stride, lo, inv_range, t, n, p, A, g)
                             : cm_reg_eval_sigmoid4(x, stride, lo, inv_range, t, n, p, A, g);
}

/* Solves M d = rhs for the symmetric positive definite np x np M (Cholesky, in place). */
CM_INLINE void cm_reg_solve(CM_REAL* M, const CM_REAL* rhs, int np, CM_REAL* d) {
  CM_UNROLL for (int j = 0; j < np; ++j) {
    CM_REAL s = M[j * np + j];
    CM_UNROLL for (int k = 0; k < j; ++k) s -= M[j * np + k] * M[j * np + k];
    const CM_REAL l = sqrt(s > CM_C(1e-30) ? s : CM_C(1e-30));
    M[j * np + j] = l;
    CM_UNROLL for (int i = j + 1; i < np; ++i) {
      CM_REAL v = M[i * np + j];
      CM_UNROLL for (int k = 0; k < j; ++k) v -= M[i * np + k] * M[j * np + k];
      M[i * np + j] = v / l;
    }
  }
  CM_UNROLL for (int i = 0; i < np; ++i) {
    CM_REAL v = rhs[i];
    CM_UNROLL for (int k = 0; k < i; ++k) v -= M[i * np + k] * d[k];
    d[i] = v / M[i * np + i];
  }
  CM_UNROLL for (int i = np - 1; i >= 0; --i) {
    CM_REAL v = d[i];
    CM_UNROLL for (int k = i + 1; k < np; ++k) v -= M[k * np + i] * d[k];
    d[i] = v / M[i * np + i];
  }
}

/* Bounded Levenberg-Marquardt, at most CM_REG_ITERATIONS steps from p (updated in place), damping
   lambda from 1e-2: one model evaluation per step; solve (J'J + lambda diag(J'J)) d = -J'r with the
   parameters at an active bound held fixed, clamp the step into the box, accept it when the cost
   falls (lambda / 3), else lambda * 4. A lane stops (its parameters no longer change) once a step
   lowers the cost by less than CM_REG_FTOL of it or lambda exceeds 1e4; the loop ends when every lane has
   stopped.
   Lanes in `done` (constant field) never move. Returns the cost at p. */
CM_INLINE CM_REAL cm_reg_lm(int model, CM_GLOBAL const CM_SCALAR* x, CM_LONG stride, CM_REAL lo, CM_REAL inv_range,
                            CM_GLOBAL const CM_SCALAR* t, int n, CM_MASK done, const CM_SCALAR* blo,
                            const CM_SCALAR* bhi, CM_REAL* p) {
  const int np = cm_reg_n_params(model);
  CM_REAL pt[CM_REG_MAX_PARAMS], A[CM_REG_MAX_PARAMS * CM_REG_MAX_PARAMS], g[CM_REG_MAX_PARAMS],
      At[CM_REG_MAX_PARAMS * CM_REG_MAX_PARAMS], gt[CM_REG_MAX_PARAMS], M[CM_REG_MAX_PARAMS * CM_REG_MAX_PARAMS],
      rhs[CM_REG_MAX_PARAMS], d[CM_REG_MAX_PARAMS];
  CM_MASK held[CM_REG_MAX_PARAMS];
  CM_REAL cost = cm_reg_eval(model, x, stride, lo, inv_range, t, n, p, A, g);
  CM_REAL lambda = CM_C(1e-2);
  for (int it = 0; it < CM_REG_ITERATIONS; ++it) {
    if (CM_ALL(done)) break;
    /* A parameter at a bound that the descent direction -g pushes outward is held fixed. */
    CM_UNROLL for (int a = 0; a < np; ++a) held[a] =
        (p[a] <= blo[a] && g[a] > CM_C(0)) || (p[a] >= bhi[a] && g[a] < CM_C(0));
    CM_UNROLL for (int a = 0; a < np; ++a) {
      CM_UNROLL for (int b = 0; b < np; ++b) M[a * np + b] = (held[a] || held[b]) ? CM_C(0) : A[a * np + b];
      M[a * np + a] = held[a] ? CM_C(1) : A[a * np + a] * (CM_C(1) + lambda) + CM_C(1e-9);
      rhs[a] = held[a] ? CM_C(0) : -g[a];
    }
    cm_reg_solve(M, rhs, np, d);
    CM_UNROLL for (int i = 0; i < np; ++i) {
      const CM_REAL v = p[i] + d[i];
      pt[i] = v < CM_C(blo[i]) ? CM_C(blo[i]) : v > CM_C(bhi[i]) ? CM_C(bhi[i]) : v;
    }
    const CM_REAL ct = cm_reg_eval(model, x, stride, lo, inv_range, t, n, pt, At, gt);
    const CM_MASK better = ct < cost && !done;
    const CM_MASK converged = (better && cost - ct <= CM_C(CM_REG_FTOL) * ct) || lambda > CM_C(1e4);
    CM_UNROLL for (int i = 0; i < np; ++i) {
      p[i] = better ? pt[i] : p[i];
      g[i] = better ? gt[i] : g[i];
    }
    CM_UNROLL for (int i = 0; i < np * np; ++i) A[i] = better ? At[i] : A[i];
    cost = better ? ct : cost;
    lambda = done     ? lambda
             : better ? fmax(lambda * CM_C(0.3333333333333333), CM_C(1e-7))
                      : fmin(lambda * CM_C(4), CM_C(1e7));
    done = done || converged;
  }
  return cost;
}

/* Nonlinear models (exp, sigmoid4) at one vertex (or one per lane): returns R^2, writes the
   parameters in original units to out[0 .. np). t, syy: centred scaled responses and sum t^2 (> 0);
   ymean, yscale: mean(y) and the scale s; tmin, tmax: the range of t. */
static inline CM_REAL cm_regression_nonlinear(int model, CM_GLOBAL const CM_SCALAR* x, CM_LONG stride,
                                              CM_GLOBAL const CM_SCALAR* t, CM_SCALAR syy, CM_SCALAR ymean,
                                              CM_SCALAR yscale, CM_SCALAR tmin, CM_SCALAR tmax, int n, CM_REAL* out) {
  const int np = cm_reg_n_params(model);
  CM_REAL lo = CM_REG_X(x, 0, stride), hi = lo;
  for (int k = 1; k < n; ++k) {
    const CM_REAL v = CM_REG_X(x, k, stride);
    lo = v < lo ? v : lo;
    hi = v > hi ? v : hi;
  }
  const CM_MASK ok = hi > lo;
  const CM_REAL range = ok ? hi - lo : CM_C(1), inv_range = ok ? CM_C(1) / range : CM_C(0);
  CM_SCALAR blo[CM_REG_MAX_PARAMS], bhi[CM_REG_MAX_PARAMS];
  cm_reg_bounds(model, blo, bhi);
  CM_REAL best[CM_REG_MAX_PARAMS];
  CM_REAL best_cost = CM_C(syy); /* the constant fit t = 0 */
  for (int i = 0; i < CM_REG_MAX_PARAMS; ++i) best[i] = CM_C(0);
  /* sigmoid4, one more start: the best two-level step t = b0 (u < q), b1 (u >= q) over the
     thresholds q = (j + 1/2) / CM_REG_SPLITS, started at the slope bound c = 100. Noise vertices' best fits are
     often such steps, which the fixed starts miss (docs/statistics.md, Regression). */
  CM_REAL split_u0 = CM_C(0.5), split_b0 = CM_C(tmin), split_b1 = CM_C(tmax);
  if (model == CM_REG_SIGMOID4) {
    /* Sample k lies below q_j for every j >= first_k = floor(u_k CM_REG_SPLITS + 1/2) (clamped to
       [0, CM_REG_SPLITS]): a histogram of the counts and sums of t over first_k, then one pass over the
       thresholds with running sums (O(n + CM_REG_SPLITS) instead of a pass over the samples per threshold). */
    CM_REAL count[CM_REG_SPLITS + 1], sum[CM_REG_SPLITS + 1];
    for (int j = 0; j <= CM_REG_SPLITS; ++j) count[j] = sum[j] = CM_C(0);
    CM_REAL split_cost = CM_C(syy) * CM_C(2), st = CM_C(0);
    for (int k = 0; k < n; ++k) {
      const CM_REAL b =
          fmin(fmax(floor((CM_REG_X(x, k, stride) - lo) * inv_range * CM_C(CM_REG_SPLITS) + CM_C(0.5)), CM_C(0)),
               CM_C(CM_REG_SPLITS));
      st += CM_C(t[k]);
#ifdef CM_LANES
      /* Lanes fall into different bins: scattered lane by lane (element l of count[b] is ((float*)count)[b * 16 + l]).
       */
      int bin[16];
      vstore16(convert_int16(b), 0, bin);
      __private float* cl = (__private float*)count;
      __private float* sl = (__private float*)sum;
      for (int l = 0; l < 16; ++l) {
        cl[bin[l] * 16 + l] += 1.0f;
        sl[bin[l] * 16 + l] += t[k];
      }
#else
      count[(int)b] += 1;
      sum[(int)b] += t[k];
#endif
    }
    CM_REAL nb = CM_C(0), sb = CM_C(0);
    for (int j = 0; j < CM_REG_SPLITS; ++j) {
      const CM_SCALAR q = ((CM_SCALAR)j + (CM_SCALAR)0.5) / (CM_SCALAR)CM_REG_SPLITS;
      nb += count[j];
      sb += sum[j];
      const CM_REAL na = CM_C(n) - nb, sa = st - sb;
      const CM_REAL mb = nb > CM_C(0) ? sb / fmax(nb, CM_C(1)) : CM_C(0),
                    ma = na > CM_C(0) ? sa / fmax(na, CM_C(1)) : CM_C(0);
      const CM_REAL cost = CM_C(syy) - mb * sb - ma * sa;
      const CM_MASK better = cost < split_cost;
      split_cost = better ? cost : split_cost;
      split_u0 = better ? CM_C(q) : split_u0;
      split_b0 = better ? mb : split_b0;
      split_b1 = better ? ma : split_b1;
    }
  }
  /* sigmoid4, one more start: the best smooth sigmoid over a grid of CM_REG_GRID_C slopes c x
     CM_REG_GRID_U midpoints u0, with b0 and b1 by linear least squares at each (variable projection:
     t ~ b0 + (b1 - b0) s(u)); clamped into the box. Finds the smooth optima that local descent from
     the fixed starts can miss (docs/mapping.md, Regression maps). */
  CM_REAL grid_u0 = CM_C(0.5), grid_c = CM_C(10), grid_b0 = CM_C(tmin), grid_b1 = CM_C(tmax);
  if (model == CM_REG_SIGMOID4) {
    CM_REAL grid_cost = CM_C(syy) * CM_C(2);
    CM_REAL tsum = CM_C(0);
    for (int k = 0; k < n; ++k) tsum += CM_C(t[k]);
    for (int ci = 0; ci < CM_REG_GRID_C; ++ci) {
      const CM_SCALAR c = ci == 0 ? (CM_SCALAR)4 : ci == 1 ? (CM_SCALAR)12 : (CM_SCALAR)36;
      for (int j = 0; j < CM_REG_GRID_U; ++j) {
        const CM_SCALAR q = ((CM_SCALAR)j + (CM_SCALAR)0.5) / (CM_SCALAR)CM_REG_GRID_U;
        CM_REAL S = CM_C(0), SS = CM_C(0), ST = CM_C(0);
        for (int k = 0; k < n; ++k) {
          const CM_REAL sk =
              CM_C(1) / (CM_C(1) + cm_exp(-CM_C(c) * ((CM_REG_X(x, k, stride) - lo) * inv_range - CM_C(q))));
          S += sk;
          SS += sk * sk;
          ST += sk * CM_C(t[k]);
        }
        const CM_REAL det = CM_C(n) * SS - S * S;
        const CM_MASK solvable = det > CM_C(1e-9) * CM_C(n) * CM_C(n);
        const CM_REAL safe = solvable ? det : CM_C(1);
        const CM_REAL D = (CM_C(n) * ST - S * tsum) / safe, b0 = (tsum - D * S) / CM_C(n);
        const CM_REAL cost = CM_C(syy) - (b0 * tsum + D * ST);
        const CM_MASK better = solvable && cost < grid_cost;
        grid_cost = better ? cost : grid_cost;
        grid_u0 = better ? CM_C(q) : grid_u0;
        grid_c = better ? CM_C(c) : grid_c;
        grid_b0 = better ? b0 : grid_b0;
        grid_b1 = better ? b0 + D : grid_b1;
      }
    }
  }
  /* The starts: exp's three fixed ones; sigmoid4's fixed u0 = 0.5 and 0.25 (the third, u0 = 0.75, was
     uniquely best at 1 of 2,000 vertices and is left out: docs/mapping.md), the split and the grid. */
  const int n_fixed = model == CM_REG_SIGMOID4 ? 2 : 3;
  const int n_starts = model == CM_REG_SIGMOID4 ? n_fixed + 2 : n_fixed;
  for (int s = 0; s < n_starts; ++s) {
    CM_REAL p[CM_REG_MAX_PARAMS];
    CM_SCALAR p0[CM_REG_MAX_PARAMS];
    cm_reg_start(model, s < n_fixed ? s : 0, tmin, tmax, p0);
    CM_UNROLL for (int i = 0; i < np; ++i) p[i] = CM_C(p0[i] < blo[i] ? blo[i] : p0[i] > bhi[i] ? bhi[i] : p0[i]);
    if (s >= n_fixed) {
      const int split = s == n_fixed;
      p[0] = split ? split_u0 : grid_u0;
      p[1] = split ? CM_C(100) : grid_c;
      p[2] = fmin(fmax(split ? split_b1 : grid_b1, CM_C(-2)), CM_C(2));
      p[3] = fmin(fmax(split ? split_b0 : grid_b0, CM_C(-2)), CM_C(2));
    }
    const CM_REAL cost = cm_reg_lm(model, x, stride, lo, inv_range, t, n, !ok, blo, bhi, p);
    const CM_MASK better = cost < best_cost;
    best_cost = better ? cost : best_cost;
    CM_UNROLL for (int i = 0; i < np; ++i) best[i] = better ? p[i] : best[i];
  }
  if (model == CM_REG_EXP) {
    const CM_REAL c = best[0], a = best[1];
    const CM_MASK flat = !(c > CM_C(0)) || !(a > CM_C(0));
    const CM_REAL safe_c = flat ? CM_C(1) : c, safe_a = flat ? CM_C(1) : a;
    out[0] = flat ? lo : lo - range * log(CM_C(yscale) * safe_a) / safe_c; /* x0 */
    out[1] = flat ? CM_C(0) : c * inv_range;                               /* r */
    out[2] = CM_C(ymean) + CM_C(yscale) * (flat ? best[2] + a : best[2]);  /* y0 */
  } else {
    out[0] = lo + range * best[0];
    out[1] = best[1] * inv_range;
    out[2] = CM_C(ymean) + CM_C(yscale) * best[2];
    out[3] = CM_C(ymean) + CM_C(yscale) * best[3];
  }
  CM_UNROLL for (int i = 0; i < np; ++i) out[i] = ok ? out[i] : CM_C(0);
  const CM_REAL r2 = CM_C(1) - best_cost / CM_C(syy);
  return ok && r2 > CM_C(0) ? r2 : CM_C(0);
}

#ifndef CM_LANES
/* Linear model, closed form: R^2 = rho^2; out = (slope, intercept). Constant x: 0. */
static inline CM_REAL cm_regression_linear(CM_GLOBAL const CM_REAL* x, CM_LONG stride, CM_GLOBAL const CM_REAL* t,
                                           CM_REAL syy, CM_REAL ymean, CM_REAL yscale, int n, CM_REAL* out) {
  CM_REAL lo, hi;
  cm_stats_range(x, stride, n, &lo, &hi);
  out[0] = CM_C(0);
  out[1] = CM_C(0);
  if (!(hi > lo) || !(syy > CM_C(0))) return CM_C(0);
  const CM_REAL inv_range = CM_C(1) / (hi - lo);
  CM_REAL su = CM_C(0);
  for (int k = 0; k < n; ++k) su += (x[k * stride] - lo) * inv_range;
  const CM_REAL um = su / (CM_REAL)n;
  CM_REAL suu = CM_C(0), sut = CM_C(0);
  for (int k = 0; k < n; ++k) {
    const CM_REAL d = (x[k * stride] - lo) * inv_range - um;
    suu += d * d;
    sut += d * t[k];
  }
  if (!(suu > CM_C(0))) return CM_C(0);
  const CM_REAL m = sut / suu; /* t has mean 0: the normalised intercept is -m um */
  const CM_REAL slope = m * yscale * inv_range;
  out[0] = slope;
  out[1] = ymean - yscale * m * um - slope * lo;
  const CM_REAL r2 = sut * sut / (suu * syy);
  return r2 < CM_C(1) ? r2 : CM_C(1);
}
#endif

#endif
