#include "registration/icp_registration.h"

#include "core/json_eigen.h"

#include <cmath>
#include <string>

#include "core/horn_absolute_orientation.h"
#include "core/input_error.h"
#include "core/validate.h"

namespace cm::registration {
namespace {

Eigen::Matrix3Xd columns(const PointsRef& p) { return p.transpose(); }

PointMatrix transformed(const Eigen::Matrix4d& T, const PointsRef& p) {
  PointMatrix out = (p * T.topLeftCorner<3, 3>().transpose()).rowwise() + T.topRightCorner<3, 1>().transpose();
  return out;
}

// Pose as a 6-vector (rotation vector scaled by a 100 mm lever, translation), the space in which
// Besl & McKay extrapolate.
using Vec6 = Eigen::Matrix<double, 6, 1>;
constexpr double kLever = 100.0;

Vec6 pose_vector(const Eigen::Matrix4d& T) {
  const Eigen::AngleAxisd a(Eigen::Matrix3d(T.topLeftCorner<3, 3>()));
  Vec6 x;
  x << kLever * a.angle() * a.axis(), T.topRightCorner<3, 1>();
  return x;
}

Eigen::Matrix4d pose_matrix(const Vec6& x) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d r = x.head<3>() / kLever;
  if (r.norm() > 0) T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  T.topRightCorner<3, 1>() = x.tail<3>();
  return T;
}

// ICP on the kept points only: closest points, Horn, repeat until the update moves no point more
// than the tolerance. Point-to-point ICP creeps along directions in which the surface constrains the
// points weakly, so Besl & McKay's accelerated ICP ([BeslMcKay1992], Sec. IV-B) is used: when three
// successive updates point the same way (within 10 degrees), the mean squared residual is
// modelled along that line by a straight line and a parabola, and the pose jumps to the
// predicted minimum (at most 25 steps). A jump that raises the true residual is undone, so the
// accelerated iteration never ends worse than plain ICP would have.
Eigen::Matrix4d icp_run(const SurfaceClosestPoint& surface, const PointMatrix& points, Eigen::Matrix4d T,
                        const IcpOptions& o, int& iterations) {
  PointMatrix closest;
  Eigen::VectorXd d;
  std::vector<Vec6> xs;
  std::vector<double> ds;
  bool jumped = false;
  double residual_before_jump = 0;
  Eigen::Matrix4d T_before_jump = T;
  const double n = double(points.rows());
  for (int it = 0; it < o.max_iterations; ++it) {
    const PointMatrix moved = transformed(T, points);
    surface.closest(moved, closest, d);
    ++iterations;
    if (jumped && d.squaredNorm() / n > residual_before_jump) {
      T = T_before_jump;  // the jump overshot: continue plain ICP from where it started
      jumped = false;
      continue;
    }
    jumped = false;
    const Eigen::Matrix4d next = horn_absolute_orientation(columns(points), columns(closest));
    const PointMatrix moved_next = transformed(next, points);
    const double step = (moved_next - moved).rowwise().norm().maxCoeff();
    const double residual = (moved_next - closest).squaredNorm() / n;  // >= the true one at `next`
    T = next;
    if (step < o.tolerance) break;
    xs.push_back(pose_vector(T));
    ds.push_back(residual);
    if (xs.size() < 3) continue;
    const size_t k = xs.size() - 1;
    const Vec6 d1 = xs[k] - xs[k - 1], d0 = xs[k - 1] - xs[k - 2];
    const double l1 = d1.norm(), l0 = d0.norm();
    if (l1 == 0 || l0 == 0 || d1.dot(d0) < std::cos(10 * M_PI / 180) * l1 * l0) continue;
    // Residual along the line through the last three poses, at arc positions -l1-l0, -l1, 0.
    const Eigen::Vector3d v(-l1 - l0, -l1, 0.0), e(ds[k - 2], ds[k - 1], ds[k]);
    Eigen::Matrix<double, 3, 2> A1;
    A1 << Eigen::Vector3d::Ones(), v;
    const Eigen::Vector2d lin = A1.colPivHouseholderQr().solve(e);
    Eigen::Matrix3d A2;
    A2 << Eigen::Vector3d::Ones(), v, v.cwiseProduct(v);
    const Eigen::Vector3d par = A2.colPivHouseholderQr().solve(e);
    const double v_max = 25 * l1;
    double jump = 0;
    if (par(2) > 0 && -par(1) / (2 * par(2)) > 0)
      jump = std::min(-par(1) / (2 * par(2)), v_max);
    else if (lin(1) < 0 && -lin(0) / lin(1) > 0)
      jump = std::min(-lin(0) / lin(1), v_max);
    if (jump <= 0) continue;
    T_before_jump = T;
    residual_before_jump = residual;
    T = pose_matrix(xs[k] + jump * d1 / l1);
    jumped = true;
    xs.clear();
    ds.clear();
  }
  return T;
}

}  // namespace

