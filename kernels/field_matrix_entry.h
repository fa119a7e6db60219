/* One entry of a mapping field matrix: the field quantity of pulse i at cortex vertex v.
   The vertex p and its unit normal n are in mesh coordinates; the pulse's pose ^M T_C is given as
   12 reals (coil_field_sum.h). The field is evaluated in the coil frame and never rotated back:
   the quantities below are rotation invariant once n is expressed in the coil frame too. */
#ifndef CM_FIELD_MATRIX_ENTRY_H
#define CM_FIELD_MATRIX_ENTRY_H
#include "cm_real.h"

/* Which scalar the map uses ([Matthaeus2008] §4.2 uses the magnitude). */
#define CM_FIELD_MAGNITUDE 0
#define CM_FIELD_NORMAL 1     /* E . n, n the outward vertex normal */
#define CM_FIELD_TANGENTIAL 2 /* |E - (E . n) n| */

/* The mesh-frame normal in the coil frame of `pose`: R^T n. */
static inline cm_vec3 cm_rotate_to_coil(CM_GLOBAL const CM_SCALAR* pose, cm_vec3 n) {
  return cm_v(pose[0] * n.x + pose[3] * n.y + pose[6] * n.z, pose[1] * n.x + pose[4] * n.y + pose[7] * n.z,
              pose[2] * n.x + pose[5] * n.y + pose[8] * n.z);
}

static inline CM_REAL cm_field_quantity(cm_vec3 e, cm_vec3 n, int kind) {
  CM_REAL en = cm_dot(e, n);
  if (kind == CM_FIELD_NORMAL) return en;
  if (kind == CM_FIELD_TANGENTIAL) {
    cm_vec3 t = cm_sub(e, cm_scale(n, en));
    return sqrt(cm_dot(t, t));
  }
  return sqrt(cm_dot(e, e));
}

#endif
