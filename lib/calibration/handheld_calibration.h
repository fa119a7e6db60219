#pragma once
// The classical two-step coil calibration.
//   handheld_probe_calibration: [Wang2018] Eq. 15, Y = X B_a^-1 C_a, with X = ^E T_M from a hand/eye
//     calibration (QR24) and one extra tracker reading of marker B_a = ^T T_M and hand-held probe
//     C_a = ^T T_P. Returns Y = ^E T_P (mm).
//   coil_frame_from_points: [Matthaeus2008]'s pointer-defined coil frame (Eqs 3.2-3.5) returned as the
//     PACKAGE coil frame (SimNIBS: +y towards the handle, +z into the head). c0 the coil centre, c1 a
//     point towards the coil front (away from the handle), c2 a point on the right rim side (the
//     [Matthaeus2008]'s +y half plane, the side where the operator stands). [Matthaeus2008] axes are C_X = front,
//     C_Y = right (Gram-Schmidt), C_Z = C_X x C_Y (into the head); the package axes are
//     x = C_Y, y = -C_X (the handle), z = C_Z. Optional offset along z (the coil thickness, mm) for
//     points digitised on the upside. Returns the 4x4 pose of C in the frame the points are given
//     in (^T T_C for tracker coordinates); the same frame `plan target` returns (docs/planning.md).
#include "core/rigid_transform.h"

namespace cm::calibration {

Pose handheld_probe_calibration(const Pose& X, const Pose& B_a, const Pose& C_a);

// Throws InputError when the points are coincident or collinear (no frame).
Pose coil_frame_from_points(const Eigen::Vector3d& c0, const Eigen::Vector3d& c1, const Eigen::Vector3d& c2,
                            double offset_along_z = 0.0);

}  // namespace cm::calibration
