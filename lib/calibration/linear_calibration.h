#pragma once
// Linear least-squares calibration by QR factorisation ([Wang2018], Eqs 3-6; QR24 of Ernst et al.
// 2012, the paper's ref. 22), followed by the paper's SVD orthonormalisation.
//   QR36: Z B_i - A_i X = 0 and Z C_i - A_i Y = 0, i = 1..n, rewritten as D w = b with
//         w = [vec(Z), vec(X), vec(Y)] (top 3x4 of each, column-major: z11, z21, ..., z34),
//         D in R^{24n x 36} (Eq. 6), solved by column-pivoting Householder QR after scaling
//         D's columns to unit norm (the same least-squares solution; the rank test and the
//         condition number then do not depend on mm versus unitless columns).
//   QR24: Z B_i - A_i X = 0 alone, D in R^{12n x 24}, w = [vec(Z), vec(X)].
// Inputs: A_i = ^R T_E, B_i = ^T T_M, C_i = ^T T_P (mm). Outputs: X = ^E T_M, Y = ^E T_P,
// Z = ^R T_T; "_raw" is the linear solution (not rigid), the others are orthonormalised.
// Throws InputError when fewer than 3 poses are given or D does not have full column rank (pure
// translation, rotations about one axis only, repeated poses): the message gives the rank.
#include <vector>

#include "core/describe.h"
#include "core/rigid_transform.h"

namespace cm::calibration {

struct LinearSolution {
  Pose X, Y, Z;
  Pose X_raw, Y_raw, Z_raw;
  long rank = 0;
  double residual = 0;
  double condition = 0;
};
CM_DESCRIBE(LinearSolution, "QR36/QR24 least squares", (X, "^E T_M, orthonormalised"),
            (Y, "^E T_P, orthonormalised (identity for QR24)"), (Z, "^R T_T, orthonormalised"),
            (X_raw, "the linear least-squares solution w, reshaped"), (Y_raw), (Z_raw),
            (rank, "numerical rank of D (36 or 24 when accepted)"), (residual, "|D w - b|_2"),
            (condition, "2-norm condition number of D with unit-norm columns"))

// Above this condition number the poses are nearly degenerate (rotations spanning about 0.1 degree,
// or nearly repeated poses): simulated data of the paper's protocol gives about 20-80.
constexpr double kPoorConditioning = 1e3;

// Per-pose weights (empty: all 1) scale the pose's rows of D and b: weighted least squares, used by
// the robust variant. Weights must be >= 0.
LinearSolution solve_qr36(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                          const std::vector<double>& weights = {});
LinearSolution solve_qr24(const std::vector<Pose>& A, const std::vector<Pose>& B,
                          const std::vector<double>& weights = {});

// The paper's final step: rotation part replaced by U V^T of its SVD (det fixed to +1), translation
// and last row kept ([0 0 0 1]).
Pose orthonormalise(const Pose& T);

// The rows D_i (24 x 36) and b_i of Eq. 6 for one pose; exposed for tests.
void qr36_block(const Pose& A, const Pose& B, const Pose& C, Eigen::Matrix<double, 24, 36>& D,
                Eigen::Matrix<double, 24, 1>& b);

}  // namespace cm::calibration
