#include "calibration/calibration_json.h"

#include "core/json_members.h"

namespace cm::calibration {

const char* const kCalibrationFrames =
    "X = ^E T_M (flange <- marker), Y = ^E T_P (flange <- probe), Z = ^R T_T (robot <- tracker); mm";

void to_json(nlohmann::json& j, const CalibrationErrors& e) {
  CM_JSON_MEMBERS(j, e, e_M, e_P, e_z, e_t, theta_M, theta_P, theta_z, theta_t);
  j["test_poses"] = e.poses;
}

void to_json(nlohmann::json& j, const ConvergenceRow& r) {
  j = r.errors;
  j["n"] = r.n;
}

void to_json(nlohmann::json& j, const LinearSolution& s) { describe_json(j, s); }

void to_json(nlohmann::json& j, const RefinedSolution& s) { describe_json(j, s); }

void to_json(nlohmann::json& j, const RobustSolution& s) {
  j = s.solution;
  CM_JSON_MEMBERS(j, s, weights, outliers, iterations, median_score);
}

void to_json(nlohmann::json& j, const CalibrationResult& r) {
  j = {{"method", r.method}, {"condition", r.condition}, {"frames", kCalibrationFrames}, {"X", r.X}, {"Z", r.Z},
       {"X_raw", r.X_raw},   {"Z_raw", r.Z_raw}};
  if (r.has_probe) j["Y"] = r.Y, j["Y_raw"] = r.Y_raw;
  if (r.two_z) j["Z_probe"] = r.Z_probe, j["Z_probe_raw"] = r.Z_probe_raw;
  if (r.method == "refined")
    j["iterations"] = r.iterations, j["cost_qr36"] = r.initial_cost, j["cost_refined"] = r.final_cost;
  if (r.method == "robust") j["outliers"] = r.outliers, j["iterations"] = r.iterations;
}

void to_json(nlohmann::json& j, const SimulatedCalibration& s) {
  const CalibrationSimulationOptions& o = s.options;
  CM_JSON_MEMBERS(j, s, X, Y, Z);
  CM_JSON_MEMBERS(j, o, n, seed, robot_sigma_deg, robot_sigma_mm);
  j["point_sigma_mm"] = o.point_sigma, j["robot_range_mm"] = o.robot_range;
  j["marker_side_mm"] = o.marker_side, j["probe_side_mm"] = o.probe_side, j["frames"] = kCalibrationFrames;
}

}  // namespace cm::calibration
