#include "mapping/artificial_zeros.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"

namespace cm::mapping {

ArtificialZeros artificial_zeros(const StimulationRecords& records, const ArtificialZeroOptions& o) {
  if (o.count < 0) throw InputError("--artificial-zeros must be >= 0, got " + std::to_string(o.count));
  if (!(o.radius_mm > 0) || !std::isfinite(o.radius_mm))
    throw InputError("--artificial-radius must be a positive number of mm");
  ArtificialZeros z;
  z.value = o.kind == stats::ResponseKind::Threshold ? o.no_response_value : 0.0;
  z.radius_mm = o.radius_mm;
  const size_t n = records.poses.size();
  if (o.count == 0 || n == 0) return z;
  Eigen::Vector3d mean_p = Eigen::Vector3d::Zero(), mean_y = Eigen::Vector3d::Zero(), mean_z = Eigen::Vector3d::Zero();
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& T : records.poses) {
    const Eigen::Vector3d p = T.topRightCorner<3, 1>(), zc = T.block<3, 1>(0, 2).normalized();
    mean_p += p;
    mean_y += T.block<3, 1>(0, 1);
    mean_z += zc;
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - zc * zc.transpose();  // distance to the line p + t z
    A += P;
    b += P * p;
  }
  mean_p /= double(n);
  mean_z.normalize();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(A);
  const double lmin = es.eigenvalues().minCoeff(), lmax = es.eigenvalues().maxCoeff();
  Eigen::Vector3d c =
      lmax > 0 && lmin > 1e-6 * lmax ? Eigen::Vector3d(A.ldlt().solve(b)) : Eigen::Vector3d(mean_p + 80.0 * mean_z);
  double r = 0;
  for (const auto& T : records.poses) r += (T.topRightCorner<3, 1>() - c).norm();
  r /= double(n);
  if (!(r > 0)) c = mean_p + 80.0 * mean_z, r = 80.0;
  if (o.radius_mm >= M_PI * r)
    throw InputError("--artificial-radius " + std::to_string(o.radius_mm) +
                     " mm reaches past the far side of the head sphere (pi r = " + std::to_string(M_PI * r) + " mm)");
  z.sphere_centre = c;
  z.sphere_radius = r;
  // Ring around the direction u of the stimulated region, at polar angle theta = radius / r.
  const Eigen::Vector3d u = (mean_p - c).normalized();
  Eigen::Vector3d e1 = mean_y - mean_y.dot(u) * u;
  if (e1.norm() < 1e-9) e1 = u.unitOrthogonal();
  e1.normalize();
  const Eigen::Vector3d e2 = u.cross(e1);
  const double theta = o.radius_mm / r;
  for (int k = 0; k < o.count; ++k) {
    const double phi = 2 * M_PI * k / o.count;
    const Eigen::Vector3d d = std::cos(theta) * u + std::sin(theta) * (std::cos(phi) * e1 + std::sin(phi) * e2);
    const Eigen::Vector3d zc = -d;
    Eigen::Vector3d yc = mean_y - mean_y.dot(zc) * zc;
    if (yc.norm() < 1e-9) yc = zc.unitOrthogonal();
    yc.normalize();
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 1>(0, 0) = yc.cross(zc);
    T.block<3, 1>(0, 1) = yc;
    T.block<3, 1>(0, 2) = zc;
    T.block<3, 1>(0, 3) = c + r * d;
    z.poses.push_back(T);
  }
  return z;
}

StimulationRecords with_artificial_zeros(const StimulationRecords& records, const ArtificialZeros& z) {
  if (z.poses.empty()) return records;
  StimulationRecords out = records;
  std::vector<double> d = records.didt;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  const double didt = d.empty() ? 1e6 : d[d.size() / 2];
  const Eigen::Index n = static_cast<Eigen::Index>(records.poses.size()), m = records.responses.cols();
  out.responses.conservativeResize(n + static_cast<Eigen::Index>(z.poses.size()), m);
  for (size_t k = 0; k < z.poses.size(); ++k) {
    out.poses.push_back(z.poses[k]);
    out.didt.push_back(didt);
    out.lines.push_back(0);
    out.responses.row(n + static_cast<Eigen::Index>(k)).setConstant(z.value);
  }
  return out;
}

}  // namespace cm::mapping
