#pragma once
// Regression maps ([Numssen2021], pyNIBS' element-wise fits): per vertex a least-squares fit of the
// responses y on the field x with one of the pyNIBS models and its R^2 = 1 - SS_res / SS_tot.
//   linear    y = intercept + slope x                     parameters (slope, intercept)
//   exp       y = y0 + exp(r (x - x0))                    parameters (x0, r, y0)
//   sigmoid4  y = y0 + (amp - y0) / (1 + e^(-r (x - x0)))  parameters (x0, r, amp, y0)
// Bounds, starts and the Levenberg-Marquardt iteration: kernels/stats_regression.h (the one
// formula, double on the CPU, float on OpenCL). x in the field unit (V/m), y in the response unit;
// x0 of the sigmoid is the field of the half-maximum response, within the vertex's field range.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/describe.h"
#include "stats/prepared_responses.h"
#include "stats/statistic.h"
#include "stats/stats_cpu.h"

namespace cm::stats {

enum class RegressionModel { Linear, Exponential, Sigmoid4 };

// "linear", "exp", "sigmoid4" (pyNIBS' names); parse throws cm::InputError naming the choices.
std::string regression_model_name(RegressionModel m);
RegressionModel parse_regression_model(const std::string& name);
// The model of an r2-* statistic (std::invalid_argument for the others).
RegressionModel regression_model(Statistic s);
// Parameter names in output order, e.g. {"x0", "r", "amp", "y0"}.
std::vector<std::string> regression_parameter_names(RegressionModel m);
// Fewest pulses for a fit: twice the number of parameters (4 linear, 6 exp, 8 sigmoid4), so that
// half the samples are left to judge the fit. check_regression_pulses throws cm::InputError naming
// `what`, the model and the counts when n is smaller.
int regression_min_pulses(RegressionModel m);
void check_regression_pulses(RegressionModel m, int n, const std::string& what);

// Floats of slack a device field chunk needs after its last pulse row for the regression kernel
// (kernels/stats_regression.cl reads 16 vertices at a time).
constexpr size_t kRegressionPadding = 16;

struct RegressionMap {
  RegressionModel model = RegressionModel::Sigmoid4;
  std::vector<double> r2;
  std::vector<std::string> parameter_names;
  std::vector<std::vector<double>> parameters;  // [parameter][vertex], original units
};
// {parameter name: (n_vertices,)}.
inline std::map<std::string, std::vector<double>> named_parameters(const RegressionMap& r) {
  std::map<std::string, std::vector<double>> named;
  for (size_t k = 0; k < r.parameter_names.size(); ++k) named[r.parameter_names[k]] = r.parameters[k];
  return named;
}
CM_DESCRIBE(RegressionMap, "per-vertex fits of one pyNIBS model",
            (
                model, [](const RegressionMap& r) { return regression_model_name(r.model); }, "linear, exp, sigmoid4"),
            (r2, "(n_vertices,) 1 - SS_res / SS_tot in [0, 1]"), (parameter_names, "regression_parameter_names(model)"),
            (parameters, named_parameters, "{name: (n_vertices,)} in original units (x0: field at half-maximum)"))
// {"model", "r2": [...], "parameters": {"x0": [...], ...}}
nlohmann::json to_json(const RegressionMap& m);

// The map over a host field matrix; zeros when y.constant (the caller warns). Throws InputError
// when n < regression_min_pulses, std::invalid_argument when X and y differ in pulse count.
RegressionMap regression_map_cpu(RegressionModel m, const PreparedResponses& y, const HostMatrix& X);
RegressionMap regression_map_opencl(RegressionModel m, const PreparedResponses& y, const HostMatrix& X);

// One vertex, double: R^2, parameters into params (regression_parameter_names order).
double regression_value(RegressionModel m, const double* x, std::ptrdiff_t stride, const PreparedResponses& y,
                        double* params);

}  // namespace cm::stats
