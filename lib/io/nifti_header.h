#pragma once
// The 348-byte NIfTI-1 header of a single-file image (.nii, or .nii.gz read through gzip), parsed
// and checked here before any image reader sees the file: VTK's vtkNIFTIImageReader trusts the
// header and crashes on some corrupt ones (an unknown datatype with bitpix 0, found by fuzzing,
// docs/reliability.md). Either byte order; NIfTI-2, Analyze 7.5 and .hdr/.img pairs are refused.
#include <array>
#include <cstdint>
#include <string>

namespace cm::io {

struct NiftiHeader {
  std::array<int64_t, 8> dim{};    // dim[0]: number of dimensions (1..7), dim[1..]: sizes (>= 1)
  int datatype = 0;                // NIfTI datatype code: a scalar integer or float type
  int bitpix = 0;                  // bits per value, as the datatype requires
  std::array<double, 8> pixdim{};  // pixdim[1..3]: voxel size (finite, non-zero), units per xyzt_units
  double vox_offset = 0;           // byte offset of the voxel data (>= 352)
  int qform_code = 0, sform_code = 0;
  std::array<double, 3> quatern{};              // quatern_b, quatern_c, quatern_d
  std::array<double, 3> qoffset{};              // qoffset_x, qoffset_y, qoffset_z (mm)
  std::array<std::array<double, 4>, 3> srow{};  // srow_x, srow_y, srow_z
  bool byte_swapped = false;                    // the file's byte order differs from the host's

  double spatial_voxels() const;  // dim[1] dim[2] dim[3] (those present), as double: never overflows
  double data_bytes() const;      // vox_offset + all values x bitpix / 8: the file size the header implies
};

// Parses the first 348 bytes of `bytes`; throws InputError naming `path` and the field that is
// wrong (header size, magic, dim, datatype/bitpix, pixdim, vox_offset, a non-finite qform/sform).
NiftiHeader parse_nifti_header(const std::string& bytes, const std::string& path);

// Reads and parses the header of a .nii or .nii.gz file (gzip data is decompressed on the fly).
NiftiHeader read_nifti_header(const std::string& path);

}  // namespace cm::io
