// QR36 / QR24 ([Wang2018] Eqs 3-6): the layout of D against the matrix equation itself, exact
// recovery on noise-free data, recovery within the noise on the paper's simulated protocol, and the
// rank / pose-count errors.
#include <gtest/gtest.h>

#include "calibration/calibration_errors.h"
#include "calibration/linear_calibration.h"
#include "calibration_fixtures.h"
#include "core/input_error.h"

namespace cm::calibration {
namespace {

using test::max_abs_diff;

Eigen::Matrix<double, 12, 1> vec34(const Pose& T) {
  Eigen::Matrix<double, 12, 1> v;
  for (int j = 0; j < 4; ++j)
    for (int r = 0; r < 3; ++r) v(3 * j + r) = T(r, j);
  return v;
}

TEST(Qr36, BlockOfEq6MatchesTheMatrixEquation) {
  // D_i w - b_i must equal vec(A^-1 Z B - X) and vec(A^-1 Z C - Y) for any (even non-rigid) X, Y, Z.
  Rng rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const Pose A = test::random_pose(rng, 500), B = test::random_pose(rng, 900), C = test::random_pose(rng, 900);
    Pose X = Pose::Identity(), Y = Pose::Identity(), Z = Pose::Identity();
    X.topRows<3>().setRandom();
    Y.topRows<3>().setRandom();
    Z.topRows<3>().setRandom();
    Eigen::Matrix<double, 36, 1> w;
    w << vec34(Z), vec34(X), vec34(Y);
    Eigen::Matrix<double, 24, 36> D;
    Eigen::Matrix<double, 24, 1> b;
    qr36_block(A, B, C, D, b);
    Eigen::Matrix<double, 24, 1> expected;
    expected << vec34(A.inverse() * Z * B - X), vec34(A.inverse() * Z * C - Y);
    EXPECT_LT((D * w - b - expected).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Qr36, RecoversNoiseFreeDataExactly) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto s = test::noise_free(20, seed);
    const LinearSolution L = solve_qr36(s.data.A, s.data.B, s.data.C);
    EXPECT_EQ(L.rank, 36);
    EXPECT_LT(max_abs_diff(L.X_raw, s.X), 1e-9);
    EXPECT_LT(max_abs_diff(L.Y_raw, s.Y), 1e-9);
    EXPECT_LT(max_abs_diff(L.Z_raw, s.Z), 1e-9);
    EXPECT_LT(max_abs_diff(L.X, s.X), 1e-9);
    EXPECT_LT(max_abs_diff(L.Z, s.Z), 1e-9);
  }
}

TEST(Qr36, ThreePosesSuffice) {
  const auto s = test::noise_free(3, 11);
  const LinearSolution L = solve_qr36(s.data.A, s.data.B, s.data.C);
  EXPECT_LT(max_abs_diff(L.Z_raw, s.Z), 1e-9);
  EXPECT_LT(max_abs_diff(L.Y_raw, s.Y), 1e-9);
}

TEST(Qr24, RecoversNoiseFreeDataExactly) {
  const auto s = test::noise_free(20, 4);
  const LinearSolution M = solve_qr24(s.data.A, s.data.B);
  const LinearSolution P = solve_qr24(s.data.A, s.data.C);
  EXPECT_EQ(M.rank, 24);
  EXPECT_LT(max_abs_diff(M.X_raw, s.X), 1e-9);
  EXPECT_LT(max_abs_diff(M.Z_raw, s.Z), 1e-9);
  EXPECT_LT(max_abs_diff(P.X_raw, s.Y), 1e-9);
  EXPECT_LT(max_abs_diff(P.Z_raw, s.Z), 1e-9);
}

double angle_deg(const Pose& a, const Pose& b) {
  const Eigen::AngleAxisd d(a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>());
  return std::abs(d.angle()) * 180 / M_PI;
}

TEST(Qr36, RecoversWithinTheNoiseOnThePapersProtocol) {
  // 0.05 mm point noise and 0.05 deg / 0.05 mm robot noise: 250 poses pin X, Y, Z down below the
  // per-pose noise (about 0.1 mm, 0.08 deg); Z's translation, 1-3 m away, less tightly.
  const auto s = test::noisy(500, 5);
  const CalibrationData train = select_rows(s.data, {1, 250}), testing = select_rows(s.data, {251, 500});
  const LinearSolution L = solve_qr36(train.A, train.B, train.C);
  EXPECT_LT((L.X.topRightCorner<3, 1>() - s.X.topRightCorner<3, 1>()).norm(), 0.05);
  EXPECT_LT((L.Y.topRightCorner<3, 1>() - s.Y.topRightCorner<3, 1>()).norm(), 0.05);
  EXPECT_LT((L.Z.topRightCorner<3, 1>() - s.Z.topRightCorner<3, 1>()).norm(), 0.1);
  // On unseen poses the calibration predicts as well as the truth does: the remaining error is the
  // measurement noise (Eqs 8-10), within 3 %.
  const CalibrationErrors truth = calibration_errors(s.X, s.Y, s.Z, testing.A, testing.B, testing.C);
  const CalibrationErrors fit = calibration_errors(L.X_raw, L.Y_raw, L.Z_raw, testing.A, testing.B, testing.C);
  EXPECT_NEAR(fit.e_t, truth.e_t, 0.03 * truth.e_t);
  EXPECT_NEAR(fit.theta_t, truth.theta_t, 0.03 * truth.theta_t);
  EXPECT_LT(angle_deg(L.X, s.X), 0.01);
  EXPECT_LT(angle_deg(L.Y, s.Y), 0.03);  // the 25 mm probe square: twice the rotational noise
  EXPECT_LT(angle_deg(L.Z, s.Z), 0.01);
  // The raw solution is close to, but not exactly, orthonormal (the paper's premise).
  const Eigen::Matrix3d R = L.Z_raw.topLeftCorner<3, 3>();
  const double ortho = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  EXPECT_GT(ortho, 1e-9);
  EXPECT_LT(ortho, 1e-3);
}

TEST(Qr36, OrthonormaliseMatchesNearestRotation) {
  Pose T = Pose::Identity();
  T.topRows<3>() << 1.01, 0.02, 0, 5, -0.01, 0.99, 0.03, 6, 0, -0.02, 1.02, 7;
  const Pose O = orthonormalise(T);
  const Eigen::Matrix3d R = O.topLeftCorner<3, 3>();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1, 1e-14);
  EXPECT_EQ((O.topRightCorner<3, 1>() - T.topRightCorner<3, 1>()).norm(), 0.0);
  // U V^T maximises trace(R^T M): no small rotation of it does better.
  const Eigen::Matrix3d M = T.topLeftCorner<3, 3>();
  for (int k = 0; k < 3; ++k)
    for (double h : {1e-4, -1e-4}) {
      const Eigen::Matrix3d Rk = R * Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(k)).toRotationMatrix();
      EXPECT_LE((Rk.transpose() * M).trace(), (R.transpose() * M).trace() + 1e-15);
    }
}

