/* The field of a whole coil at one point: the sum over its packed segments, rings and dipoles
   (layout in coil_layout.h). Used by the OpenCL kernels and, with CM_REAL = double, by the CPU
   reference, so both evaluate literally the same expressions (except the device's far form of the
   segments' A, cm_coil_segments_A_far, whose general form is the reference's). */
#ifndef CM_COIL_FIELD_SUM_H
#define CM_COIL_FIELD_SUM_H
#include "cm_real.h"
#include "coil_layout.h"
#include "dipole_field.h"
#include "ring_field.h"
#include "segment_field.h"

static inline cm_vec3 cm_element_vec(CM_GLOBAL const CM_SCALAR* e, int offset) {
  return cm_v((CM_REAL)(e[offset]), (CM_REAL)(e[offset + 1]), (CM_REAL)(e[offset + 2]));
}

/* The number of segments of the polyline that starts at segment i (CM_SEG_RUN, clamped to what is
   left so that a corrupt buffer cannot loop). */
static inline int cm_segment_run(CM_GLOBAL const CM_SCALAR* segments, int i, int n_segments) {
  int run = (int)(segments[i * CM_SEG_STRIDE + CM_SEG_RUN]);
  return run < 1 ? 1 : run > n_segments - i ? n_segments - i : run;
}

#ifdef CM_LANES
/* Points per polyline chunk of cm_coil_segments_A_far: the square roots of a chunk's vertices are taken
   in one loop and its divisions and series in a second, so that neither waits on the other's latency
   (one loop doing both was latency-bound on a CPU, ~3x slower). */
#define CM_SEGMENT_CHUNK 16

/* A (T*m per ampere) of all segments at the lanes r, by cm_segment_far_log_ratio_per_length; *far:
   whether every lane was far from every segment (otherwise the sum is not valid and the caller
   evaluates the general form). Device code (CM_LANES) only; the CPU reference keeps the general form. */
static inline cm_vec3 cm_coil_segments_A_far(cm_vec3 r, CM_GLOBAL const CM_SCALAR* segments, int n_segments,
                                             CM_MASK* far) {
  cm_vec3 sum = cm_zero3();
  CM_MASK all_far = (CM_MASK)(-1);
  CM_REAL R[CM_SEGMENT_CHUNK + 1];
  for (int i = 0; i < n_segments;) {
    const int run = cm_segment_run(segments, i, n_segments);
    CM_GLOBAL const CM_SCALAR* e = segments + i * CM_SEG_STRIDE;
    cm_vec3 d1 = cm_sub(r, cm_element_vec(e, CM_SEG_AX));
    R[0] = sqrt(cm_dot(d1, d1));
    for (int done = 0; done < run;) {
      const int k = run - done < CM_SEGMENT_CHUNK ? run - done : CM_SEGMENT_CHUNK;
      CM_GLOBAL const CM_SCALAR* c = e + done * CM_SEG_STRIDE;
      for (int j = 0; j < k; ++j) {
        cm_vec3 d2 = cm_sub(r, cm_element_vec(c + j * CM_SEG_STRIDE, CM_SEG_BX));
        R[j + 1] = sqrt(cm_dot(d2, d2));
      }
      for (int j = 0; j < k; ++j) {
        CM_GLOBAL const CM_SCALAR* cj = c + j * CM_SEG_STRIDE;
        cm_segment_far_log t = cm_segment_far_log_ratio_per_length(R[j], R[j + 1], cj[CM_SEG_L]);
        all_far = all_far & t.far;
        sum.x = fma((CM_REAL)(cj[CM_SEG_FX]), t.per_length, sum.x);
        sum.y = fma((CM_REAL)(cj[CM_SEG_FY]), t.per_length, sum.y);
        sum.z = fma((CM_REAL)(cj[CM_SEG_FZ]), t.per_length, sum.z);
      }
      done += k;
      R[0] = R[k];
    }
    i += run;
  }
  *far = all_far;
  return sum;
}
#endif

#ifdef CM_LANES
/* A (T*m per ampere) of all dipoles at the lanes r, as cm_dipole_A, with each dipole's factor computed
   one dipole ahead of its accumulation (program order), so that the out-of-order window holds the next
   square root and division instead of additions waiting on the current ones (1.65e9 -> 1.9e9 dipole *
   points per CPU-second on the benchmark's case). Device code (CM_LANES). */
static inline cm_vec3 cm_coil_dipoles_A(cm_vec3 r, CM_GLOBAL const CM_SCALAR* dipoles, int n_dipoles) {
  cm_vec3 sum = cm_zero3();
  if (n_dipoles <= 0) return sum;
  cm_vec3 d = cm_sub(r, cm_element_vec(dipoles, CM_DIP_PX));
  CM_REAL f = cm_dipole_A_factor(cm_dot(d, d));
  for (int i = 0; i < n_dipoles; ++i) {
    CM_GLOBAL const CM_SCALAR* e = dipoles + i * CM_ELEMENT_STRIDE;
    /* the next dipole (the last one again at the end: its factor is then not used) */
    cm_vec3 dn = cm_sub(r, cm_element_vec(e + (i + 1 < n_dipoles ? CM_ELEMENT_STRIDE : 0), CM_DIP_PX));
    CM_REAL fn = cm_dipole_A_factor(cm_dot(dn, dn));
    cm_vec3 mxd = cm_cross(cm_element_vec(e, CM_DIP_MX), d);
    sum.x = fma(mxd.x, f, sum.x);
    sum.y = fma(mxd.y, f, sum.y);
    sum.z = fma(mxd.z, f, sum.z);
    d = dn;
    f = fn;
  }
  return sum;
}
#endif

