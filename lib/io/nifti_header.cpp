#include "io/nifti_header.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/input_error.h"

namespace cm::io {
namespace {

constexpr size_t kHeaderSize = 348;

class Fields {
 public:
  Fields(const std::string& bytes, bool swap) : b_(bytes), swap_(swap) {}
  int32_t i32(size_t at) const { return get<int32_t>(at); }
  int16_t i16(size_t at) const { return get<int16_t>(at); }
  float f32(size_t at) const { return get<float>(at); }

 private:
  template <class T>
  T get(size_t at) const {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, b_.data() + at, sizeof(T));
    if (swap_) std::reverse(raw, raw + sizeof(T));
    T v;
    std::memcpy(&v, raw, sizeof(T));
    return v;
  }
  const std::string& b_;
  bool swap_;
};

// Bits per value of the scalar datatypes (nifti1.h); 0 for the others (complex, RGB, unknown).
int scalar_bitpix(int datatype) {
  switch (datatype) {
    case 2:
    case 256:
      return 8;  // uint8, int8
    case 4:
    case 512:
      return 16;  // int16, uint16
    case 8:
    case 768:
    case 16:
      return 32;  // int32, uint32, float32
    case 64:
    case 1024:
    case 1280:
      return 64;  // float64, int64, uint64
    default:
      return 0;
  }
}

}  // namespace

double NiftiHeader::spatial_voxels() const {
  double n = 1;
  for (int64_t i = 1; i <= std::min<int64_t>(dim[0], 3); ++i) n *= double(dim[size_t(i)]);
  return n;
}

double NiftiHeader::data_bytes() const {
  double n = 1;
  for (int64_t i = 1; i <= dim[0]; ++i) n *= double(dim[size_t(i)]);
  return vox_offset + n * bitpix / 8;
}

NiftiHeader parse_nifti_header(const std::string& bytes, const std::string& path) {
  if (bytes.size() < kHeaderSize)
    throw_input_error(
        path, 0,
        "NIfTI header truncated: " + std::to_string(bytes.size()) + " bytes (expected a 348-byte NIfTI-1 header)");
  NiftiHeader h;
  int32_t size_field;
  std::memcpy(&size_field, bytes.data(), 4);
  if (size_field != int32_t(kHeaderSize)) {
    h.byte_swapped = true;
    if (Fields(bytes, true).i32(0) != int32_t(kHeaderSize)) {
      const bool nifti2 = size_field == 540 || Fields(bytes, true).i32(0) == 540;
      throw_input_error(
          path, 0,
          nifti2 ? "NIfTI-2 files are not supported (expected NIfTI-1)" : "not a NIfTI-1 file (sizeof_hdr is not 348)");
    }
  }
  const Fields f(bytes, h.byte_swapped);
  const std::string magic = bytes.substr(344, 4);
  if (magic == std::string("ni1\0", 4))
    throw_input_error(path, 0, "NIfTI header/image pair (magic \"ni1\"); expected a single-file image (magic \"n+1\")");
  if (magic != std::string("n+1\0", 4))
    throw_input_error(path, 0, "not a NIfTI-1 image (magic is not \"n+1\"; Analyze 7.5 or a corrupt header?)");
  for (size_t i = 0; i < 8; ++i) h.dim[i] = f.i16(40 + 2 * i);
  if (h.dim[0] < 1 || h.dim[0] > 7)
    throw_input_error(path, 0, "NIfTI header: dim[0] = " + std::to_string(h.dim[0]) + " (expected 1..7 dimensions)");
  for (int64_t i = 1; i <= h.dim[0]; ++i)
    if (h.dim[size_t(i)] < 1)
      throw_input_error(
          path, 0,
          "NIfTI header: dim[" + std::to_string(i) + "] = " + std::to_string(h.dim[size_t(i)]) + " (expected >= 1)");
  h.datatype = f.i16(70);
  h.bitpix = f.i16(72);
  const int bits = scalar_bitpix(h.datatype);
  if (bits == 0)
    throw_input_error(path, 0,
                      "NIfTI header: datatype " + std::to_string(h.datatype) +
                          " is not a scalar integer or float type (expected an intensity image)");
  if (h.bitpix != bits)
    throw_input_error(path, 0,
                      "NIfTI header: bitpix " + std::to_string(h.bitpix) + " does not match datatype " +
                          std::to_string(h.datatype) + " (expected " + std::to_string(bits) + ")");
  for (size_t i = 0; i < 8; ++i) h.pixdim[i] = f.f32(76 + 4 * i);
  for (int64_t i = 1; i <= std::min<int64_t>(h.dim[0], 3); ++i)
    if (!std::isfinite(h.pixdim[size_t(i)]) || h.pixdim[size_t(i)] == 0)
      throw_input_error(path, 0,
                        "NIfTI header: pixdim[" + std::to_string(i) + "] = " + std::to_string(h.pixdim[size_t(i)]) +
                            " (expected a finite, non-zero voxel size)");
  h.vox_offset = f.f32(108);
  if (!std::isfinite(h.vox_offset) || h.vox_offset < 352)
    throw_input_error(
        path, 0,
        "NIfTI header: vox_offset = " + std::to_string(h.vox_offset) + " (expected >= 352 in a single-file image)");
  h.qform_code = f.i16(252);
  h.sform_code = f.i16(254);
  auto finite = [&](size_t at, int n) {
    for (int k = 0; k < n; ++k)
      if (!std::isfinite(f.f32(at + 4 * size_t(k)))) return false;
    return true;
  };
  if (h.qform_code > 0 && !finite(256, 6))
    throw_input_error(path, 0, "NIfTI header: the qform (quatern_b..qoffset_z) holds a non-finite value");
  if (h.sform_code > 0 && !finite(280, 12))
    throw_input_error(path, 0, "NIfTI header: the sform (srow_x..srow_z) holds a non-finite value");
  for (size_t k = 0; k < 3; ++k) {
    h.quatern[k] = f.f32(256 + 4 * k);
    h.qoffset[k] = f.f32(268 + 4 * k);
    for (size_t c = 0; c < 4; ++c) h.srow[k][c] = f.f32(280 + 16 * k + 4 * c);
  }
  return h;
}

NiftiHeader read_nifti_header(const std::string& path) {
  gzFile g = gzopen(path.c_str(), "rb");  // reads plain files as they are
  if (!g) throw_input_error(path, 0, "cannot open NIfTI file");
  std::string bytes(kHeaderSize, '\0');
  const int n = gzread(g, &bytes[0], unsigned(kHeaderSize));
  gzclose(g);
  if (n < 0) throw_input_error(path, 0, "gzip data is corrupt (expected a .nii or .nii.gz image)");
  bytes.resize(size_t(n));
  return parse_nifti_header(bytes, path);
}

}  // namespace cm::io
