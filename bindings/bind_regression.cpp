// corticomap.stats.regression: per-vertex pyNIBS-model fits and their R^2 (stats/regression.h).
#include <cmath>

#include "bindings.h"
#include "opencl/opencl_runtime.h"
#include "stats/regression.h"

namespace cm::py_bindings {
namespace {

using namespace cm::stats;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::object json_to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

py::array_t<double> to_numpy(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace

void bind_regression(py::module_& m) {
  py::module_ st = m.attr("stats").cast<py::module_>();
  py::class_<RegressionMap>(st, "RegressionMap", "per-vertex fits of one pyNIBS model (stats/regression.h)")
      .def_property_readonly("model", [](const RegressionMap& r) { return regression_model_name(r.model); },
                             "linear, exp or sigmoid4")
      .def_property_readonly("r2", [](const RegressionMap& r) { return to_numpy(r.r2); },
                             "(n_vertices,) R^2 = 1 - SS_res / SS_tot of the best fit, in [0, 1]")
      .def_readonly("parameter_names", &RegressionMap::parameter_names,
                    "linear: slope, intercept; exp: x0, r, y0; sigmoid4: x0, r, amp, y0")
      .def_property_readonly("parameters", [](const RegressionMap& r) {
        py::dict d;
        for (size_t k = 0; k < r.parameter_names.size(); ++k) d[py::str(r.parameter_names[k])] = to_numpy(r.parameters[k]);
        return d;
      }, "name -> (n_vertices,) fitted parameter in original units (x0: field at half-maximum, V/m)")
      .def("to_dict", [](const RegressionMap& r) { return json_to_python(to_json(r)); },
           "{'model', 'r2', 'parameters'} as lists");
  st.def(
      "regression",
      [](const Array& X, const Array& y_in, const std::string& model, const std::string& device) {
        if (X.ndim() != 2) throw py::value_error("X must have shape (n_vertices, n_pulses)");
        if (y_in.ndim() != 1) throw py::value_error("y must be a 1-D array (one response per pulse)");
        const std::vector<double> yv(y_in.data(), y_in.data() + y_in.size());
        if (static_cast<size_t>(X.shape(1)) != yv.size())
          throw py::value_error("X has " + std::to_string(X.shape(1)) + " pulses (columns) but y has " +
                                std::to_string(yv.size()) + " responses");
        for (py::ssize_t k = 0; k < X.size(); ++k)
          if (!std::isfinite(X.data()[k])) throw py::value_error("X contains a non-finite value");
        const RegressionModel mdl = parse_regression_model(model);
        bool cl = false;
        if (device == "opencl") {
          if (!opencl::available()) throw py::value_error("device='opencl' but no OpenCL device was found");
          cl = true;
        } else if (device == "auto") {
          cl = opencl::available();
        } else if (device != "cpu") {
          throw py::value_error("device must be 'auto', 'cpu' or 'opencl', got '" + device + "'");
        }
        const PreparedResponses y = prepare_responses(yv, "y");
        const HostMatrix hm = vertex_major(X.data(), static_cast<size_t>(X.shape(0)), yv.size());
        RegressionMap r;
        {
          py::gil_scoped_release release;
          r = cl ? regression_map_opencl(mdl, y, hm) : regression_map_cpu(mdl, y, hm);
        }
        if (y.constant)
          py::module_::import("warnings").attr("warn")("responses are constant: the map is all zeros",
                                                       py::module_::import("builtins").attr("RuntimeWarning"));
        return r;
      },
      py::arg("X"), py::arg("y"), py::arg("model") = "sigmoid4", py::arg("device") = "auto",
      "per-vertex least-squares fit of y on each row of X (n_vertices, n_pulses) with a pyNIBS model "
      "(linear, exp, sigmoid4; bounds and starts in kernels/stats_regression.h): a RegressionMap");
}

}  // namespace cm::py_bindings
