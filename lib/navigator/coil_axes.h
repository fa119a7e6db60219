#pragma once
// Coil-axis conventions of the navigators, converted to the package's (SimNIBS) coil frame:
// origin at the head-facing surface centre, +z into the head, +y towards the handle.
// A pose ^W T_C has the coil axes as columns; a convention change is a right multiplication by a
// fixed signed permutation F (each F here is its own inverse, so the same call converts back).
//   Localite TMS Navigator: x_S = z_L, y_S = -y_L, z_S = x_L (SimNIBS utils/nnav.py,
//     localite._simnibs2localite): F = [[0,0,1],[0,-1,0],[1,0,0]].
//   Brainsight: x_S = -x_B, y_S = y_B, z_S = -z_B (nnav.py, brainsight._simnibs2brainsight).
// And the world-axis flip between the LPS (DICOM) and RAS (NIfTI) conventions, a left
// multiplication by diag(-1, -1, 1).
#include <Eigen/Dense>

namespace cm::navigator {

Eigen::Matrix4d localite_to_simnibs(const Eigen::Matrix4d& localite_pose);
Eigen::Matrix4d simnibs_to_localite(const Eigen::Matrix4d& simnibs_pose);
Eigen::Matrix4d brainsight_to_simnibs(const Eigen::Matrix4d& brainsight_pose);
Eigen::Matrix4d simnibs_to_brainsight(const Eigen::Matrix4d& simnibs_pose);
Eigen::Matrix4d lps_ras_flip(const Eigen::Matrix4d& pose);  // LPS <-> RAS world coordinates

}  // namespace cm::navigator
