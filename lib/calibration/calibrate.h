#pragma once
// One entry point for the calibration methods on a data set, and their evaluation ([Wang2018]):
//   "qr36"    one-step QR36 (Eqs 3-6) -> X, Y, Z
//   "qr24"    QR24 on (A, B) -> X, Z and, with probe data, on (A, C) -> Y, Z_probe (two Z's)
//   "refined" QR36 followed by Levenberg-Marquardt over rigid X, Y, Z (nonlinear_refinement.h)
//   "robust"  IRLS-weighted QR36 with Tukey weights (robust_calibration.h)
// Errors (Eqs 8-13) are computed from the raw linear matrices for qr36/qr24/robust, as in the paper
// (the product E is orthonormalised, not each factor), and from the rigid ones for "refined".
#include <string>
#include <vector>

#include "calibration/calibration_data.h"
#include "calibration/calibration_errors.h"
#include "core/describe.h"

namespace cm::calibration {

struct CalibrationResult {
  std::string method;
  Pose X, Y, Z, Z_probe;
  Pose X_raw, Y_raw, Z_raw, Z_probe_raw;
  bool has_probe = false;
  bool two_z = false;
  std::vector<size_t> outliers;
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  double condition = 0;
};
CM_DESCRIBE(CalibrationResult, "one method on a data set (CLI `calibrate`)", (method), (X, "orthonormalised / rigid"),
            (Y), (Z), (Z_probe, "the probe's own Z for qr24 with probe data, else Z"),
            (X_raw, "before orthonormalisation (= the rigid ones for refined)"), (Y_raw), (Z_raw), (Z_probe_raw),
            (has_probe), (two_z, "qr24 with probe data"), (outliers, "robust: 0-based training rows with weight 0"),
            (iterations, "refined / robust"), (initial_cost, "refined: the squared Eq. 7 objective before LM"),
            (final_cost, "refined: after LM"),
            (condition, "of the (column-scaled) linear system, the worse of two for qr24"))

// "qr36", "qr24", "refined" or "robust". Throws InputError for an unknown method or when the method
// needs probe data the set lacks.
constexpr const char* kDefaultMethod = "qr36";
CalibrationResult calibrate(const CalibrationData& train, const std::string& method);

// Mean errors on the test poses; use_raw selects X_raw... (default: as described above).
CalibrationErrors evaluate(const CalibrationResult& result, const CalibrationData& test, bool use_raw = true);

}  // namespace cm::calibration