/* r in the coil frame (mm); quantity CM_QUANTITY_A (T*m/A) or CM_QUANTITY_B (T/A). On the device, A
   of the segments by cm_coil_segments_A_far when every lane is far from every segment. */
static inline cm_vec3 cm_coil_field_at(cm_vec3 r, CM_GLOBAL const CM_SCALAR* segments, int n_segments,
                                       CM_GLOBAL const CM_SCALAR* rings, int n_rings,
                                       CM_GLOBAL const CM_SCALAR* dipoles, int n_dipoles, int quantity) {
  cm_vec3 sum = cm_zero3();
  int general = 1;
#ifdef CM_LANES
  if (quantity == CM_QUANTITY_A) {
    CM_MASK far;
    sum = cm_coil_segments_A_far(r, segments, n_segments, &far);
    general = !CM_ALL(far);
    if (general) sum = cm_zero3();
  }
#endif
  /* Polylines (CM_SEG_RUN): a segment's d1 and R1 are the previous segment's d2 and R2, so only the
     first segment of a run takes the square root of its start point. */
  for (int i = 0; general && i < n_segments;) {
    const int run = cm_segment_run(segments, i, n_segments);
    CM_GLOBAL const CM_SCALAR* e = segments + i * CM_SEG_STRIDE;
    cm_vec3 d1 = cm_sub(r, cm_element_vec(e, CM_SEG_AX));
    CM_REAL R1 = sqrt(cm_dot(d1, d1));
    for (int j = 0; j < run; ++j, ++i) {
      e = segments + i * CM_SEG_STRIDE;
      cm_segment_geometry g = cm_segment_geometry_chained(d1, R1, r, cm_element_vec(e, CM_SEG_BX), e[CM_SEG_L]);
      sum = cm_add(
          sum, quantity == CM_QUANTITY_A
                   ? cm_segment_A_from(g, cm_segment_A_factor(e[CM_SEG_AX], e[CM_SEG_AY], e[CM_SEG_AZ], e[CM_SEG_BX],
                                                              e[CM_SEG_BY], e[CM_SEG_BZ], e[CM_SEG_W], e[CM_SEG_L]))
                   : cm_segment_B_from(g, e[CM_SEG_W]));
      d1 = g.d2;
      R1 = g.R2;
    }
  }
  for (int i = 0; i < n_rings; ++i) {
    CM_GLOBAL const CM_SCALAR* e = rings + i * CM_ELEMENT_STRIDE;
    cm_vec3 c = cm_element_vec(e, CM_RING_CX), n = cm_element_vec(e, CM_RING_NX);
    CM_REAL radius = (CM_REAL)(e[CM_RING_RADIUS]), w = (CM_REAL)(e[CM_RING_W]);
    sum = cm_add(sum, quantity == CM_QUANTITY_A ? cm_ring_A(r, c, n, radius, w) : cm_ring_B(r, c, n, radius, w));
  }
#ifdef CM_LANES
  if (quantity == CM_QUANTITY_A) {
    sum = cm_add(sum, cm_coil_dipoles_A(r, dipoles, n_dipoles));
    n_dipoles = 0;
  }
#endif
  for (int i = 0; i < n_dipoles; ++i) {
    CM_GLOBAL const CM_SCALAR* e = dipoles + i * CM_ELEMENT_STRIDE;
    cm_vec3 p = cm_element_vec(e, CM_DIP_PX), m = cm_element_vec(e, CM_DIP_MX);
    sum = cm_add(sum, quantity == CM_QUANTITY_A ? cm_dipole_A(r, p, m) : cm_dipole_B(r, p, m));
  }
  return sum;
}

/* Pose helpers: pose = 12 reals, R row-major then t, mapping coil -> world. */
static inline cm_vec3 cm_world_to_coil(CM_GLOBAL const CM_SCALAR* pose, cm_vec3 pw) {
  cm_vec3 d = cm_sub(pw, cm_v((CM_REAL)(pose[9]), (CM_REAL)(pose[10]), (CM_REAL)(pose[11])));
  return cm_v(pose[0] * d.x + pose[3] * d.y + pose[6] * d.z, pose[1] * d.x + pose[4] * d.y + pose[7] * d.z,
              pose[2] * d.x + pose[5] * d.y + pose[8] * d.z);
}
static inline cm_vec3 cm_coil_to_world_vector(CM_GLOBAL const CM_SCALAR* pose, cm_vec3 v) {
  return cm_v(pose[0] * v.x + pose[1] * v.y + pose[2] * v.z, pose[3] * v.x + pose[4] * v.y + pose[5] * v.z,
              pose[6] * v.x + pose[7] * v.y + pose[8] * v.z);
}

#endif
