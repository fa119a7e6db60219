#pragma once
// Calibration error measures of [Wang2018], Eqs 8-13, averaged over test poses.
//   E_M = X^-1 A_i^-1 Z B_i,  E_P = Y^-1 A_i^-1 Z C_i          (Eq. 8; general inverses, so the
//                                                               raw linear solution may be passed)
//   O = E^perp (SVD orthonormalisation), e_trans[O] = |T[O]| (mm), theta = axis-angle of R(O) (deg)
//   QR36: e_t = e_trans[O_P] + e_trans[O_M] (Eq. 9), theta_t = |theta_P| + |theta_M| (Eq. 10)
//   QR24 (separate Z_M, Z_P): e_z = |T[Z_P] - T[Z_M]| (Eq. 11), e_t adds e_z (Eq. 12);
//         theta_z = angle of the rotation between Z_M and Z_P, R(Z_M)^T R(Z_P) (our reading of the
//         paper's "R(Z_p - Z_M)", a difference of rotations is not a rotation), theta_t adds it (Eq. 13).
// Without probe data (C empty) only the marker terms are filled; e_t = e_M, theta_t = theta_M.
#include <vector>

#include "core/describe.h"
#include "core/rigid_transform.h"

namespace cm::calibration {

struct CalibrationErrors {
  double e_M = 0, e_P = 0, e_z = 0, e_t = 0;
  double theta_M = 0, theta_P = 0, theta_z = 0, theta_t = 0;
  size_t poses = 0;
};
CM_DESCRIBE(CalibrationErrors, "mean errors of Eqs 8-13 over the test poses", (e_M, "mm"), (e_P, "mm"), (e_z, "mm"),
            (e_t, "mm"), (theta_M, "degrees"), (theta_P, "degrees"), (theta_z, "degrees"), (theta_t, "degrees"),
            (poses, "test poses"))

// One pose's error matrix pair (Eq. 8): translation (mm) and rotation angle (degrees) of E^perp.
struct PoseError {
  double e_M = 0, theta_M = 0, e_P = 0, theta_P = 0;
};
PoseError pose_error(const Pose& X, const Pose& Y, const Pose& Z_M, const Pose& Z_P, const Pose& A, const Pose& B,
                     const Pose* C);

// QR36-style: one Z for marker and probe. C may be empty (marker only).
CalibrationErrors calibration_errors(const Pose& X, const Pose& Y, const Pose& Z, const std::vector<Pose>& A,
                                     const std::vector<Pose>& B, const std::vector<Pose>& C);

// QR24-style: Z_M from the marker calibration, Z_P from the probe calibration (Eqs 11-13).
CalibrationErrors calibration_errors_two_z(const Pose& X, const Pose& Y, const Pose& Z_M, const Pose& Z_P,
                                           const std::vector<Pose>& A, const std::vector<Pose>& B,
                                           const std::vector<Pose>& C);

// Rotation angle of a (near-)rotation matrix in degrees, in [0, 180].
double rotation_angle_deg(const Eigen::Matrix3d& R);

}  // namespace cm::calibration
