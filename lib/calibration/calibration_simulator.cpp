#include "calibration/calibration_simulator.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/horn_absolute_orientation.h"
#include "core/input_error.h"
#include "core/limits.h"
#include "core/validate.h"

namespace cm::calibration {

double Rng::uniform() { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

double Rng::normal() {
  // One value per pair of uniforms keeps the draw order trivial to state.
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

Eigen::Matrix3d Rng::rotation() {
  Eigen::Vector4d q;
  do {
    for (int k = 0; k < 4; ++k) q(k) = normal();
  } while (q.norm() < 1e-12);
  q.normalize();
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).toRotationMatrix();
}

Eigen::Vector3d Rng::unit_vector() {
  Eigen::Vector3d v;
  do {
    for (int k = 0; k < 3; ++k) v(k) = normal();
  } while (v.norm() < 1e-12);
  return v.normalized();
}

namespace {

Pose make_pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Pose T = Pose::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = t;
  return T;
}

Eigen::Matrix3Xd square(double side) {
  Eigen::Matrix3Xd P(3, 4);
  P << 0, side, side, 0,  //
      0, 0, side, side,   //
      0, 0, 0, 0;
  return P;
}

// horn(points, T * points + S): the tracker's re-fit of a disturbed rigid body.
Pose tracked(const Pose& T, const Eigen::Matrix3Xd& body, double sigma, Rng& rng) {
  Eigen::Matrix3Xd seen = (T.topLeftCorner<3, 3>() * body).colwise() + T.topRightCorner<3, 1>();
  for (int j = 0; j < seen.cols(); ++j)
    for (int r = 0; r < 3; ++r) seen(r, j) += sigma * rng.normal();
  return horn_absolute_orientation(body, seen);
}

}  // namespace

SimulatedCalibration simulate_calibration(const CalibrationSimulationOptions& o) {
  require_count(double(o.n), limits::kMaxCalibrationSamples, "simulate calibration: --n", 1);
  const std::pair<double, const char*> checked[] = {
      {o.point_sigma, "point_sigma"}, {o.robot_sigma_deg, "robot_sigma_deg"}, {o.robot_sigma_mm, "robot_sigma_mm"},
      {o.robot_range, "robot_range"}, {o.marker_side, "marker_side"},         {o.probe_side, "probe_side"}};
  for (const auto& [v, name] : checked)
    require_range(v, 0, limits::kMaxCoordinateMm, std::string("simulate calibration: ") + name);
  if (!(o.point_sigma >= 0 && o.robot_sigma_deg >= 0 && o.robot_sigma_mm >= 0 && o.robot_range >= 0))
    throw InputError("simulate calibration: noise levels and the robot range must be >= 0");
  if (!(o.marker_side > 0 && o.probe_side > 0))
    throw InputError("simulate calibration: marker and probe sides must be > 0 mm");
  Rng rng(o.seed);
  SimulatedCalibration s;
  s.options = o;
  // Draw order: X (rotation, 3 translations), Y, Z (rotation, 3 x (magnitude, sign)), then per pose
  // A (rotation, 3 translations), marker noise (12), probe noise (12), robot axis, angle, shift (3).
  auto small = [&]() {
    const Eigen::Matrix3d R = rng.rotation();
    Eigen::Vector3d t;
    for (int k = 0; k < 3; ++k) t(k) = rng.uniform(-50.0, 50.0);
    return make_pose(R, t);
  };
  s.X = small();
  s.Y = small();
  {
    const Eigen::Matrix3d R = rng.rotation();
    Eigen::Vector3d t;
    for (int k = 0; k < 3; ++k) {
      const double magnitude = rng.uniform(500.0, 2000.0);
      t(k) = rng.uniform() < 0.5 ? -magnitude : magnitude;
    }
    s.Z = make_pose(R, t);
  }
  const Pose Zinv = rigid_inverse(s.Z);
  const Eigen::Matrix3Xd marker = square(o.marker_side), probe = square(o.probe_side);
  s.data.path = "simulated";
  for (size_t i = 0; i < o.n; ++i) {
    const Eigen::Matrix3d RA = rng.rotation();
    Eigen::Vector3d tA;
    for (int k = 0; k < 3; ++k) tA(k) = rng.uniform(-o.robot_range, o.robot_range);
    const Pose A = make_pose(RA, tA);
    const Pose B = Zinv * A * s.X;
    const Pose C = Zinv * A * s.Y;
    const Pose Bn = tracked(B, marker, o.point_sigma, rng);
    const Pose Cn = tracked(C, probe, o.point_sigma, rng);
    const Eigen::Vector3d axis = rng.unit_vector();
    const double angle = o.robot_sigma_deg * M_PI / 180.0 * rng.normal();
    Eigen::Vector3d shift;
    for (int k = 0; k < 3; ++k) shift(k) = o.robot_sigma_mm * rng.normal();
    const Pose An = make_pose(RA * Eigen::AngleAxisd(angle, axis).toRotationMatrix(), tA + shift);
    s.A_true.push_back(A);
    s.B_true.push_back(B);
    s.C_true.push_back(C);
    s.data.A.push_back(An);
    s.data.B.push_back(Bn);
    s.data.C.push_back(Cn);
    s.data.lines.push_back(0);
  }
  return s;
}

}  // namespace cm::calibration