template <typename F>
std::string input_error_message(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Qr36, FewerThanThreePosesIsAnInputError) {
  const auto s = test::noise_free(2, 6);
  const std::string msg = input_error_message([&] { solve_qr36(s.data.A, s.data.B, s.data.C); });
  EXPECT_NE(msg.find("at least 3"), std::string::npos) << msg;
  EXPECT_NE(input_error_message([&] { solve_qr24(s.data.A, s.data.B); }).find("at least 3"), std::string::npos);
}

TEST(Qr36, PureTranslationIsRankDeficient) {
  const auto s = test::noise_free(20, 7);
  Rng rng(1);
  std::vector<Pose> A, B, C;
  const Pose Zinv = rigid_inverse(s.Z);
  for (int i = 0; i < 20; ++i) {
    Pose Ai = s.data.A[0];
    for (int k = 0; k < 3; ++k) Ai(k, 3) += rng.uniform(-300, 300);
    A.push_back(Ai);
    B.push_back(Zinv * Ai * s.X);
    C.push_back(Zinv * Ai * s.Y);
  }
  const std::string msg = input_error_message([&] { solve_qr36(A, B, C); });
  EXPECT_NE(msg.find("rank"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pure translation"), std::string::npos) << msg;
  EXPECT_NE(input_error_message([&] { solve_qr24(A, B); }).find("rank"), std::string::npos);
}

TEST(Qr36, RotationsAboutOneAxisAreRankDeficient) {
  const auto s = test::noise_free(1, 8);
  Rng rng(2);
  std::vector<Pose> A, B, C;
  const Pose Zinv = rigid_inverse(s.Z);
  for (int i = 0; i < 20; ++i) {
    Pose Ai = Pose::Identity();
    Ai.topLeftCorner<3, 3>() = Eigen::AngleAxisd(rng.uniform(-1, 1), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int k = 0; k < 3; ++k) Ai(k, 3) = rng.uniform(-300, 300);
    A.push_back(Ai);
    B.push_back(Zinv * Ai * s.X);
    C.push_back(Zinv * Ai * s.Y);
  }
  EXPECT_NE(input_error_message([&] { solve_qr36(A, B, C); }).find("rank"), std::string::npos);
}

TEST(Qr36, ConditionNumberFlagsNearlyDegeneratePoses) {
  // The paper's protocol: well spread. Rotations within ~0.05 degree of each other: solvable without
  // noise, but poorly conditioned (the condition number is that of D with unit-norm columns).
  const auto s = test::noisy(20, 10);
  const LinearSolution good = solve_qr36(s.data.A, s.data.B, s.data.C);
  EXPECT_LT(good.condition, 100);
  Rng rng(3);
  std::vector<Pose> A, B, C;
  const Pose Zinv = rigid_inverse(s.Z);
  for (int i = 0; i < 20; ++i) {
    Pose Ai = s.A_true[0];
    Ai.topLeftCorner<3, 3>() =
        Ai.topLeftCorner<3, 3>() *
        Eigen::AngleAxisd(0.05 * M_PI / 180 * rng.normal(), rng.unit_vector()).toRotationMatrix();
    for (int k = 0; k < 3; ++k) Ai(k, 3) += rng.uniform(-200, 200);
    A.push_back(Ai);
    B.push_back(Zinv * Ai * s.X);
    C.push_back(Zinv * Ai * s.Y);
  }
  const LinearSolution bad = solve_qr36(A, B, C);
  EXPECT_GT(bad.condition, kPoorConditioning);
  EXPECT_LT(max_abs_diff(bad.Z_raw, s.Z), 1e-6);  // still exact without noise
  // The condition number is the ratio of D's extreme singular values after column scaling.
  const long n = static_cast<long>(A.size());
  Eigen::MatrixXd D(24 * n, 36);
  Eigen::Matrix<double, 24, 36> Di;
  Eigen::Matrix<double, 24, 1> bi;
  for (long i = 0; i < n; ++i) {
    qr36_block(A[i], B[i], C[i], Di, bi);
    D.middleRows<24>(24 * i) = Di;
  }
  const Eigen::RowVectorXd norms = D.colwise().norm();
  D = D * norms.cwiseInverse().asDiagonal();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(D).singularValues();
  EXPECT_NEAR(bad.condition, sv(0) / sv(35), 1e-6 * bad.condition);
}

TEST(Qr36, MismatchedCountsAndNonFiniteAreInputErrors) {
  const auto s = test::noise_free(5, 9);
  std::vector<Pose> C = s.data.C;
  C.pop_back();
  EXPECT_THROW(solve_qr36(s.data.A, s.data.B, C), InputError);
  std::vector<Pose> B = s.data.B;
  B[2](0, 3) = std::nan("");
  EXPECT_THROW(solve_qr36(s.data.A, B, s.data.C), InputError);
}

}  // namespace
}  // namespace cm::calibration
