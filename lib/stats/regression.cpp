#include "stats/regression.h"

#include <algorithm>
#include <stdexcept>

#include "core/enum_names.h"
#include "core/input_error.h"
#include "opencl/internal/kernel_args.h"
#include "stats/internal/stats_device.h"
#include "stats_regression.h"

namespace cm::stats {
namespace {

int model_code(RegressionModel m) {
  switch (m) {
    case RegressionModel::Linear:
      return CM_REG_LINEAR;
    case RegressionModel::Exponential:
      return CM_REG_EXP;
    case RegressionModel::Sigmoid4:
      return CM_REG_SIGMOID4;
  }
  return CM_REG_SIGMOID4;
}

RegressionMap empty_map(RegressionModel m, size_t V) {
  RegressionMap r;
  r.model = m;
  r.r2.assign(V, 0.0);
  r.parameter_names = regression_parameter_names(m);
  r.parameters.assign(r.parameter_names.size(), std::vector<double>(V, 0.0));
  return r;
}

void check_sizes(RegressionModel m, const PreparedResponses& y, const HostMatrix& X) {
  if (X.n_pulses != static_cast<size_t>(y.n))
    throw std::invalid_argument("regression map: field matrix has " + std::to_string(X.n_pulses) +
                                " pulses, responses " + std::to_string(y.n));
  check_regression_pulses(m, y.n, "responses");
}

struct RegressionArgs {
  cl::Buffer X;
  cl_int V;
  cl::Buffer yc;
  cl_float syy, ymean, yscale, tmin, tmax;
  cl_int n;
  cl::Buffer out;
  cl_int out_offset;
  cl::Buffer params;
  auto fields() const { return std::tie(X, V, yc, syy, ymean, yscale, tmin, tmax, n, out, out_offset, params); }
};
struct LinearArgs {
  cl::Buffer X;
  cl_int V;
  cl::Buffer yc;
  cl_float syy, ymean, yscale;
  cl_int n;
  cl::Buffer out;
  cl_int out_offset;
  cl::Buffer params;
  auto fields() const { return std::tie(X, V, yc, syy, ymean, yscale, n, out, out_offset, params); }
};

}  // namespace

namespace {
const EnumNames<RegressionModel> kRegressionModels = {{RegressionModel::Linear, "linear"},
                                                      {RegressionModel::Exponential, "exp"},
                                                      {RegressionModel::Sigmoid4, "sigmoid4"}};
}  // namespace

std::string regression_model_name(RegressionModel m) { return enum_name(kRegressionModels, m); }

RegressionModel parse_regression_model(const std::string& name) {
  return parse_enum(kRegressionModels, name, "regression model");
}

RegressionModel regression_model(Statistic s) {
  switch (s) {
    case Statistic::R2Linear:
      return RegressionModel::Linear;
    case Statistic::R2Exp:
      return RegressionModel::Exponential;
    case Statistic::R2Sigmoid:
      return RegressionModel::Sigmoid4;
    default:
      break;
  }
  throw std::invalid_argument("regression_model: " + statistic_name(s) + " is not a regression statistic");
}

std::vector<std::string> regression_parameter_names(RegressionModel m) {
  switch (m) {
    case RegressionModel::Linear:
      return {"slope", "intercept"};
    case RegressionModel::Exponential:
      return {"x0", "r", "y0"};
    case RegressionModel::Sigmoid4:
      return {"x0", "r", "amp", "y0"};
  }
  return {};
}

int regression_min_pulses(RegressionModel m) { return 2 * cm_reg_n_params(model_code(m)); }

void check_regression_pulses(RegressionModel m, int n, const std::string& what) {
  if (n < regression_min_pulses(m))
    throw InputError(what + ": a " + regression_model_name(m) + " fit (" +
                     std::to_string(cm_reg_n_params(model_code(m))) + " parameters) needs at least " +
                     std::to_string(regression_min_pulses(m)) + " pulses, got " + std::to_string(n));
}

nlohmann::json to_json(const RegressionMap& m) {
  nlohmann::ordered_json p;
  for (size_t k = 0; k < m.parameter_names.size(); ++k) p[m.parameter_names[k]] = m.parameters[k];
  nlohmann::ordered_json j;
  j["model"] = regression_model_name(m.model);
  j["r2"] = m.r2;
  j["parameters"] = p;
  return j;
}

double regression_value(RegressionModel m, const double* x, std::ptrdiff_t stride, const PreparedResponses& y,
                        double* params) {
  const int np = cm_reg_n_params(model_code(m));
  if (y.constant) {
    std::fill(params, params + np, 0.0);
    return 0;
  }
  if (m == RegressionModel::Linear)
    return cm_regression_linear(x, stride, y.centred.data(), y.syy, y.mean * y.scale, y.scale, y.n, params);
  const auto [tmin, tmax] = std::minmax_element(y.centred.begin(), y.centred.end());
  return cm_regression_nonlinear(model_code(m), x, stride, y.centred.data(), y.syy, y.mean * y.scale, y.scale, *tmin,
                                 *tmax, y.n, params);
}

RegressionMap regression_map_cpu(RegressionModel m, const PreparedResponses& y, const HostMatrix& X) {
  check_sizes(m, y, X);
  RegressionMap r = empty_map(m, X.n_vertices);
  if (y.constant) return r;
  const long long nv = static_cast<long long>(X.n_vertices);
  const size_t np = r.parameter_names.size();
#pragma omp parallel for schedule(dynamic, 64) if (nv >= 256)  // small maps: one thread (stats_cpu.cpp)
  for (long long v = 0; v < nv; ++v) {
    double p[CM_REG_MAX_PARAMS];
    r.r2[v] = regression_value(m, X.data + v * X.vertex_stride, X.pulse_stride, y, p);
    for (size_t k = 0; k < np; ++k) r.parameters[k][v] = p[k];
  }
  return r;
}

void regression_map_opencl(RegressionModel m, const DeviceResponses& y, const cl::Buffer& X, size_t n_vertices,
                           const cl::Buffer& out, size_t out_offset, const cl::Buffer& params) {
  if (n_vertices == 0) return;
  auto& rt = opencl::runtime();
  const int np = cm_reg_n_params(model_code(m));
  if (y.constant) {
    opencl::check(rt.queue.enqueueFillBuffer(out, 0.0f, sizeof(float) * out_offset, sizeof(float) * n_vertices),
                  "zero map");
    opencl::check(rt.queue.enqueueFillBuffer(params, 0.0f, 0, sizeof(float) * n_vertices * np), "zero parameters");
    return;
  }
  const cl_int V = static_cast<cl_int>(n_vertices), off = static_cast<cl_int>(out_offset);
  if (m == RegressionModel::Linear) {
    opencl::run("stats_map.cl", "stats_regression_linear",
                LinearArgs{X, V, y.centred, y.syy, y.ymean, y.yscale, y.n, out, off, params}, n_vertices);
    return;
  }
  opencl::run("stats_regression.cl",
              m == RegressionModel::Exponential ? "stats_regression_exp" : "stats_regression_sigmoid4",
              RegressionArgs{X, V, y.centred, y.syy, y.ymean, y.yscale, y.tmin, y.tmax, y.n, out, off, params},
              (n_vertices + 15) / 16);
}

RegressionMap regression_map_opencl(RegressionModel m, const PreparedResponses& y, const HostMatrix& X) {
  check_sizes(m, y, X);
  const size_t V = X.n_vertices, n = X.n_pulses;
  RegressionMap r = empty_map(m, V);
  if (V == 0) return r;
  std::vector<float> xf(V * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t v = 0; v < V; ++v) xf[i * V + v] = static_cast<float>(X.data[v * X.vertex_stride + i * X.pulse_stride]);
  const size_t np = r.parameter_names.size();
  xf.resize(xf.size() + kRegressionPadding, 0.0f);
  const cl::Buffer bx = opencl::upload(xf), bout = opencl::device_buffer<float>(V, CL_MEM_WRITE_ONLY),
                   bpar = opencl::device_buffer<float>(V * np, CL_MEM_WRITE_ONLY);
  regression_map_opencl(m, upload_responses(y), bx, V, bout, 0, bpar);
  opencl::read_floats(bout, V, r.r2.data(), "reading the R^2 map");
  std::vector<double> p(V * np);
  opencl::read_floats(bpar, V * np, p.data(), "reading the fitted parameters");
  for (size_t k = 0; k < np; ++k) std::copy(p.begin() + k * V, p.begin() + (k + 1) * V, r.parameters[k].begin());
  return r;
}

}  // namespace cm::stats
