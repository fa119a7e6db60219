#include "coil/coil_nifti.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <regex>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/output_files.h"
#include "io/nifti_grid.h"
#include "io/nifti_header.h"

namespace cm::coil {
namespace {

std::string read_all(const std::string& path) {
  gzFile g = gzopen(path.c_str(), "rb");  // plain files are read as they are
  if (!g) throw_input_error(path, 0, "cannot open the file");
  std::string bytes;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(g, buf, sizeof buf)) > 0) {
    bytes.append(buf, size_t(n));
    if (bytes.size() > 8 * limits::kMaxVoxels * 3 + 4096) {
      gzclose(g);
      throw_input_error(path, 0,
                        "the image is larger than the limit of " + std::to_string(limits::kMaxVoxels) + " voxels");
    }
  }
  gzclose(g);
  if (n < 0) throw_input_error(path, 0, "gzip data is corrupt (expected a .nii or .nii.gz image)");
  return bytes;
}

template <class T>
T get(const std::string& b, size_t offset, bool swapped) {
  T v;
  char tmp[sizeof(T)];
  std::memcpy(tmp, b.data() + offset, sizeof(T));
  if (swapped)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(tmp[i], tmp[sizeof(T) - 1 - i]);
  std::memcpy(&v, tmp, sizeof(T));
  return v;
}

template <class T>
void put(std::string& b, size_t offset, T v) {
  std::memcpy(&b[offset], &v, sizeof(T));
}

}  // namespace

double grid_spacing_of_affine(const Eigen::Matrix4d& voxel_to_coil, const std::string& path) {
  const Eigen::Matrix3d R = voxel_to_coil.topLeftCorner<3, 3>();
  const double scale = R.cwiseAbs().maxCoeff();
  if (!voxel_to_coil.allFinite() || scale == 0 || !(std::abs(R.determinant()) > 1e-12 * std::pow(scale, 3)))
    throw_input_error(path, 0, "the voxel-to-coil affine is not invertible");
  const double h0 = R(0, 0);
  Eigen::Matrix3d off = R;
  off.diagonal().setZero();
  if (off.cwiseAbs().maxCoeff() > 1e-6 * scale || !(h0 > 0) || std::abs(R(1, 1) - h0) > 1e-6 * h0 ||
      std::abs(R(2, 2) - h0) > 1e-6 * h0)
    throw_input_error(path, 0,
                      "the affine is not axis-aligned with equal positive spacings (diagonal " +
                          std::to_string(R(0, 0)) + " " + std::to_string(R(1, 1)) + " " + std::to_string(R(2, 2)) +
                          " mm): resample the grid first");
  return h0;
}

Coil read_coil_nifti(const std::string& path) {
  const std::string bytes = read_all(path);
  const io::NiftiHeader h = io::parse_nifti_header(bytes, path);
  const io::NiftiGrid grid = io::nifti_grid(h, path);
  const auto& d = h.dim;
  const bool xyz3 = d[0] >= 4 && d[4] == 3 && (d[0] == 4 || d[5] == 1);
  const bool vector = d[0] == 5 && d[4] == 1 && d[5] == 3;
  if (!(xyz3 || vector))
    throw_input_error(path, 0,
                      "an A-field coil needs three components per voxel: shape (nx, ny, nz, 3), got dim " +
                          std::to_string(d[0]) + " with sizes " + std::to_string(d[1]) + " " + std::to_string(d[2]) +
                          " " + std::to_string(d[3]) + " " + std::to_string(d[0] >= 4 ? d[4] : 1) + " " +
                          std::to_string(d[0] >= 5 ? d[5] : 1));
  for (int k = 6; k <= 7 && k <= d[0]; ++k)
    if (d[k] != 1) throw_input_error(path, 0, "an A-field coil has no 6th or 7th dimension");
  if (h.datatype != 16 && h.datatype != 64)
    throw_input_error(path, 0, "datatype " + std::to_string(h.datatype) + " (expected float32 (16) or float64 (64))");
  const long nx = d[1], ny = d[2], nz = d[3];
  if (nx < 2 || ny < 2 || nz < 2) throw_input_error(path, 0, "the grid needs at least 2 voxels along each axis");
  const double nodes = double(nx) * double(ny) * double(nz);
  if (nodes > double(limits::kMaxVoxels))
    throw_input_error(
        path, 0,
        "the grid has " + std::to_string(nodes) + " voxels, above the limit of " + std::to_string(limits::kMaxVoxels));
  const Eigen::Matrix4d M = grid.world();
  const double h0 = grid_spacing_of_affine(M, path);
  const size_t n = size_t(nx) * size_t(ny) * size_t(nz);
  const size_t value_bytes = h.datatype == 16 ? 4 : 8;
  // Compared in double before any cast: a damaged vox_offset (a float) can lie far beyond size_t.
  const double expected_bytes = h.vox_offset + 3.0 * double(n) * double(value_bytes);
  if (double(bytes.size()) < expected_bytes) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "%.0f", expected_bytes);
    throw_input_error(path, 0,
                      "the image data is truncated: " + std::to_string(bytes.size()) + " bytes, expected " + expected);
  }
  const size_t start = size_t(h.vox_offset);
  double slope = get<float>(bytes, 112, h.byte_swapped), inter = get<float>(bytes, 116, h.byte_swapped);
  if (!(std::isfinite(slope) && slope != 0)) slope = 1, inter = 0;  // the NIfTI rule: 0 or NaN means unscaled
  if (!std::isfinite(inter)) inter = 0;
  auto p = std::make_shared<SampledPotential>();
  p->origin = M.topRightCorner<3, 1>();
  p->spacing = h0;
  p->nx = int(nx);
  p->ny = int(ny);
  p->nz = int(nz);
  p->values.assign(4 * n, 0.0f);
  for (int c = 0; c < 3; ++c)
    for (size_t i = 0; i < n; ++i) {
      const size_t at = start + (c * n + i) * value_bytes;
      const double v = slope * (h.datatype == 16 ? double(get<float>(bytes, at, h.byte_swapped))
                                                 : get<double>(bytes, at, h.byte_swapped)) +
                       inter;
      if (!std::isfinite(v))
        throw_input_error(path, 0, "voxel " + std::to_string(i) + " component " + std::to_string(c) + " is not finite");
      p->values[4 * i + c] = float(v);
    }
  Coil coil;
  coil.potential = p;
  const std::string descrip(bytes.data() + 148, strnlen(bytes.data() + 148, 80));
  std::smatch m;
  if (std::regex_search(descrip, m, std::regex("dIdtmax=([0-9.eE+-]+)"))) {
    const double v = std::strtod(m[1].str().c_str(), nullptr);
    if (std::isfinite(v) && v > 0) coil.didt_max = v * 1e6;  // A/us -> A/s
  }
  coil.name = std::regex_search(descrip, m, std::regex("coilname=([^;]*)")) ? m[1].str() : path;
  coil.source = "SimNIBS A-field NIfTI " + path;
  coil.notes.push_back("sampled A per ampere on " + std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                       std::to_string(nz) + " nodes, " + std::to_string(h0) + " mm; zero outside the grid");
  validate_coil(coil, path);
  return coil;
}

