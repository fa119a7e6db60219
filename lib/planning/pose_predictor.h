#pragma once
// A constant-velocity Kalman filter on the tracked head pose (beyond [Matthaeus2008], issue 12): each of
// the 3 translation coordinates and the 3 components of the rotation vector log(R_0^T R) (relative to
// the first reading R_0) has the state (x, dx/dt) with a white-acceleration process model
// (spectral density q = accel_sigma^2: Q = q [[dt^3/3, dt^2/2], [dt^2/2, dt]]) and a measurement
// noise sigma (the tracker jitter). predict(t) extrapolates the filtered state to time t (the time
// the robot will reach its command), which cuts the effective latency of the compensation loop.
// Units mm, degrees, seconds.
#include <array>

#include "core/option_table.h"
#include "core/rigid_transform.h"

namespace cm::planning {

struct PredictorSettings {
  double accel_sigma_mm_s2 = 20;      // white-acceleration intensity of the head (translation)
  double accel_sigma_deg_s2 = 2;      // and of its rotation (tuned on the loop simulation, docs/planning.md)
  double measurement_sigma_mm = 0.1;  // tracker jitter
  double measurement_sigma_deg = 0.1;
};
inline auto options(const PredictorSettings*) {
  using P = PredictorSettings;
  return option_table<P>("PredictorSettings", option("predictor_acceleration",
                                                     "Kalman white-acceleration sigmas of the head: mm/s^2,deg/s^2",
                                                     &P::accel_sigma_mm_s2, &P::accel_sigma_deg_s2));
}

class PosePredictor {
 public:
  explicit PosePredictor(const PredictorSettings& settings = {});
  void update(double t_s, const Pose& measured);
  // The filtered pose extrapolated to t_s (>= the last update); the last measurement before any update.
  Pose predict(double t_s) const;
  bool initialised() const { return initialised_; }

 private:
  struct Axis {
    double x = 0, v = 0;
    double P00 = 1e6, P01 = 0, P11 = 1e6;
  };
  PredictorSettings s_;
  std::array<Axis, 6> axes_{};
  Eigen::Matrix3d R0_ = Eigen::Matrix3d::Identity();
  double t_ = 0;
  bool initialised_ = false;
};

}  // namespace cm::planning
