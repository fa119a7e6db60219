#include "calibration/calibration_json.h"

#include "core/json_eigen.h"

namespace cm::calibration {

const char* const kCalibrationFrames =
    "X = ^E T_M (flange <- marker), Y = ^E T_P (flange <- probe), Z = ^R T_T (robot <- tracker); mm";

void to_json(nlohmann::json& j, const CalibrationErrors& e) {
  j = {{"e_M", e.e_M},         {"e_P", e.e_P},         {"e_z", e.e_z},         {"e_t", e.e_t},
       {"theta_M", e.theta_M}, {"theta_P", e.theta_P}, {"theta_z", e.theta_z}, {"theta_t", e.theta_t},
       {"test_poses", e.poses}};
}

void to_json(nlohmann::json& j, const ConvergenceRow& r) {
  j = r.errors;
  j["n"] = r.n;
}

void to_json(nlohmann::json& j, const LinearSolution& s) {
  j = {{"X", s.X},         {"Y", s.Y},         {"Z", s.Z},       {"X_raw", s.X_raw},         {"Y_raw", s.Y_raw},
       {"Z_raw", s.Z_raw}, {"rank", s.rank}, {"residual", s.residual}, {"condition", s.condition}};
}

void to_json(nlohmann::json& j, const RefinedSolution& s) {
  j = {{"X", s.X},
       {"Y", s.Y},
       {"Z", s.Z},
       {"initial_cost", s.initial_cost},
       {"final_cost", s.final_cost},
       {"iterations", s.iterations},
       {"converged", s.converged}};
}

void to_json(nlohmann::json& j, const RobustSolution& s) {
  j = s.solution;
  j.update(nlohmann::json{{"weights", s.weights},
                          {"outliers", s.outliers},
                          {"iterations", s.iterations},
                          {"median_score", s.median_score}});
}

void to_json(nlohmann::json& j, const CalibrationResult& r) {
  j = {{"method", r.method}, {"condition", r.condition}, {"frames", kCalibrationFrames},
       {"X", r.X},           {"Z", r.Z},                 {"X_raw", r.X_raw},
       {"Z_raw", r.Z_raw}};
  if (r.has_probe) j["Y"] = r.Y, j["Y_raw"] = r.Y_raw;
  if (r.two_z) j["Z_probe"] = r.Z_probe, j["Z_probe_raw"] = r.Z_probe_raw;
  if (r.method == "refined")
    j["iterations"] = r.iterations, j["cost_qr36"] = r.initial_cost, j["cost_refined"] = r.final_cost;
  if (r.method == "robust") j["outliers"] = r.outliers, j["iterations"] = r.iterations;
}

void to_json(nlohmann::json& j, const SimulatedCalibration& s) {
  const CalibrationSimulationOptions& o = s.options;
  j = {{"X", s.X},
       {"Y", s.Y},
       {"Z", s.Z},
       {"n", o.n},
       {"seed", o.seed},
       {"point_sigma_mm", o.point_sigma},
       {"robot_sigma_deg", o.robot_sigma_deg},
       {"robot_sigma_mm", o.robot_sigma_mm},
       {"robot_range_mm", o.robot_range},
       {"marker_side_mm", o.marker_side},
       {"probe_side_mm", o.probe_side},
       {"frames", kCalibrationFrames}};
}

}  // namespace cm::calibration
