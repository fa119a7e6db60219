#include "calibration/linear_calibration.h"

#include <string>

#include "core/input_error.h"
#include "core/validate.h"

namespace cm::calibration {

Pose orthonormalise(const Pose& T) {
  require_finite(T, "orthonormalise: T");
  Pose out = T;
  out.topLeftCorner<3, 3>() = nearest_rotation(T.topLeftCorner<3, 3>());
  out.row(3) << 0, 0, 0, 1;
  return out;
}

namespace {

// Rows of Eq. 6 for one tracked matrix M (B or C): A^{-1} Z M - U = 0 with U = X or Y, i.e.
// R[A^-1] Z M(:, j) = U(:, j) - T[A^-1] [j == 4]. zcol/ucol: first column of vec(Z), vec(U) in w.
template <typename DMat, typename BVec>
void add_rows(const Pose& Ainv, const Pose& M, long row, long zcol, long ucol, DMat& D, BVec& b) {
  const Eigen::Matrix3d Ra = Ainv.topLeftCorner<3, 3>();
  for (int j = 0; j < 4; ++j) {
    for (int k = 0; k < 3; ++k) D.template block<3, 3>(row + 3 * j, zcol + 3 * k) = Ra * M(k, j);
    if (j == 3) D.template block<3, 3>(row + 9, zcol + 9) = Ra;
    D.template block<3, 3>(row + 3 * j, ucol + 3 * j) = -Eigen::Matrix3d::Identity();
  }
  b.template segment<3>(row + 9) = -Ainv.topRightCorner<3, 1>();
}

Pose unvec(const Eigen::VectorXd& w, long offset) {
  Pose T = Pose::Identity();
  for (int j = 0; j < 4; ++j)
    for (int r = 0; r < 3; ++r) T(r, j) = w(offset + 3 * j + r);
  return T;
}

void check_inputs(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>* C,
                  const std::vector<double>& weights, const char* method) {
  const std::string m = method;
  if (B.size() != A.size() || (C && C->size() != A.size()))
    throw InputError(m + ": A, B" + (C ? ", C" : "") + " must have one matrix per pose (got " +
                     std::to_string(A.size()) + ", " + std::to_string(B.size()) +
                     (C ? ", " + std::to_string(C->size()) : std::string()) + ")");
  if (A.size() < 3)
    throw InputError(m + ": needs at least 3 robot poses in general position, got " + std::to_string(A.size()) +
                     " (with 2 poses the solution is not unique)");
  if (!weights.empty() && weights.size() != A.size())
    throw InputError(m + ": " + std::to_string(weights.size()) + " weights for " + std::to_string(A.size()) + " poses");
  for (size_t i = 0; i < A.size(); ++i)
    if (!A[i].allFinite() || !B[i].allFinite() || (C && !(*C)[i].allFinite()))
      throw InputError(m + ": pose " + std::to_string(i + 1) + " has non-finite entries");
}

LinearSolution solve(const Eigen::MatrixXd& D, const Eigen::VectorXd& b, long unknowns, const char* method,
                     size_t poses) {
  const Eigen::VectorXd scale = D.colwise().norm().transpose().cwiseMax(1e-300);
  const Eigen::MatrixXd Ds = D * scale.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Ds);
  // Relative pivot threshold: exact degeneracies (pure translation) give ~1e-16 relative pivots,
  // well-posed data ~1e-2.
  qr.setThreshold(1e-10);
  LinearSolution s;
  s.rank = qr.rank();
  if (s.rank < unknowns)
    throw InputError(std::string(method) + ": the calibration system D (" + std::to_string(D.rows()) + " x " +
                     std::to_string(unknowns) + ", " + std::to_string(poses) + " poses) has rank " +
                     std::to_string(s.rank) + " < " + std::to_string(unknowns) +
                     ": the poses do not determine the unknowns (pure translation, rotations about a single "
                     "axis, or fewer than 3 distinct poses)");
  const Eigen::VectorXd w = qr.solve(b).cwiseQuotient(scale);
  s.residual = (D * w - b).norm();
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(unknowns, unknowns).triangularView<Eigen::Upper>();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues();
  s.condition = sv(0) / sv(sv.size() - 1);
  s.Z_raw = unvec(w, 0);
  s.X_raw = unvec(w, 12);
  s.Y_raw = unknowns == 36 ? unvec(w, 24) : Pose::Identity();
  s.X = orthonormalise(s.X_raw);
  s.Y = orthonormalise(s.Y_raw);
  s.Z = orthonormalise(s.Z_raw);
  return s;
}

}  // namespace

void qr36_block(const Pose& A, const Pose& B, const Pose& C, Eigen::Matrix<double, 24, 36>& D,
                Eigen::Matrix<double, 24, 1>& b) {
  D.setZero();
  b.setZero();
  const Pose Ainv = A.inverse();
  add_rows(Ainv, B, 0, 0, 12, D, b);
  add_rows(Ainv, C, 12, 0, 24, D, b);
}

LinearSolution solve_qr36(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<Pose>& C,
                          const std::vector<double>& weights) {
  check_inputs(A, B, &C, weights, "QR36");
  const long n = static_cast<long>(A.size());
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(24 * n, 36);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(24 * n);
  Eigen::Matrix<double, 24, 36> Di;
  Eigen::Matrix<double, 24, 1> bi;
  for (long i = 0; i < n; ++i) {
    qr36_block(A[i], B[i], C[i], Di, bi);
    const double w = weights.empty() ? 1.0 : weights[i];
    D.middleRows<24>(24 * i) = w * Di;
    b.segment<24>(24 * i) = w * bi;
  }
  return solve(D, b, 36, "QR36", A.size());
}

LinearSolution solve_qr24(const std::vector<Pose>& A, const std::vector<Pose>& B, const std::vector<double>& weights) {
  check_inputs(A, B, nullptr, weights, "QR24");
  const long n = static_cast<long>(A.size());
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(12 * n, 24);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(12 * n);
  for (long i = 0; i < n; ++i) {
    Eigen::Matrix<double, 12, 24> Di = Eigen::Matrix<double, 12, 24>::Zero();
    Eigen::Matrix<double, 12, 1> bi = Eigen::Matrix<double, 12, 1>::Zero();
    add_rows(A[i].inverse(), B[i], 0, 0, 12, Di, bi);
    const double w = weights.empty() ? 1.0 : weights[i];
    D.middleRows<12>(12 * i) = w * Di;
    b.segment<12>(12 * i) = w * bi;
  }
  return solve(D, b, 24, "QR24", A.size());
}

}  // namespace cm::calibration
