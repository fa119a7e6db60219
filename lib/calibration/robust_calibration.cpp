#include "calibration/robust_calibration.h"

#include <algorithm>
#include <cmath>

#include "calibration/calibration_errors.h"

namespace cm::calibration {

std::vector<double> pose_outlier_scores(const std::vector<Pose>& A, const std::vector<Pose>& B,
                                        const std::vector<Pose>& C, const Pose& X, const Pose& Y, const Pose& Z,
                                        double length_mm) {
  std::vector<double> r(A.size());
  const double L = length_mm * M_PI / 180.0;  // per degree
  for (size_t i = 0; i < A.size(); ++i) {
    const PoseError e = pose_error(X, Y, Z, Z, A[i], B[i], &C[i]);
    r[i] = std::sqrt(e.e_M * e.e_M + e.e_P * e.e_P + L * L * (e.theta_M * e.theta_M + e.theta_P * e.theta_P));
  }
  return r;
}

RobustSolution solve_qr36_robust(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                                 const RobustOptions& o) {
  RobustSolution s;
  s.solution = solve_qr36(A, B, C);
  s.weights.assign(A.size(), 1.0);
  for (int it = 0; it < o.max_iterations; ++it) {
    s.iterations = it + 1;
    const auto& L = s.solution;
    std::vector<double> r = pose_outlier_scores(A, B, C, L.X_raw, L.Y_raw, L.Z_raw, o.length_mm);
    std::vector<double> sorted = r;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    s.median_score = sorted[sorted.size() / 2];
    const double cut = o.tukey_c * std::max(s.median_score, 1e-12);
    std::vector<double> w(A.size());
    double change = 0;
    for (size_t i = 0; i < A.size(); ++i) {
      const double u = r[i] / cut;
      w[i] = u < 1 ? (1 - u * u) * (1 - u * u) : 0.0;
      change = std::max(change, std::abs(w[i] - s.weights[i]));
    }
    s.weights = w;
    std::vector<double> row_scale(A.size());
    for (size_t i = 0; i < A.size(); ++i) row_scale[i] = std::sqrt(w[i]);
    s.solution = solve_qr36(A, B, C, row_scale);
    if (change < 1e-6) break;
  }
  s.outliers.clear();
  for (size_t i = 0; i < A.size(); ++i)
    if (s.weights[i] == 0) s.outliers.push_back(i);
  return s;
}

}  // namespace cm::calibration
