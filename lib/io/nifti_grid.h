#pragma once
// The spatial part of a NIfTI-1 image (.nii, .nii.gz; header read and checked by nifti_header.h):
// grid size, voxel size and the voxel -> world (scanner RAS, mm) affines.
// world() follows the NIfTI rule nibabel uses: the sform when sform_code > 0, else the qform when
// qform_code > 0, else diag(pixdim). The qform is built from the quaternion (b, c, d), qfac =
// pixdim[0] (-1 flips the third axis) and the offsets, as nifti1.h specifies.
// to_ras() gives the same image with its voxel axes permuted and flipped so that i, j, k increase
// towards Right, Anterior, Superior (the grid SimNIBS' and the navigators' image frames refer to).
#include <Eigen/Dense>
#include <array>
#include <string>

#include "io/nifti_header.h"

namespace cm::io {

struct NiftiGrid {
  std::array<long, 3> dims{0, 0, 0};      // voxels along i, j, k
  std::array<double, 3> pixdim{1, 1, 1};  // mm
  Eigen::Matrix4d qform = Eigen::Matrix4d::Identity(), sform = Eigen::Matrix4d::Identity();
  int qform_code = 0, sform_code = 0;

  Eigen::Matrix4d world() const;  // voxel index (i, j, k, 1) -> world mm
  NiftiGrid to_ras() const;       // axes reordered (world() describes the same voxels)
};

// From a parsed header; throws InputError naming `path` for fewer than 3 dimensions.
NiftiGrid nifti_grid(const NiftiHeader& header, const std::string& path);

// read_nifti_header + nifti_grid.
NiftiGrid read_nifti_grid(const std::string& path);

}  // namespace cm::io
