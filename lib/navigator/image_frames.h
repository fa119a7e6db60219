#pragma once
// Navigator coordinate frames defined by the T1 image's NIfTI header (io/nifti_grid.h), as
// transforms ^F T_W from world (scanner RAS mm: the NIfTI world the SimNIBS head model uses) to
// the navigator frame F. Both are built on the image reoriented to RAS voxel order (to_ras), with
// voxel index (i, j, k) and voxel size (p_x, p_y, p_z), n_x n_y n_z voxels:
//   Localite image frame (TMS Navigator files without coordinateSpace="RAS", read by SimNIBS <= 3,
//     nnav.get_m_localite): the voxel grid scaled to mm, origin shifted to
//     (-(n_x/2 - 1) p_x, -(n_y/2) p_y, -(n_z/2 - 1) p_z): L = (i p_x, j p_y, k p_z) + that shift.
//   Brainsight's own frame ("# Coordinate system: Brainsight"; SimNIBS nnav.py notes): X right to
//     left, Y anterior to posterior, Z inferior to superior, origin at the centre of the
//     right-anterior-inferior corner voxel: B = ((n_x - 1 - i) p_x, (n_y - 1 - j) p_y, k p_z).
// A pose in F converts as ^W T_C = (^F T_W)^-1 ^F T_C (the linear part of ^F T_W is a rotation
// times the inverse voxel scaling, so the composite is rigid).
#include <Eigen/Dense>

#include "io/nifti_grid.h"

namespace cm::navigator {

Eigen::Matrix4d localite_image_from_world(const io::NiftiGrid& t1);
Eigen::Matrix4d brainsight_from_world(const io::NiftiGrid& t1);

}  // namespace cm::navigator
