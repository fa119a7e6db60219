#include "io/nifti_grid.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"

namespace cm::io {

Eigen::Matrix4d NiftiGrid::world() const {
  if (sform_code > 0) return sform;
  if (qform_code > 0) return qform;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int a = 0; a < 3; ++a) m(a, a) = pixdim[a];
  return m;
}

NiftiGrid NiftiGrid::to_ras() const {
  // For each voxel axis the world axis it runs along most (the largest |direction cosine|) and its
  // sign; then the voxel axis that runs along world axis w becomes new axis w.
  const Eigen::Matrix4d W = world();
  std::array<int, 3> axis_of_world{-1, -1, -1};
  std::array<double, 3> sign{1, 1, 1};
  for (int v = 0; v < 3; ++v) {
    const Eigen::Vector3d d = W.block<3, 1>(0, v);
    int w = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(d[k]) > std::abs(d[w])) w = k;
    if (axis_of_world[w] >= 0) throw InputError("NIfTI affine is degenerate: two voxel axes run along one world axis");
    axis_of_world[w] = v;
    sign[w] = d[w] < 0 ? -1 : 1;
  }
  // new index n_w = old index (flipped when the axis points the wrong way): old = P n + t.
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(3, 3) = 1;
  NiftiGrid out = *this;
  for (int w = 0; w < 3; ++w) {
    const int v = axis_of_world[w];
    out.dims[w] = dims[v];
    out.pixdim[w] = pixdim[v];
    P(v, w) = sign[w];
    if (sign[w] < 0) P(v, 3) = double(dims[v] - 1);
  }
  out.qform = qform * P;
  out.sform = sform * P;
  if (sform_code == 0 && qform_code == 0) {  // world() was diag(pixdim): keep it describing the same voxels
    out.sform = W * P;
    out.sform_code = 2;
  }
  return out;
}

NiftiGrid nifti_grid(const NiftiHeader& h, const std::string& path) {
  if (h.dim[0] < 3) throw_input_error(path, 0, "NIfTI header: expected at least 3 dimensions");
  NiftiGrid g;
  for (int a = 0; a < 3; ++a) {
    g.dims[a] = static_cast<long>(h.dim[size_t(a) + 1]);
    g.pixdim[a] = std::abs(h.pixdim[size_t(a) + 1]);
  }
  g.qform_code = h.qform_code;
  g.sform_code = h.sform_code;
  // qform (nifti1.h, method 2): R from the unit quaternion (a, b, c, d), a = sqrt(1 - b^2 - c^2 - d^2).
  const double b = h.quatern[0], c = h.quatern[1], d = h.quatern[2];
  const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
  Eigen::Matrix3d R;
  R << a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c),  //
      2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b),   //
      2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b;
  const double qfac = h.pixdim[0] < 0 ? -1.0 : 1.0;
  g.qform.setIdentity();
  g.qform.topLeftCorner<3, 3>() = R * Eigen::Vector3d(g.pixdim[0], g.pixdim[1], qfac * g.pixdim[2]).asDiagonal();
  g.qform.topRightCorner<3, 1>() << h.qoffset[0], h.qoffset[1], h.qoffset[2];
  g.sform.setIdentity();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k) g.sform(r, k) = h.srow[size_t(r)][size_t(k)];
  if (!g.world().allFinite()) throw_input_error(path, 0, "NIfTI header: the voxel-to-world affine is not finite");
  if (std::abs(g.world().topLeftCorner<3, 3>().determinant()) < 1e-12)
    throw_input_error(path, 0, "NIfTI header: the voxel-to-world affine is singular");
  return g;
}

NiftiGrid read_nifti_grid(const std::string& path) { return nifti_grid(read_nifti_header(path), path); }

}  // namespace cm::io