LandmarkTransform landmark_transform(const PointsRef& head, const PointsRef& image,
                                     const std::vector<std::string>& names) {
  if (head.rows() != image.rows())
    throw InputError("landmarks: " + std::to_string(head.rows()) + " head positions but " +
                     std::to_string(image.rows()) + " image positions");
  if (head.rows() < 3) throw InputError("landmarks: need at least 3 landmarks, got " + std::to_string(head.rows()));
  if (!names.empty() && names.size() != size_t(head.rows()))
    throw InputError("landmarks: " + std::to_string(names.size()) + " names for " + std::to_string(head.rows()) +
                     " landmarks");
  LandmarkTransform r;
  r.names = names;
  try {
    r.T = horn_absolute_orientation(columns(head), columns(image));
  } catch (const InputError&) {
    throw InputError(
        "landmarks: the landmarks are collinear or coincident (in head or image coordinates); "
        "need 3 or more that span a triangle");
  }
  r.residuals = (transformed(r.T, head) - image).rowwise().norm();
  r.fre_rms = std::sqrt(r.residuals.squaredNorm() / double(r.residuals.size()));
  return r;
}

IcpResult icp(const SurfaceClosestPoint& surface, const PointsRef& points, const Eigen::Matrix4d& start,
              const IcpOptions& o) {
  const Eigen::Index n = points.rows();
  if (n < 3) throw InputError("icp: need at least 3 digitised points, got " + std::to_string(n));
  if (!(o.outlier_factor > 0) || !(o.tolerance > 0) || o.max_iterations < 1 || o.max_rounds < 1)
    throw InputError(
        "icp: outlier_factor (--outlier-factor) and tolerance (--tolerance) must be > 0, max_iterations "
        "(--max-iterations) and max_rounds >= 1");
  require_finite(points.data(), size_t(n), 3, "icp: points");
  require_rigid(start, "icp: start");
  IcpResult r;
  r.T = start;
  r.inlier.assign(static_cast<size_t>(n), 1);
  PointMatrix closest;
  while (true) {
    std::vector<Eigen::Index> kept;
    for (Eigen::Index i = 0; i < n; ++i)
      if (r.inlier[size_t(i)]) kept.push_back(i);
    PointMatrix sub(Eigen::Index(kept.size()), 3);
    for (size_t k = 0; k < kept.size(); ++k) sub.row(Eigen::Index(k)) = points.row(kept[k]);
    r.T = icp_run(surface, sub, r.T, o, r.iterations);
    ++r.rounds;
    surface.closest(transformed(r.T, points), closest, r.distance);
    double sum2 = 0;
    for (Eigen::Index i : kept) sum2 += r.distance(i) * r.distance(i);
    const double rms = std::sqrt(sum2 / double(kept.size()));
    if (!o.reject_outliers || r.rounds >= o.max_rounds) break;
    int removed = 0;
    for (Eigen::Index i : kept)
      if (r.distance(i) > o.outlier_factor * rms && long(kept.size()) - removed > 3) {
        r.inlier[size_t(i)] = 0;
        ++removed;
      }
    r.outliers += removed;
    if (removed == 0) break;
  }
  double sum = 0, sum2 = 0, mx = 0;
  int m = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (r.inlier[size_t(i)]) {
      sum += r.distance(i);
      sum2 += r.distance(i) * r.distance(i);
      mx = std::max(mx, r.distance(i));
      ++m;
    }
  r.mean = sum / m;
  r.rms = std::sqrt(sum2 / m);
  r.max = mx;
  return r;
}

HeadRegistration register_head(const SurfaceClosestPoint& surface, const PointsRef& points,
                               const PointsRef& head_landmarks, const PointsRef& image_landmarks,
                               const IcpOptions& options, const std::vector<std::string>& landmark_names) {
  HeadRegistration r;
  r.landmarks = landmark_transform(head_landmarks, image_landmarks, landmark_names);
  r.icp = icp(surface, points, r.landmarks.T, options);
  return r;
}

Eigen::VectorXd target_errors(const Eigen::Matrix4d& T, const PointsRef& head, const PointsRef& image) {
  require_rigid(T, "target errors: T");
  if (head.rows() != image.rows()) throw InputError("targets: head and image positions differ in number");
  return (transformed(T, head) - image).rowwise().norm();
}

void to_json(nlohmann::json& j, const IcpResult& r) {
  std::vector<size_t> outlier_indices;
  for (size_t i = 0; i < r.inlier.size(); ++i)
    if (!r.inlier[i]) outlier_indices.push_back(i);
  j = {{"T_image_from_head", r.T},
       {"points", r.inlier.size()},
       {"inliers", r.inlier.size() - size_t(r.outliers)},
       {"outliers", r.outliers},
       {"outlier_indices", outlier_indices},
       {"inlier_rms_mm", r.rms},
       {"inlier_mean_mm", r.mean},
       {"inlier_max_mm", r.max},
       {"distance_mm", r.distance},
       {"iterations", r.iterations},
       {"rounds", r.rounds}};
}

void to_json(nlohmann::json& j, const LandmarkTransform& r) {
  j = {{"landmark_transform", r.T},
       {"landmark_fre_rms_mm", r.fre_rms},
       {"landmark_residuals_mm", nlohmann::json::object()}};
  for (Eigen::Index i = 0; i < r.residuals.size(); ++i)
    j["landmark_residuals_mm"][size_t(i) < r.names.size() ? r.names[size_t(i)] : std::to_string(i + 1)] =
        r.residuals[i];
}

void to_json(nlohmann::json& j, const HeadRegistration& r) {
  j = r.icp;
  j.update(nlohmann::json(r.landmarks));
}

}  // namespace cm::registration
