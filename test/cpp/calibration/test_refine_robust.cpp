// Levenberg-Marquardt refinement and the IRLS-robust QR36: exact recovery without noise, local
// optimality of the refined solution (no rigid perturbation lowers the objective), cost not above
// the orthonormalised QR36 start, and outlier rejection.
#include <gtest/gtest.h>

#include "calibration/calibration_errors.h"
#include "calibration/linear_calibration.h"
#include "calibration/nonlinear_refinement.h"
#include "calibration/robust_calibration.h"
#include "calibration_fixtures.h"
#include "core/input_error.h"

namespace cm::calibration {
namespace {

using test::max_abs_diff;

Pose perturbation(const Eigen::Vector3d& w, const Eigen::Vector3d& v) {
  Pose T = Pose::Identity();
  if (w.norm() > 0) T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  T.topRightCorner<3, 1>() = v;
  return T;
}

TEST(Refinement, ConvergesToTheTruthFromAFarStart) {
  const auto s = test::noise_free(15, 31);
  const Pose X0 = s.X * perturbation({0.1, -0.05, 0.08}, {5, -3, 2});
  const Pose Y0 = s.Y * perturbation({-0.07, 0.1, 0.02}, {-4, 2, 6});
  const Pose Z0 = s.Z * perturbation({0.05, 0.05, -0.1}, {20, -10, 15});
  const RefinedSolution r = refine_calibration(s.data.A, s.data.B, s.data.C, X0, Y0, Z0);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(max_abs_diff(r.X, s.X), 1e-8);
  EXPECT_LT(max_abs_diff(r.Y, s.Y), 1e-8);
  EXPECT_LT(max_abs_diff(r.Z, s.Z), 1e-8);
  EXPECT_LT(r.final_cost, 1e-12);
}

TEST(Refinement, WithoutAStartItStartsFromQr36AndRefusesAPartialStart) {
  const auto s = test::noisy(20, 33);
  const auto& d = s.data;
  const LinearSolution L = solve_qr36(d.A, d.B, d.C);
  const RefinedSolution from_qr36 = refine_calibration(d.A, d.B, d.C, L.X, L.Y, L.Z, {}, 50);
  const RefinedSolution r = refine_calibration(d.A, d.B, d.C, std::nullopt, std::nullopt, std::nullopt, 50);
  EXPECT_EQ(r.X, from_qr36.X);
  EXPECT_EQ(r.Z, from_qr36.Z);
  EXPECT_EQ(r.final_cost, from_qr36.final_cost);
  EXPECT_EQ(r.iterations, from_qr36.iterations);
  const RefinedSolution given = refine_calibration(d.A, d.B, d.C, std::optional<Pose>(s.X), s.Y, s.Z);
  EXPECT_EQ(given.initial_cost, calibration_cost(d.A, d.B, d.C, s.X, s.Y, s.Z));
  EXPECT_THROW(refine_calibration(d.A, d.B, d.C, std::optional<Pose>(L.X), std::nullopt, std::optional<Pose>(L.Z)),
               cm::InputError);
}

TEST(Refinement, IsALocalMinimumNoWorseThanOrthonormalisedQr36) {
  const auto s = test::noisy(40, 32);
  const auto& d = s.data;
  const LinearSolution L = solve_qr36(d.A, d.B, d.C);
  const RefinedSolution r = refine_calibration(d.A, d.B, d.C, L.X, L.Y, L.Z);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.initial_cost, calibration_cost(d.A, d.B, d.C, L.X, L.Y, L.Z), 1e-12 * r.initial_cost);
  EXPECT_LE(r.final_cost, r.initial_cost);
  // The unconstrained linear optimum bounds the rigid one from below.
  EXPECT_GE(r.final_cost, calibration_cost(d.A, d.B, d.C, L.X_raw, L.Y_raw, L.Z_raw) * (1 - 1e-9));
  for (int which = 0; which < 3; ++which)
    for (int k = 0; k < 6; ++k)
      for (double h : {1e-5, -1e-5}) {
        Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
        (k < 3 ? w : v)(k % 3) = k < 3 ? h : 100 * h;
        Pose X = r.X, Y = r.Y, Z = r.Z;
        Pose& T = which == 0 ? X : which == 1 ? Y : Z;
        T = T * perturbation(w, v);
        EXPECT_GE(calibration_cost(d.A, d.B, d.C, X, Y, Z), r.final_cost * (1 - 1e-12))
            << "matrix " << which << " direction " << k << " step " << h;
      }
}

TEST(Robust, IgnoresGrossOutliersThatSpoilQr36) {
  auto s = test::noisy(40, 33);
  auto& d = s.data;
  const std::vector<size_t> bad = {3, 17, 29};
  // Gross tracking errors: a marker reading 15 mm off, a probe 2 degrees off, a robot pose 10 mm off.
  d.B[3](0, 3) += 15;
  d.C[17].topLeftCorner<3, 3>() =
      d.C[17].topLeftCorner<3, 3>() * Eigen::AngleAxisd(2 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  d.A[29](2, 3) += 10;
  const RobustSolution r = solve_qr36_robust(d.A, d.B, d.C);
  EXPECT_EQ(r.outliers, bad);
  // Reference: QR36 on the clean poses only.
  std::vector<Pose> A, B, C;
  for (size_t i = 0; i < d.size(); ++i)
    if (std::find(bad.begin(), bad.end(), i) == bad.end()) {
      A.push_back(d.A[i]);
      B.push_back(d.B[i]);
      C.push_back(d.C[i]);
    }
  const LinearSolution clean = solve_qr36(A, B, C);
  const LinearSolution plain = solve_qr36(d.A, d.B, d.C);
  // Inlier weights are not all exactly 1, so agreement is at the noise level, not exact.
  EXPECT_LT((r.solution.Z.topRightCorner<3, 1>() - clean.Z.topRightCorner<3, 1>()).norm(), 0.02);
  const auto err = [&](const LinearSolution& L) {
    return (L.Z.topRightCorner<3, 1>() - s.Z.topRightCorner<3, 1>()).norm() +
           (L.Y.topRightCorner<3, 1>() - s.Y.topRightCorner<3, 1>()).norm();
  };
  EXPECT_GT(err(plain), 5 * err(r.solution));
}

TEST(Robust, CleanDataKeepsEveryPose) {
  const auto s = test::noisy(60, 34);
  const RobustSolution r = solve_qr36_robust(s.data.A, s.data.B, s.data.C);
  EXPECT_TRUE(r.outliers.empty());
  const auto nf = test::noise_free(10, 35);
  const RobustSolution e = solve_qr36_robust(nf.data.A, nf.data.B, nf.data.C);
  EXPECT_LT(max_abs_diff(e.solution.Z_raw, nf.Z), 1e-9);
}

}  // namespace
}  // namespace cm::calibration
