#include "planning/pose_predictor.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/input_error.h"

namespace cm::planning {

namespace {
constexpr double kDeg = M_PI / 180;
Eigen::Vector3d log_rotation(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}
}  // namespace

PosePredictor::PosePredictor(const PredictorSettings& s) : s_(s) {
  if (!(s.accel_sigma_mm_s2 > 0) || !(s.accel_sigma_deg_s2 > 0) || !(s.measurement_sigma_mm > 0) ||
      !(s.measurement_sigma_deg > 0))
    throw InputError("pose predictor: the acceleration and measurement sigmas must be > 0");
}

void PosePredictor::update(double t, const Pose& m) {
  if (!m.allFinite() || !std::isfinite(t)) throw InputError("pose predictor: non-finite reading");
  if (!initialised_) R0_ = m.topLeftCorner<3, 3>();
  const Eigen::Vector3d p = m.topRightCorner<3, 1>();
  const Eigen::Vector3d r = log_rotation(R0_.transpose() * m.topLeftCorner<3, 3>()) / kDeg;  // degrees
  const double dt = initialised_ ? std::max(0.0, t - t_) : 0.0;
  for (int k = 0; k < 6; ++k) {
    Axis& a = axes_[k];
    const double z = k < 3 ? p[k] : r[k - 3];
    const double q =
        k < 3 ? s_.accel_sigma_mm_s2 * s_.accel_sigma_mm_s2 : s_.accel_sigma_deg_s2 * s_.accel_sigma_deg_s2;
    const double R =
        k < 3 ? s_.measurement_sigma_mm * s_.measurement_sigma_mm : s_.measurement_sigma_deg * s_.measurement_sigma_deg;
    if (!initialised_) {
      a.x = z, a.v = 0, a.P00 = R, a.P01 = 0, a.P11 = 1e6;
      continue;
    }
    // predict
    a.x += dt * a.v;
    const double P00 = a.P00 + dt * (2 * a.P01 + dt * a.P11) + q * dt * dt * dt / 3;
    const double P01 = a.P01 + dt * a.P11 + q * dt * dt / 2;
    const double P11 = a.P11 + q * dt;
    // update
    const double S = P00 + R, K0 = P00 / S, K1 = P01 / S, y = z - a.x;
    a.x += K0 * y;
    a.v += K1 * y;
    a.P00 = (1 - K0) * P00;
    a.P01 = (1 - K0) * P01;
    a.P11 = P11 - K1 * P01;
  }
  t_ = t;
  initialised_ = true;
}

Pose PosePredictor::predict(double t) const {
  Pose out = Pose::Identity();
  if (!initialised_) return out;
  const double dt = std::max(0.0, t - t_);
  Eigen::Vector3d p, r;
  for (int k = 0; k < 3; ++k) p[k] = axes_[k].x + dt * axes_[k].v;
  for (int k = 0; k < 3; ++k) r[k] = (axes_[k + 3].x + dt * axes_[k + 3].v) * kDeg;
  const double ang = r.norm();
  const Eigen::Matrix3d dR =
      ang > 0 ? Eigen::AngleAxisd(ang, r / ang).toRotationMatrix() : Eigen::Matrix3d::Identity().eval();
  out.topLeftCorner<3, 3>() = R0_ * dR;
  out.topRightCorner<3, 1>() = p;
  return out;
}

}  // namespace cm::planning
