#pragma once
// SimNIBS A-field coil files ([Madsen2015]; SimNIBS' ccd2nifti/coil2nifti and coil_numpy.py): a
// NIfTI-1 image (.nii or .nii.gz) of shape (nx, ny, nz, 3) holding the coil's vector potential per
// ampere of coil current (T*m/A, float32 or float64; SimNIBS multiplies it by dI/dt to get dA/dt),
// the voxel -> coil-frame affine in mm (sform, else qform), and optionally
// "dIdtmax=<A/us>[,...];coilname=<name>" in the description. Read into a sampled coil
// (coil.h SampledPotential); the shape (nx, ny, nz, 1, 3) (NIfTI vector intent) is read too.
#include <Eigen/Dense>
#include <string>

#include "coil/coil.h"

namespace cm::coil {

// Throws InputError naming `path` for a bad header (io/nifti_header.h), a shape without three
// components, a datatype other than float32/float64, a non-invertible affine, an affine that is
// not axis-aligned with equal positive spacings (resample such grids first), fewer than 2 nodes
// along an axis, more than limits::kMaxVoxels nodes, truncated data or non-finite values.
Coil read_coil_nifti(const std::string& path);

// The spacing (mm) of a voxel -> coil-frame affine that is axis-aligned with equal positive
// spacings (the grids the sampled-coil path interpolates); throws InputError naming `path` for a
// non-finite or non-invertible affine and for rotated, flipped or anisotropic ones. Also used for
// .tcd sampled-grid elements (coil_tcd.h).
double grid_spacing_of_affine(const Eigen::Matrix4d& voxel_to_coil, const std::string& path);

// Writes a sampled coil in that layout (float32, gzip for .nii.gz; sform and qform both hold the
// affine, code 1), its didt_max as dIdtmax in A/us and its name as coilname; through
// core/output_files.h. Throws InputError for a coil without a sampled potential.
void write_coil_nifti(const std::string& path, const Coil& coil);

}  // namespace cm::coil
