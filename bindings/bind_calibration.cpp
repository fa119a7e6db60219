// corticomap.calibration: one-step hand/eye + coil calibration ([Wang2018]; lib/calibration).
// Pose stacks are float64 numpy arrays of shape (n, 4, 4): A = ^R T_E (robot base <- flange),
// B = ^T T_M (tracker <- marker), C = ^T T_P (tracker <- probe); single poses are (4, 4); mm.
// Results: X = ^E T_M, Y = ^E T_P, Z = ^R T_T (orthonormalised) and the raw linear solutions.
#include <optional>

#include "calibration/calibration_json.h"
#include "calibration/handheld_calibration.h"
#include "calibration/linear_calibration.h"
#include "convert.h"
#include "core/validate.h"

namespace cm::py_bindings {

using namespace calibration;
namespace {

using Stack = std::vector<Pose>;
using OptStack = std::optional<Stack>;

CalibrationData data_from(const Stack& A, const Stack& B, const OptStack& C) {
  CalibrationData d{A, B, C.value_or(Stack{}), std::vector<long>(A.size(), 0), "arrays"};
  if (d.B.size() != d.A.size() || (!d.C.empty() && d.C.size() != d.A.size()))
    throw py::value_error("A, B and C must hold the same number of poses");
  return d;
}

}  // namespace

void bind_calibration(py::module_& m) {
  auto cal = m.def_submodule("calibration", "one-step hand/eye + coil calibration (QR36, QR24, refined, robust)");
  bind_results<LinearSolution, RefinedSolution, RobustSolution, CalibrationResult, CalibrationErrors, ConvergenceRow,
               CalibrationData, SimulatedCalibration>(cal);

  auto nogil = py::call_guard<py::gil_scoped_release>();
  const auto weights = "weights"_a = std::vector<double>{};
  cal.def("qr36", &solve_qr36, "A"_a, "B"_a, "C"_a, weights, nogil,
          "QR36 ([Wang2018] Eqs 3-6): X, Y, Z from A_i X = Z B_i, A_i Y = Z C_i by (weighted) QR least squares.");
  cal.def("qr24", &solve_qr24, "A"_a, "B"_a, weights, nogil,
          "QR24 (Ernst et al. 2012): X, Z from A_i X = Z B_i by (weighted) QR least squares.");
  cal.def(
      "errors",
      [](const Stack& A, const Stack& B, const OptStack& C, const Pose& X, const std::optional<Pose>& Y, const Pose& Z,
         const std::optional<Pose>& Z_probe) {
        if (C && !Y) throw py::value_error("errors: Y is needed with probe poses C");
        return calibration_errors_two_z(X, Y.value_or(Pose::Identity()), Z, Z_probe.value_or(Z), A, B,
                                        C.value_or(Stack{}));
      },
      "A"_a, "B"_a, "C"_a = py::none(), "X"_a, "Y"_a = py::none(), "Z"_a, "Z_probe"_a = py::none(),
      "Mean errors of Eqs 8-13 on test poses (mm, degrees); Z_probe: the probe's own Z (QR24).");
  cal.def("refined",
          py::overload_cast<const Stack&, const Stack&, const Stack&, const std::optional<Pose>&,
                            const std::optional<Pose>&, const std::optional<Pose>&, int>(&refine_calibration),
          "A"_a, "B"_a, "C"_a, "X0"_a = py::none(), "Y0"_a = py::none(), "Z0"_a = py::none(), "max_iterations"_a = 100,
          nogil,
          "Levenberg-Marquardt over rigid X, Y, Z minimising the squared Eq. 7 residual; starts from QR36 by default.");
  def_options<RobustOptions>(cal, "robust", &solve_qr36_robust,
                             "IRLS-robust QR36 (Tukey weights per pose); outliers are 0-based pose indices.", "A"_a,
                             "B"_a, "C"_a);
  cal.def(
      "calibrate",
      [](const Stack& A, const Stack& B, const OptStack& C, const std::string& method) {
        return calibrate(data_from(A, B, C), method);
      },
      "A"_a, "B"_a, "C"_a = py::none(), "method"_a = kDefaultMethod,
      "The CLI's methods (qr36, qr24, refined, robust) on arrays; qr24 with C also gives Y and Z_probe.");
  const ConvergenceDefaults cd;
  cal.def(
      "convergence",
      [](const Stack& A, const Stack& B, const Stack& C, const std::string& method, size_t n_min, size_t n_max,
         size_t test_first, size_t test_last, bool use_raw) {
        return convergence_run(data_from(A, B, C), method, n_min, n_max, {test_first, test_last}, use_raw);
      },
      "A"_a, "B"_a, "C"_a, "method"_a = kDefaultMethod, "n_min"_a = cd.n_min, "n_max"_a = cd.n_max,
      "test_first"_a = cd.test.first, "test_last"_a = cd.test.last, "use_raw"_a = true,
      "The paper's convergence study: errors on rows test_first..test_last (1-based) after training on 1..n.");
  using SO = CalibrationSimulationOptions;
  def_options<SO>(
      cal, "simulate",
      [](size_t n, SO o) {
        o.n = n;
        return simulate_calibration(o);
      },
      "[Wang2018]'s simulated-data protocol with n poses (deterministic per seed).", "n"_a = SO{}.n);
  cal.def("handheld", &handheld_probe_calibration, "X"_a, "B_a"_a, "C_a"_a,
          "Handheld coil calibration, Eq. 15: Y = X B_a^-1 C_a.");
  cal.def(
      "coil_frame", &coil_frame_from_points, "c0"_a, "c1"_a, "c2"_a, "offset_along_z"_a = 0.0,
      "[Matthaeus2008] Eqs 3.2-3.5: coil frame from centre c0, front point c1 (away from the handle), right-rim "
      "point c2 (mm), returned as the package coil frame (x = right rim, y = handle = -front, z into the head), the "
      "frame planning.target returns.");
  cal.def("orthonormalise", &orthonormalise, "T"_a,
          "Rotation part replaced by U V^T of its SVD (det +1), translation kept.");
  cal.def("horn", &horn_points, "source"_a, "target"_a,
          "Horn's quaternion absolute orientation: rigid T with target ~ T source; (N, 3) arrays, mm.");
  cal.def("read_csv", &read_calibration_csv, "path"_a,
          "Calibration CSV (A11..A34, B11..B34[, C11..C34]) -> CalibrationData (A, B, C (n, 4, 4)).");
  cal.def(
      "write_csv",
      [](const std::string& path, const Stack& A, const Stack& B, const OptStack& C) {
        write_calibration_csv(path, data_from(A, B, C));
      },
      "path"_a, "A"_a, "B"_a, "C"_a = py::none());
  cal.def(
      "rigidity_warnings",
      [](const Stack& A, const Stack& B, const OptStack& C, double tolerance) {
        return rigidity_warnings(data_from(A, B, C), tolerance);
      },
      "A"_a, "B"_a, "C"_a = py::none(), "tolerance"_a = 1e-3,
      "Messages naming the poses whose rotation part is not orthonormal within tolerance.");
}

}  // namespace cm::py_bindings
