#pragma once
// Simulated calibration data, [Wang2018]'s "Simulated data" protocol (after [Ernst2012]):
//   X, Y: random rotations, translation elements uniform in [-50, 50] mm;
//   Z: random rotation, translation elements uniform in +-[500, 2000] mm (random sign);
//   A_i: random rotations, translation elements uniform in [-robot_range, robot_range] mm (the paper
//        leaves this open; default 500 mm);
//   B_i = Z^-1 A_i X, C_i = Z^-1 A_i Y; then the 4 points of the marker (50 mm square) and the probe
//   (25 mm square; both sides are options) are moved by B_i, C_i, each coordinate disturbed by N(0, point_sigma) and
//   the matrices re-fitted with Horn's method: B~_i = horn(marker, B_i marker + S_i); A~_i = [R[A_i] rot_a(theta),
//   T[A_i] + s], a a random unit axis, theta ~ N(0, robot_sigma_deg), s ~ N(0, robot_sigma_mm) per element.
// Random rotations are uniform on SO(3) (normalised Gaussian quaternions). Deterministic: one
// std::mt19937_64 stream with our own uniform and Box-Muller normal sampling, identical on every
// platform, draws taken in a fixed order (see the .cpp).
#include <cstdint>
#include <random>

#include "calibration/calibration_data.h"
#include "core/describe.h"

namespace cm::calibration {

struct CalibrationSimulationOptions {
  size_t n = 500;
  std::uint64_t seed = 1;
  double point_sigma = 0.05;      // mm, each marker/probe point coordinate
  double robot_sigma_deg = 0.05;  // degrees, robot rotation about a random axis
  double robot_sigma_mm = 0.05;   // mm, each robot translation element
  double robot_range = 500.0;     // mm, robot translation elements in [-range, range]
  double marker_side = 50.0;      // mm, the marker's 4-point square
  double probe_side = 25.0;       // mm, the probe's 4-point square
};

struct SimulatedCalibration {
  CalibrationData data;
  Pose X, Y, Z;
  std::vector<Pose> A_true, B_true, C_true;
  CalibrationSimulationOptions options;  // what made it
};
CM_DESCRIBE(SimulatedCalibration, "[Wang2018]'s simulated protocol",
            (
                A, [](const SimulatedCalibration& s) { return s.data.A; }, "(n, 4, 4) disturbed"),
            (
                B, [](const SimulatedCalibration& s) { return s.data.B; }, "disturbed"),
            (
                C, [](const SimulatedCalibration& s) { return s.data.C; }, "disturbed"),
            (X, "the truth"), (Y, "the truth"), (Z, "the truth"), (A_true, "undisturbed"), (B_true, "undisturbed"),
            (C_true, "undisturbed"))

SimulatedCalibration simulate_calibration(const CalibrationSimulationOptions& options);

// Platform-independent random numbers on top of std::mt19937_64 (whose output sequence the
// standard fixes, unlike std::normal_distribution's).
struct Rng {
  explicit Rng(std::uint64_t seed) : engine(seed) {}
  double uniform();                      // [0, 1), 53 bits
  double uniform(double lo, double hi);  // [lo, hi)
  double normal();                       // N(0, 1), Box-Muller
  Eigen::Matrix3d rotation();            // uniform on SO(3)
  Eigen::Vector3d unit_vector();         // uniform on the sphere
  std::mt19937_64 engine;
};

}  // namespace cm::calibration
