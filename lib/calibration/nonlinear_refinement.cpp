#include "calibration/nonlinear_refinement.h"

#include <cmath>
#include <string>

#include "calibration/linear_calibration.h"
#include "core/input_error.h"

namespace cm::calibration {
namespace {

using Mat34 = Eigen::Matrix<double, 3, 4>;

// Generators of the right-multiplied increment [Exp(w), v]: k = 0..2 rotations, 3..5 translations.
Pose generator(int k) {
  Pose G = Pose::Zero();
  if (k < 3) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;  // [e_k]x
    G(b, a) = 1;
    G(a, b) = -1;
  } else {
    G(k - 3, 3) = 1;
  }
  return G;
}

Pose increment(const Eigen::Matrix<double, 6, 1>& d) {
  Pose T = Pose::Identity();
  const Eigen::Vector3d w = d.head<3>();
  if (w.norm() > 0) T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  T.topRightCorner<3, 1>() = d.tail<3>();
  return T;
}

double weight(const std::vector<double>& w, size_t i) { return w.empty() ? 1.0 : w[i]; }

void check(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
           const std::vector<double>& weights) {
  if (B.size() != A.size() || C.size() != A.size())
    throw InputError("refinement: A, B, C must have one matrix per pose (probe data required)");
  if (A.size() < 3) throw InputError("refinement: needs at least 3 poses, got " + std::to_string(A.size()));
  if (!weights.empty() && weights.size() != A.size()) throw InputError("refinement: one weight per pose needed");
}

}  // namespace

double calibration_cost(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                        const Pose& X, const Pose& Y, const Pose& Z, const std::vector<double>& weights) {
  double cost = 0;
  for (size_t i = 0; i < A.size(); ++i) {
    const double w = weight(weights, i);
    const Mat34 rm = (A[i] * X - Z * B[i]).topRows<3>();
    const Mat34 rp = (A[i] * Y - Z * C[i]).topRows<3>();
    cost += w * w * (rm.squaredNorm() + rp.squaredNorm());
  }
  return cost;
}

RefinedSolution refine_calibration(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                                   const Pose& X0, const Pose& Y0, const Pose& Z0, const std::vector<double>& weights,
                                   int max_iterations) {
  check(A, B, C, weights);
  RefinedSolution s;
  s.X = X0;
  s.Y = Y0;
  s.Z = Z0;
  s.initial_cost = s.final_cost = calibration_cost(A, B, C, s.X, s.Y, s.Z, weights);
  const size_t n = A.size();
  Pose G[6];
  for (int k = 0; k < 6; ++k) G[k] = generator(k);
  double lambda = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    s.iterations = it + 1;
    // Normal equations accumulated pose by pose: J^T J (18 x 18) and J^T r.
    Eigen::Matrix<double, 18, 18> H = Eigen::Matrix<double, 18, 18>::Zero();
    Eigen::Matrix<double, 18, 1> g = Eigen::Matrix<double, 18, 1>::Zero();
    for (size_t i = 0; i < n; ++i) {
      const double w = weight(weights, i);
      Eigen::Matrix<double, 24, 18> J = Eigen::Matrix<double, 24, 18>::Zero();
      Eigen::Matrix<double, 24, 1> r;
      const Mat34 rm = w * (A[i] * s.X - s.Z * B[i]).topRows<3>();
      const Mat34 rp = w * (A[i] * s.Y - s.Z * C[i]).topRows<3>();
      r.head<12>() = Eigen::Map<const Eigen::Matrix<double, 12, 1>>(rm.data());
      r.tail<12>() = Eigen::Map<const Eigen::Matrix<double, 12, 1>>(rp.data());
      const Pose AX = A[i] * s.X, AY = A[i] * s.Y;
      for (int k = 0; k < 6; ++k) {
        const Mat34 dx = w * (AX * G[k]).topRows<3>();
        const Mat34 dy = w * (AY * G[k]).topRows<3>();
        const Mat34 dzm = -w * (s.Z * G[k] * B[i]).topRows<3>();
        const Mat34 dzp = -w * (s.Z * G[k] * C[i]).topRows<3>();
        J.block<12, 1>(0, k) = Eigen::Map<const Eigen::Matrix<double, 12, 1>>(dx.data());
        J.block<12, 1>(12, 6 + k) = Eigen::Map<const Eigen::Matrix<double, 12, 1>>(dy.data());
        J.block<12, 1>(0, 12 + k) = Eigen::Map<const Eigen::Matrix<double, 12, 1>>(dzm.data());
        J.block<12, 1>(12, 12 + k) = Eigen::Map<const Eigen::Matrix<double, 12, 1>>(dzp.data());
      }
      H.noalias() += J.transpose() * J;
      g.noalias() += J.transpose() * r;
    }
    bool accepted = false;
    for (int tries = 0; tries < 30 && !accepted; ++tries) {
      Eigen::Matrix<double, 18, 18> Hd = H;
      Hd.diagonal() += lambda * H.diagonal().cwiseMax(1e-12);
      const Eigen::Matrix<double, 18, 1> step = -Hd.ldlt().solve(g);
      const Pose Xn = s.X * increment(step.segment<6>(0));
      const Pose Yn = s.Y * increment(step.segment<6>(6));
      const Pose Zn = s.Z * increment(step.segment<6>(12));
      const double cost = calibration_cost(A, B, C, Xn, Yn, Zn, weights);
      if (std::isfinite(cost) && cost <= s.final_cost) {
        const double change = s.final_cost - cost;
        s.X = Xn;
        s.Y = Yn;
        s.Z = Zn;
        accepted = true;
        lambda = std::max(lambda * 0.1, 1e-12);
        if (change <= 1e-12 * std::max(s.final_cost, 1e-300) || step.norm() < 1e-12) s.converged = true;
        s.final_cost = cost;
      } else {
        lambda *= 10;
      }
    }
    if (!accepted) s.converged = true;  // no descent direction left at machine precision
    if (s.converged) break;
  }
  return s;
}

RefinedSolution refine_calibration(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                                   const std::optional<Pose>& X0, const std::optional<Pose>& Y0,
                                   const std::optional<Pose>& Z0, int max_iterations) {
  if (X0 && Y0 && Z0) return refine_calibration(A, B, C, *X0, *Y0, *Z0, {}, max_iterations);
  if (X0 || Y0 || Z0) throw InputError("refined calibration: give all of X0, Y0 and Z0, or none (start from QR36)");
  const LinearSolution s = solve_qr36(A, B, C);
  return refine_calibration(A, B, C, s.X, s.Y, s.Z, {}, max_iterations);
}

}  // namespace cm::calibration
