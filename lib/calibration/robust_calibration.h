#pragma once
// Outlier-robust QR36 (beyond [Wang2018]): iteratively reweighted least squares on the paper's
// linear system (Eq. 4). Each pose gets a score from its error matrices (Eq. 8, raw linear X, Y, Z):
//   r_i = sqrt(e_M^2 + e_P^2 + L^2 (theta_M^2 + theta_P^2)),  theta in radians, L = length_mm,
// so that a gross rotation error counts (in the Frobenius residual of Eq. 7 a 2 degree probe error
// weighs as little as 0.05 mm and hides in the noise). Tukey's biweight w_i = (1 - (r_i/(c m))^2)^2
// for r_i < c m, else 0, with m = median_i r_i; the pose's 24 rows of D and b are scaled by sqrt(w_i)
// and the system re-solved until the weights settle. Poses with w_i = 0 are reported as outliers.
#include <vector>

#include "calibration/linear_calibration.h"
#include "core/describe.h"

namespace cm::calibration {

struct RobustOptions {
  double tukey_c = 4.0;      // cut-off in units of the median pose score
  double length_mm = 100.0;  // L: 1 degree of rotation error scores like 1.75 mm
  int max_iterations = 50;
};

struct RobustSolution {
  LinearSolution solution;
  std::vector<double> weights;
  std::vector<size_t> outliers;
  int iterations = 0;
  double median_score = 0;
};
CM_DESCRIBE(RobustSolution, "IRLS-robust QR36", (solution, "the LinearSolution of the last weighted solve"),
            (weights, "Tukey weights per pose, in [0, 1]"), (outliers, "0-based indices of poses with weight 0"),
            (iterations), (median_score, "m of the last iteration (mm)"))

RobustSolution solve_qr36_robust(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                                 const RobustOptions& options = {});

// The per-pose score r_i above (mm).
std::vector<double> pose_outlier_scores(const std::vector<Pose>& A, const std::vector<Pose>& B,
                                        const std::vector<Pose>& C, const Pose& X, const Pose& Y, const Pose& Z,
                                        double length_mm);

}  // namespace cm::calibration
