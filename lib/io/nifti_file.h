#pragma once
// NIfTI-1 output of a map sampled on a regular 3D grid ([Matthaeus2008] §4.5.2.1: without a surface the
// map is computed on grid points). Voxel (i, j, k) lies at origin + (i sx, j sy, k sz) mm, its
// value at values[i + nx (j + ny k)] (x fastest), stored as float64. The qform (code 1, scanner)
// and the sform (code 2, aligned) both hold that affine, so viewers place the grid in mesh
// coordinates (mm). ".nii" or ".nii.gz".
#include <array>
#include <string>
#include <vector>

namespace cm::io {

// Throws InputError when values.size() != nx ny nz, a dimension is < 1, a spacing is <= 0, or the
// file cannot be written (written through a temporary file, core/output_files.h).
void write_nifti(const std::string& path, const std::vector<double>& values, const std::array<double, 3>& origin,
                 const std::array<double, 3>& spacing, const std::array<int, 3>& dims);

}  // namespace cm::io
