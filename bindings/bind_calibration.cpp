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
  using L = LinearSolution;
  CM_MEMBERS(
      result_class<L>(cal, "LinearSolution",
                      "QR36/QR24 least squares: X = ^E T_M, Y = ^E T_P (identity for QR24), Z = ^R T_T "
                      "(orthonormalised), X_raw, Y_raw, Z_raw (the linear solution), rank of D, residual |D w - b|, "
                      "condition (of D with unit-norm columns)"),
      def_readonly, L, X, Y, Z, X_raw, Y_raw, Z_raw, rank, residual, condition);
  using RS = RefinedSolution;
  CM_MEMBERS(result_class<RS>(cal, "RefinedSolution",
                              "Levenberg-Marquardt over rigid X, Y, Z: initial_cost, final_cost (the squared Eq. 7 "
                              "objective), iterations, converged"),
             def_readonly, RS, X, Y, Z, initial_cost, final_cost, iterations, converged);
  using RB = RobustSolution;
  CM_MEMBERS(
      result_class<RB>(cal, "RobustSolution",
                       "IRLS-robust QR36: solution (the LinearSolution of the last weighted solve), Tukey weights "
                       "per pose in [0, 1], outliers (0-based poses with weight 0), iterations, median_score (mm)"),
      def_readonly, RB, solution, weights, outliers, iterations, median_score);
  using CR = CalibrationResult;
  CM_MEMBERS(
      result_class<CR>(cal, "CalibrationResult",
                       "one method on a data set (CLI `calibrate`): X, Y, Z, Z_probe (the probe's own Z for qr24 "
                       "with probe data, else Z) and their *_raw, has_probe, two_z, outliers (robust: 0-based "
                       "training rows), iterations, initial_cost / final_cost (refined), condition"),
      def_readonly, CR, method, X, Y, Z, Z_probe, X_raw, Y_raw, Z_raw, Z_probe_raw, has_probe, two_z, outliers,
      iterations, initial_cost, final_cost, condition);
  using E = CalibrationErrors;
  CM_MEMBERS(
      result_class<E>(cal, "CalibrationErrors",
                      "mean errors of Eqs 8-13 over `poses` test poses: e_M, e_P, e_z, e_t (mm), theta_M, theta_P, "
                      "theta_z, theta_t (degrees)"),
      def_readonly, E, e_M, e_P, e_z, e_t, theta_M, theta_P, theta_z, theta_t, poses);
  CM_MEMBERS(result_class<ConvergenceRow>(cal, "ConvergenceRow", "the errors after training on rows 1..n"),
             def_readonly, ConvergenceRow, n, errors);
  CM_MEMBERS(
      py::class_<CalibrationData>(cal, "CalibrationData",
                                  "a calibration set: A (n, 4, 4) ^R T_E, B ^T T_M, C ^T T_P (None without probe "
                                  "columns), the file line of each pose, path"),
      def_readonly, CalibrationData, A, B, lines, path)
      .def_property_readonly("C",
                             [](const CalibrationData& d) { return d.has_probe() ? OptStack(d.C) : std::nullopt; });
  using SC = SimulatedCalibration;
  CM_MEMBERS(result_class<SC>(cal, "SimulatedCalibration",
                              "[Wang2018]'s simulated protocol: disturbed A, B, C (n, 4, 4), the truth X, Y, Z and "
                              "the undisturbed A_true, B_true, C_true"),
             def_readonly, SC, X, Y, Z, A_true, B_true, C_true)
      .def_property_readonly("A", [](const SC& s) { return s.data.A; })
      .def_property_readonly("B", [](const SC& s) { return s.data.B; })
      .def_property_readonly("C", [](const SC& s) { return s.data.C; });

  auto nogil = py::call_guard<py::gil_scoped_release>();
  const auto weights = py::arg("weights") = std::vector<double>{};
  cal.def("qr36", &solve_qr36, py::arg("A"), py::arg("B"), py::arg("C"), weights, nogil,
          "QR36 ([Wang2018] Eqs 3-6): X, Y, Z from A_i X = Z B_i, A_i Y = Z C_i by (weighted) QR least squares.");
  cal.def("qr24", &solve_qr24, py::arg("A"), py::arg("B"), weights, nogil,
          "QR24 (Ernst et al. 2012): X, Z from A_i X = Z B_i by (weighted) QR least squares.");
  cal.def(
      "errors",
      [](const Stack& A, const Stack& B, const OptStack& C, const Pose& X, const std::optional<Pose>& Y, const Pose& Z,
         const std::optional<Pose>& Z_probe) {
        if (C && !Y) throw py::value_error("errors: Y is needed with probe poses C");
        return calibration_errors_two_z(X, Y.value_or(Pose::Identity()), Z, Z_probe.value_or(Z), A, B,
                                        C.value_or(Stack{}));
      },
      py::arg("A"), py::arg("B"), py::arg("C") = py::none(), py::arg("X"), py::arg("Y") = py::none(), py::arg("Z"),
      py::arg("Z_probe") = py::none(),
      "Mean errors of Eqs 8-13 on test poses (mm, degrees); Z_probe: the probe's own Z (QR24).");
  cal.def(
      "refined",
      [](const Stack& A, const Stack& B, const Stack& C, const std::optional<Pose>& X0, const std::optional<Pose>& Y0,
         const std::optional<Pose>& Z0, int max_iterations) {
        py::gil_scoped_release release;
        if (X0 && Y0 && Z0) return refine_calibration(A, B, C, *X0, *Y0, *Z0, {}, max_iterations);
        const LinearSolution s = solve_qr36(A, B, C);
        return refine_calibration(A, B, C, s.X, s.Y, s.Z, {}, max_iterations);
      },
      py::arg("A"), py::arg("B"), py::arg("C"), py::arg("X0") = py::none(), py::arg("Y0") = py::none(),
      py::arg("Z0") = py::none(), py::arg("max_iterations") = 100,
      "Levenberg-Marquardt over rigid X, Y, Z minimising the squared Eq. 7 residual; starts from QR36 by default.");
  CM_MEMBERS(Options<RobustOptions>(cal, "RobustOptions", "Tukey's c, the length (mm) that weighs rotations"), rw,
             RobustOptions, tukey_c, length_mm, max_iterations);
  cal.def(
      "robust",
      [](const Stack& A, const Stack& B, const Stack& C, const py::kwargs& kw) {
        const auto o = options<RobustOptions>(kw);
        py::gil_scoped_release release;
        return solve_qr36_robust(A, B, C, o);
      },
      py::arg("A"), py::arg("B"), py::arg("C"),
      options_doc<RobustOptions>("IRLS-robust QR36 (Tukey weights per pose); outliers are 0-based pose indices.")
          .c_str());
  cal.def(
      "calibrate",
      [](const Stack& A, const Stack& B, const OptStack& C, const std::string& method) {
        return calibrate(data_from(A, B, C), method);
      },
      py::arg("A"), py::arg("B"), py::arg("C") = py::none(), py::arg("method") = kDefaultMethod,
      "The CLI's methods (qr36, qr24, refined, robust) on arrays; qr24 with C also gives Y and Z_probe.");
  const ConvergenceDefaults cd;
  cal.def(
      "convergence",
      [](const Stack& A, const Stack& B, const Stack& C, const std::string& method, size_t n_min, size_t n_max,
         size_t test_first, size_t test_last, bool use_raw) {
        return convergence_run(data_from(A, B, C), method, n_min, n_max, {test_first, test_last}, use_raw);
      },
      py::arg("A"), py::arg("B"), py::arg("C"), py::arg("method") = kDefaultMethod, py::arg("n_min") = cd.n_min,
      py::arg("n_max") = cd.n_max, py::arg("test_first") = cd.test.first, py::arg("test_last") = cd.test.last,
      py::arg("use_raw") = true,
      "The paper's convergence study: errors on rows test_first..test_last (1-based) after training on 1..n.");
  using SO = CalibrationSimulationOptions;
  CM_MEMBERS(Options<SO>(cal, "CalibrationSimulationOptions",
                         "seed, point_sigma (mm), robot_sigma_deg, robot_sigma_mm, robot_range, marker_side, "
                         "probe_side (mm)"),
             rw, SO, seed, point_sigma, robot_sigma_deg, robot_sigma_mm, robot_range, marker_side, probe_side);
  cal.def(
      "simulate",
      [](size_t n, const py::kwargs& kw) {
        SO o = options<SO>(kw);
        o.n = n;
        return simulate_calibration(o);
      },
      py::arg("n") = SO{}.n,
      options_doc<SO>("[Wang2018]'s simulated-data protocol with n poses (deterministic per seed).").c_str());
  cal.def("handheld", &handheld_probe_calibration, py::arg("X"), py::arg("B_a"), py::arg("C_a"),
          "Handheld coil calibration, Eq. 15: Y = X B_a^-1 C_a.");
  cal.def(
      "coil_frame", &coil_frame_from_points, py::arg("c0"), py::arg("c1"), py::arg("c2"),
      py::arg("offset_along_z") = 0.0,
      "[Matthaeus2008] Eqs 3.2-3.5: coil frame from centre c0, front point c1 (away from the handle), right-rim "
      "point c2 (mm), returned as the package coil frame (x = right rim, y = handle = -front, z into the head), the "
      "frame planning.target returns.");
  cal.def("orthonormalise", &orthonormalise, py::arg("T"),
          "Rotation part replaced by U V^T of its SVD (det +1), translation kept.");
  cal.def("horn", &horn_points, py::arg("source"), py::arg("target"),
          "Horn's quaternion absolute orientation: rigid T with target ~ T source; (N, 3) arrays, mm.");
  cal.def("read_csv", &read_calibration_csv, py::arg("path"),
          "Calibration CSV (A11..A34, B11..B34[, C11..C34]) -> CalibrationData (A, B, C (n, 4, 4)).");
  cal.def(
      "write_csv",
      [](const std::string& path, const Stack& A, const Stack& B, const OptStack& C) {
        write_calibration_csv(path, data_from(A, B, C));
      },
      py::arg("path"), py::arg("A"), py::arg("B"), py::arg("C") = py::none());
  cal.def(
      "rigidity_warnings",
      [](const Stack& A, const Stack& B, const OptStack& C, double tolerance) {
        return rigidity_warnings(data_from(A, B, C), tolerance);
      },
      py::arg("A"), py::arg("B"), py::arg("C") = py::none(), py::arg("tolerance") = 1e-3,
      "Messages naming the poses whose rotation part is not orthonormal within tolerance.");
}

}  // namespace cm::py_bindings