void write_coil_nifti(const std::string& path, const Coil& coil) {
  if (!coil.potential)
    throw_input_error(path, 0, "only sampled coils are written as NIfTI (coil convert samples a coil's elements)");
  const SampledPotential& p = *coil.potential;
  const size_t n = size_t(p.nx) * p.ny * p.nz;
  std::string b(352, '\0');
  put<int32_t>(b, 0, 348);
  const int16_t dim[8] = {4, int16_t(p.nx), int16_t(p.ny), int16_t(p.nz), 3, 1, 1, 1};
  if (p.nx > 32767 || p.ny > 32767 || p.nz > 32767) throw_input_error(path, 0, "grid too large for NIfTI-1");
  for (int k = 0; k < 8; ++k) put<int16_t>(b, 40 + 2 * k, dim[k]);
  put<int16_t>(b, 70, 16);  // float32
  put<int16_t>(b, 72, 32);
  const float pixdim[8] = {1, float(p.spacing), float(p.spacing), float(p.spacing), 1, 1, 1, 1};
  for (int k = 0; k < 8; ++k) put<float>(b, 76 + 4 * k, pixdim[k]);
  put<float>(b, 108, 352);
  put<float>(b, 112, 1);  // scl_slope
  b[123] = 2;             // xyzt_units: mm
  std::string descrip;
  if (coil.didt_max) descrip += "dIdtmax=" + std::to_string(*coil.didt_max * 1e-6) + ";";
  if (!coil.name.empty()) descrip += "coilname=" + coil.name;
  std::memcpy(&b[148], descrip.data(), std::min<size_t>(descrip.size(), 79));
  put<int16_t>(b, 252, 1);                                                     // qform_code: scanner
  put<int16_t>(b, 254, 1);                                                     // sform_code
  for (int k = 0; k < 3; ++k) put<float>(b, 268 + 4 * k, float(p.origin[k]));  // qoffset (quaternion 0: identity)
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) put<float>(b, 280 + 16 * r + 4 * c, r == c ? float(p.spacing) : 0.f);
    put<float>(b, 280 + 16 * r + 12, float(p.origin[r]));
  }
  std::memcpy(&b[344], "n+1\0", 4);
  b.resize(352 + 12 * n);
  for (int c = 0; c < 3; ++c)
    for (size_t i = 0; i < n; ++i) put<float>(b, 352 + 4 * (c * n + i), p.values[4 * i + c]);
  const bool gz = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  write_output(path, [&](const std::string& tmp) {
    gzFile g = gzopen(tmp.c_str(), gz ? "wb6" : "wbT");
    if (!g) throw_input_error(path, 0, "cannot write the file (is the folder writable?)");
    const bool ok = gzwrite(g, b.data(), unsigned(b.size())) == int(b.size());
    if (gzclose(g) != Z_OK || !ok) throw_input_error(path, 0, "cannot write the file (disk full?)");
  });
}

}  // namespace cm::coil
