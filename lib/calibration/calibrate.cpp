#include "calibration/calibrate.h"

#include <algorithm>

#include "calibration/linear_calibration.h"
#include "calibration/nonlinear_refinement.h"
#include "calibration/robust_calibration.h"
#include "core/input_error.h"

namespace cm::calibration {
namespace {

void take_linear(CalibrationResult& r, const LinearSolution& s) {
  r.X = s.X;
  r.Y = s.Y;
  r.Z = r.Z_probe = s.Z;
  r.X_raw = s.X_raw;
  r.Y_raw = s.Y_raw;
  r.Z_raw = r.Z_probe_raw = s.Z_raw;
  r.condition = s.condition;
}

}  // namespace

CalibrationResult calibrate(const CalibrationData& train, const std::string& method) {
  CalibrationResult r;
  r.method = method;
  r.has_probe = train.has_probe();
  if (method != "qr36" && method != "qr24" && method != "refined" && method != "robust")
    throw InputError("unknown calibration method '" + method + "' (expected qr36, qr24, refined or robust)");
  if (method != "qr24" && !train.has_probe())
    throw_input_error(train.path, 0,
                      "method '" + method +
                          "' needs probe columns C11..C34 (only qr24 works on "
                          "marker data alone)");
  if (method == "qr36") {
    take_linear(r, solve_qr36(train.A, train.B, train.C));
  } else if (method == "qr24") {
    const LinearSolution m = solve_qr24(train.A, train.B);
    take_linear(r, m);
    if (train.has_probe()) {
      const LinearSolution p = solve_qr24(train.A, train.C);
      r.two_z = true;
      r.Y = p.X;
      r.Y_raw = p.X_raw;
      r.Z_probe = p.Z;
      r.Z_probe_raw = p.Z_raw;
      r.condition = std::max(r.condition, p.condition);
    }
  } else if (method == "refined") {
    const LinearSolution s = solve_qr36(train.A, train.B, train.C);
    const RefinedSolution f = refine_calibration(train.A, train.B, train.C, s.X, s.Y, s.Z);
    r.X = r.X_raw = f.X;
    r.Y = r.Y_raw = f.Y;
    r.Z = r.Z_raw = r.Z_probe = r.Z_probe_raw = f.Z;
    r.iterations = f.iterations;
    r.initial_cost = f.initial_cost;
    r.final_cost = f.final_cost;
    r.condition = s.condition;
  } else {  // robust
    const RobustSolution s = solve_qr36_robust(train.A, train.B, train.C);
    take_linear(r, s.solution);
    r.outliers = s.outliers;
    r.iterations = s.iterations;
  }
  return r;
}

CalibrationErrors evaluate(const CalibrationResult& r, const CalibrationData& test, bool use_raw) {
  if (r.has_probe && !test.has_probe()) throw_input_error(test.path, 0, "test rows have no probe columns C11..C34");
  const std::vector<Pose> none;
  const std::vector<Pose>& C = r.has_probe ? test.C : none;
  if (use_raw) return calibration_errors_two_z(r.X_raw, r.Y_raw, r.Z_raw, r.Z_probe_raw, test.A, test.B, C);
  return calibration_errors_two_z(r.X, r.Y, r.Z, r.Z_probe, test.A, test.B, C);
}

}  // namespace cm::calibration
