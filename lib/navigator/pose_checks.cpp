#include "navigator/pose_checks.h"

#include <cstdio>

#include "core/input_error.h"

namespace cm::navigator {

void check_rigid(const Eigen::Matrix4d& T, const std::string& where, double tol) {
  if (!T.allFinite()) throw InputError(where + ": the pose has non-finite values");
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tol)
    throw InputError(where + ": the last matrix row must be 0 0 0 1");
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (err > tol)
    throw InputError(where + ": the coil axes are not orthonormal (|R^T R - I| = " + std::to_string(err) + ")");
  if (R.determinant() < 0)
    throw InputError(where + ": the coil axes are left-handed (det = " + std::to_string(R.determinant()) +
                     "): one axis is mirrored, so the file does not follow this navigator's axis convention");
}

std::string exact_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace cm::navigator
