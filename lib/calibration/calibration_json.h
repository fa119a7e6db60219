#pragma once
// The one JSON form of each calibration result, used by the CLI (`calibrate`, `simulate
// calibration --truth`) and by the Python to_dict(): poses as 4 rows of 4 (mm), errors in mm and
// degrees (keys as in the qr36 paper: e_M, e_P, e_z, e_t, theta_M, ..., test_poses).
#include <nlohmann/json.hpp>

#include "calibration/calibrate.h"
#include "calibration/calibration_simulator.h"
#include "calibration/convergence.h"
#include "calibration/nonlinear_refinement.h"
#include "calibration/robust_calibration.h"

namespace cm::calibration {

// The frames of X, Y and Z, written into result files.
extern const char* const kCalibrationFrames;

void to_json(nlohmann::json& j, const CalibrationErrors& e);
void to_json(nlohmann::json& j, const ConvergenceRow& r);   // errors + n
void to_json(nlohmann::json& j, const LinearSolution& s);   // the described fields
void to_json(nlohmann::json& j, const RefinedSolution& s);  // the described fields
void to_json(nlohmann::json& j,
             const RobustSolution& s);  // the linear keys + weights, outliers, iterations, median_score
// method, condition, frames, X, Z, X_raw, Z_raw; Y, Y_raw with probe data; Z_probe, Z_probe_raw
// for qr24 with probe data; refined: iterations, cost_qr36, cost_refined; robust: outliers
// (0-based training rows), iterations.
void to_json(nlohmann::json& j, const CalibrationResult& r);
// The truth of a simulated set: X, Y, Z, frames and the options (n, seed, point_sigma_mm, ...).
void to_json(nlohmann::json& j, const SimulatedCalibration& s);

}  // namespace cm::calibration
