/* Memory layout of coil elements, shared by the host packing code and the OpenCL kernels.
   Each ring and dipole is CM_ELEMENT_STRIDE consecutive reals (a segment CM_SEG_STRIDE) in the coil frame: positions in
   mm, weights in ampere-turns per ampere of coil current, dipole moments in A*m^2 per ampere. */
#ifndef CM_COIL_LAYOUT_H
#define CM_COIL_LAYOUT_H

#define CM_ELEMENT_STRIDE 8

/* Straight segment from a to b carrying weight w, CM_SEG_STRIDE reals; precomputed by the packer:
   L = |b - a|, the A factor f = 1e-7 w (b - a) (T*m per ampere per mm of log-ratio-per-length, see
   cm_segment_far_log_ratio_per_length), and run = how many segments from this one on form a polyline
   (each starts exactly where the previous one ends; at least 1), so that the kernels chain them
   without comparing end points. */
#define CM_SEG_STRIDE 12
#define CM_SEG_AX 0
#define CM_SEG_AY 1
#define CM_SEG_AZ 2
#define CM_SEG_BX 3
#define CM_SEG_BY 4
#define CM_SEG_BZ 5
#define CM_SEG_W 6
#define CM_SEG_L 7
#define CM_SEG_FX 8
#define CM_SEG_FY 9
#define CM_SEG_FZ 10
#define CM_SEG_RUN 11

/* Circular loop: centre c, unit normal n (current counter-clockwise about n for w > 0), radius. */
#define CM_RING_CX 0
#define CM_RING_CY 1
#define CM_RING_CZ 2
#define CM_RING_NX 3
#define CM_RING_NY 4
#define CM_RING_NZ 5
#define CM_RING_RADIUS 6
#define CM_RING_W 7

/* Magnetic dipole at p with moment m. */
#define CM_DIP_PX 0
#define CM_DIP_PY 1
#define CM_DIP_PZ 2
#define CM_DIP_MX 3
#define CM_DIP_MY 4
#define CM_DIP_MZ 5

/* Which quantity a field evaluation returns (E is -dI/dt times A, applied by the caller). */
#define CM_QUANTITY_A 0
#define CM_QUANTITY_B 1

/* Poses passed to kernels: 12 reals, rotation row-major then translation (coil -> world). */
#define CM_POSE_STRIDE 12

#endif
