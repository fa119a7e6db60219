#pragma once
// Nonlinear refinement of a QR36 solution (beyond [Wang2018]): Levenberg-Marquardt over rigid
// X, Y, Z (18 parameters, right-multiplied increments X <- X [Exp(w), v]) minimising
//   sum_i weight_i^2 (|A_i X - Z B_i|_F^2 + |A_i Y - Z C_i|_F^2),
// the squared residual of the paper's Eq. 7, which is also what QR36's least squares minimises
// over unconstrained 3x4 matrices (|A^-1 M|_F = |M|_F for rigid A and M with a zero last row).
// The Jacobian is analytic. Inputs mm; start from orthonormalised matrices.
#include <optional>
#include <vector>

#include "core/describe.h"
#include "core/rigid_transform.h"

namespace cm::calibration {

struct RefinedSolution {
  Pose X, Y, Z;
  double initial_cost = 0;
  double final_cost = 0;
  int iterations = 0;
  bool converged = false;
};
CM_DESCRIBE(RefinedSolution, "Levenberg-Marquardt over rigid X, Y, Z", (X, "rigid"), (Y, "rigid"), (Z, "rigid"),
            (initial_cost, "the squared Eq. 7 objective at the start (mm^2, rotation entries unitless)"), (final_cost),
            (iterations), (converged, "relative cost change or step below 1e-12"))

RefinedSolution refine_calibration(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                                   const Pose& X0, const Pose& Y0, const Pose& Z0,
                                   const std::vector<double>& weights = {}, int max_iterations = 100);

// From X0, Y0, Z0 when all three are given, from QR36's orthonormalised solution (linear_calibration.h)
// when none is; InputError when only some are.
RefinedSolution refine_calibration(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                                   const std::optional<Pose>& X0, const std::optional<Pose>& Y0,
                                   const std::optional<Pose>& Z0, int max_iterations = 100);
// The objective above, for tests and reports.
double calibration_cost(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                        const Pose& X, const Pose& Y, const Pose& Z, const std::vector<double>& weights = {});

}  // namespace cm::calibration
