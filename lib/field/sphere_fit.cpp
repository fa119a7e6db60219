#include "field/sphere_fit.h"

#include <cmath>

#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm::field {

SphereFit fit_sphere(const PointsRef& p, const std::string& what) {
  const Eigen::Index n = p.rows();
  if (n < 4) throw InputError(what + ": a sphere fit needs at least 4 points, got " + std::to_string(n));
  require_coordinates(p, limits::kMaxCoordinateMm, what);
  // Centred coordinates keep the algebraic system well conditioned far from the origin.
  const Eigen::Vector3d mean = p.colwise().mean().transpose();
  Eigen::MatrixXd A(n, 4);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d q = p.row(i).transpose() - mean;
    A.row(i) << 2 * q.x(), 2 * q.y(), 2 * q.z(), 1.0;
    b(i) = q.squaredNorm();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::VectorXd s = qr.solve(b);
  Eigen::Vector3d c = s.head<3>();
  double r2 = s(3) + c.squaredNorm();
  const double extent = (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm();
  if (qr.rank() < 4 || !(r2 > 0) || !std::isfinite(r2) || std::sqrt(r2) > 1e3 * extent)
    throw InputError(what + ": the points do not determine a sphere (coplanar, collinear or repeated)");
  double r = std::sqrt(r2);
  // Gauss-Newton on the geometric residuals |q_i - c| - r.
  for (int it = 0; it < 50; ++it) {
    Eigen::MatrixXd J(n, 4);
    Eigen::VectorXd res(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector3d d = p.row(i).transpose() - mean - c;
      const double dn = d.norm();
      res(i) = dn - r;
      J.row(i) << (dn > 0 ? Eigen::RowVector3d(-d.transpose() / dn) : Eigen::RowVector3d::Zero()), -1.0;
    }
    const Eigen::Vector4d step = J.colPivHouseholderQr().solve(-res);
    c += step.head<3>();
    r += step(3);
    if (step.norm() < 1e-12 * (1 + r)) break;
  }
  SphereFit f;
  f.centre = c + mean;
  f.radius = r;
  double ss = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double e = (p.row(i).transpose() - f.centre).norm() - r;
    ss += e * e;
    f.max_abs_mm = std::max(f.max_abs_mm, std::abs(e));
  }
  f.rms_mm = std::sqrt(ss / double(n));
  return f;
}

}  // namespace cm::field
