#include "core/horn_absolute_orientation.h"

#include <algorithm>
#include <string>

#include "core/input_error.h"
#include "core/validate.h"

namespace cm {

Eigen::Matrix4d horn_absolute_orientation(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target) {
  if (source.cols() != target.cols())
    throw InputError("horn_absolute_orientation: " + std::to_string(source.cols()) + " source points but " +
                     std::to_string(target.cols()) + " target points");
  if (source.cols() < 3)
    throw InputError("horn_absolute_orientation: needs at least 3 corresponding points, got " +
                     std::to_string(source.cols()));
  require_finite(source, "horn_absolute_orientation: source points (columns)");
  require_finite(target, "horn_absolute_orientation: target points (columns)");
  const Eigen::Vector3d ps = source.rowwise().mean();
  const Eigen::Vector3d pt = target.rowwise().mean();
  // S(a, b) = sum_i p'_i[a] q'_i[b] ([Horn1987], Sect. 4.A).
  const Eigen::Matrix3d S = (source.colwise() - ps) * (target.colwise() - pt).transpose();
  const double Sxx = S(0, 0), Sxy = S(0, 1), Sxz = S(0, 2);
  const double Syx = S(1, 0), Syy = S(1, 1), Syz = S(1, 2);
  const double Szx = S(2, 0), Szy = S(2, 1), Szz = S(2, 2);
  Eigen::Matrix4d N;
  N << Sxx + Syy + Szz, Syz - Szy, Szx - Sxz, Sxy - Syx,  //
      Syz - Szy, Sxx - Syy - Szz, Sxy + Syx, Szx + Sxz,   //
      Szx - Sxz, Sxy + Syx, -Sxx + Syy - Szz, Syz + Szy,  //
      Sxy - Syx, Szx + Sxz, Syz + Szy, -Sxx - Syy + Szz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(N);
  const Eigen::Vector4d& ev = eig.eigenvalues();  // ascending
  // Collinear or coincident points leave the two largest eigenvalues equal: no unique rotation.
  const double scale = std::max(1e-300, (source.colwise() - ps).squaredNorm() + (target.colwise() - pt).squaredNorm());
  if (ev(3) - ev(2) <= 1e-12 * scale)
    throw InputError("horn_absolute_orientation: points are collinear or coincident, rotation is not unique");
  const Eigen::Vector4d q = eig.eigenvectors().col(3);  // (w, x, y, z), unit
  const Eigen::Matrix3d R = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = pt - R * ps;
  return T;
}

}  // namespace cm
