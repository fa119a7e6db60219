// corticomap.calibration: one-step hand/eye + coil calibration ([Wang2018]; lib/calibration).
// Pose stacks are float64 numpy arrays of shape (n, 4, 4): A = ^R T_E (robot base <- flange),
// B = ^T T_M (tracker <- marker), C = ^T T_P (tracker <- probe); single poses are (4, 4); mm.
// Results: X = ^E T_M, Y = ^E T_P, Z = ^R T_T (orthonormalised) and the raw linear solutions.
#include <optional>

#include "calibration/calibration_json.h"
#include "calibration/handheld_calibration.h"
#include "calibration/linear_calibration.h"
#include "convert.h"
#include "core/horn_absolute_orientation.h"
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
  fields(result_class<L>(cal, "LinearSolution",
                         "QR36/QR24 least squares: X = ^E T_M, Y = ^E T_P (identity for QR24), Z = ^R T_T "
                         "(orthonormalised), X_raw, Y_raw, Z_raw (the linear solution), rank of D, residual |D w - b|, "
                         "condition (of D with unit-norm columns)"),
         "X", &L::X, "Y", &L::Y, "Z", &L::Z, "X_raw", &L::X_raw, "Y_raw", &L::Y_raw, "Z_raw", &L::Z_raw, "rank",
         &L::rank, "residual", &L::residual, "condition", &L::condition);
  using RS = RefinedSolution;
  fields(result_class<RS>(cal, "RefinedSolution",
                          "Levenberg-Marquardt over rigid X, Y, Z: initial_cost, final_cost (the squared Eq. 7 "
                          "objective), iterations, converged"),
         "X", &RS::X, "Y", &RS::Y, "Z", &RS::Z, "initial_cost", &RS::initial_cost, "final_cost", &RS::final_cost,
         "iterations", &RS::iterations, "converged", &RS::converged);
  using RB = RobustSolution;
  fields(result_class<RB>(cal, "RobustSolution",
                          "IRLS-robust QR36: solution (the LinearSolution of the last weighted solve), Tukey weights "
                          "per pose in [0, 1], outliers (0-based poses with weight 0), iterations, median_score (mm)"),
         "solution", &RB::solution, "weights", &RB::weights, "outliers", &RB::outliers, "iterations", &RB::iterations,
         "median_score", &RB::median_score);
  using CR = CalibrationResult;
  fields(result_class<CR>(cal, "CalibrationResult",
                          "one method on a data set (CLI `calibrate`): X, Y, Z, Z_probe (the probe's own Z for qr24 "
                          "with probe data, else Z) and their *_raw, has_probe, two_z, outliers (robust: 0-based "
                          "training rows), iterations, initial_cost / final_cost (refined), condition"),
         "method", &CR::method, "X", &CR::X, "Y", &CR::Y, "Z", &CR::Z, "Z_probe", &CR::Z_probe, "X_raw", &CR::X_raw,
         "Y_raw", &CR::Y_raw, "Z_raw", &CR::Z_raw, "Z_probe_raw", &CR::Z_probe_raw, "has_probe", &CR::has_probe,
         "two_z", &CR::two_z, "outliers", &CR::outliers, "iterations", &CR::iterations, "initial_cost",
         &CR::initial_cost, "final_cost", &CR::final_cost, "condition", &CR::condition);
  using E = CalibrationErrors;
  fields(result_class<E>(cal, "CalibrationErrors",
                         "mean errors of Eqs 8-13 over `poses` test poses: e_M, e_P, e_z, e_t (mm), theta_M, theta_P, "
                         "theta_z, theta_t (degrees)"),
         "e_M", &E::e_M, "e_P", &E::e_P, "e_z", &E::e_z, "e_t", &E::e_t, "theta_M", &E::theta_M, "theta_P",
         &E::theta_P, "theta_z", &E::theta_z, "theta_t", &E::theta_t, "poses", &E::poses);
  fields(result_class<ConvergenceRow>(cal, "ConvergenceRow", "the errors after training on rows 1..n"), "n",
         &ConvergenceRow::n, "errors", &ConvergenceRow::errors);
  fields(py::class_<CalibrationData>(cal, "CalibrationData",
                                     "a calibration set: A (n, 4, 4) ^R T_E, B ^T T_M, C ^T T_P (None without probe "
                                     "columns), the file line of each pose, path"),
         "A", &CalibrationData::A, "B", &CalibrationData::B, "lines", &CalibrationData::lines, "path",
         &CalibrationData::path)
      .def_property_readonly("C", [](const CalibrationData& d) { return d.has_probe() ? OptStack(d.C) : std::nullopt; });
  using SC = SimulatedCalibration;
  fields(result_class<SC>(cal, "SimulatedCalibration",
                          "[Wang2018]'s simulated protocol: disturbed A, B, C (n, 4, 4), the truth X, Y, Z and "
                          "the undisturbed A_true, B_true, C_true"),
         "X", &SC::X, "Y", &SC::Y, "Z", &SC::Z, "A_true", &SC::A_true, "B_true", &SC::B_true, "C_true", &SC::C_true)
      .def_property_readonly("A", [](const SC& s) { return s.data.A; })
      .def_property_readonly("B", [](const SC& s) { return s.data.B; })
      .def_property_readonly("C", [](const SC& s) { return s.data.C; });

  auto nogil = py::call_guard<py::gil_scoped_release>();
  cal.def("qr36", [](const Stack& A, const Stack& B, const Stack& C) { return solve_qr36(A, B, C); }, py::arg("A"),
          py::arg("B"), py::arg("C"), nogil,
          "QR36 ([Wang2018] Eqs 3-6): X, Y, Z from A_i X = Z B_i, A_i Y = Z C_i by QR least squares.");
  cal.def("qr24", [](const Stack& A, const Stack& B) { return solve_qr24(A, B); }, py::arg("A"), py::arg("B"), nogil,
          "QR24 (Ernst et al. 2012): X, Z from A_i X = Z B_i by QR least squares.");
  cal.def(
      "errors",
      [](const Stack& A, const Stack& B, const OptStack& C, const Pose& X, const std::optional<Pose>& Y, const Pose& Z,
         const std::optional<Pose>& Z_probe) {
        if (C && !Y) throw py::value_error("errors: Y is needed with probe poses C");
        return calibration_errors_two_z(X, Y.value_or(Pose::Identity()), Z, Z_probe.value_or(Z), A, B, C.value_or(Stack{}));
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
  const RobustOptions ro;
  cal.def(
      "robust",
      [](const Stack& A, const Stack& B, const Stack& C, double tukey_c, double length_mm) {
        RobustOptions o;
        o.tukey_c = tukey_c, o.length_mm = length_mm;
        return solve_qr36_robust(A, B, C, o);
      },
      py::arg("A"), py::arg("B"), py::arg("C"), py::arg("tukey_c") = ro.tukey_c, py::arg("length_mm") = ro.length_mm,
      nogil, "IRLS-robust QR36 (Tukey weights per pose); outliers are 0-based pose indices.");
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
  const CalibrationSimulationOptions so;
  cal.def(
      "simulate",
      [](size_t n, std::uint64_t seed, double point_sigma, double robot_sigma_deg, double robot_sigma_mm,
         double robot_range, double marker_side, double probe_side) {
        return simulate_calibration(
            {n, seed, point_sigma, robot_sigma_deg, robot_sigma_mm, robot_range, marker_side, probe_side});
      },
      py::arg("n") = so.n, py::arg("seed") = so.seed, py::arg("point_sigma") = so.point_sigma,
      py::arg("robot_sigma_deg") = so.robot_sigma_deg, py::arg("robot_sigma_mm") = so.robot_sigma_mm,
      py::arg("robot_range") = so.robot_range, py::arg("marker_side") = so.marker_side,
      py::arg("probe_side") = so.probe_side, "The [Wang2018]'s simulated-data protocol (deterministic per seed).");
  cal.def("handheld", &handheld_probe_calibration, py::arg("X"), py::arg("B_a"), py::arg("C_a"),
          "Handheld coil calibration, Eq. 15: Y = X B_a^-1 C_a.");
  cal.def("coil_frame", &coil_frame_from_points, py::arg("c0"), py::arg("c1"), py::arg("c2"),
          py::arg("offset_along_z") = 0.0,
          "[Matthaeus2008] Eqs 3.2-3.5: coil frame from centre c0, front point c1 (away from the handle), right-rim "
          "point c2 (mm), returned as the package coil frame (x = right rim, y = handle = -front, z into the head), the "
          "frame planning.target returns.");
  cal.def("orthonormalise", &orthonormalise, py::arg("T"),
          "Rotation part replaced by U V^T of its SVD (det +1), translation kept.");
  cal.def(
      "horn",
      [](const PointMatrix& source, const PointMatrix& target) {
        if (source.rows() != target.rows()) throw py::value_error("source and target need the same N");
        require_finite(source, "source"), require_finite(target, "target");
        return horn_absolute_orientation(source.transpose(), target.transpose());
      },
      py::arg("source"), py::arg("target"),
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
