// corticomap.stats.regression: per-vertex pyNIBS-model fits and their R^2 (stats/regression.h).
#include "convert.h"
#include "field/field_request.h"
#include "stats/regression.h"

namespace cm::py_bindings {
namespace {

using namespace cm::stats;
using FieldMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

void bind_regression(py::module_& m) {
  py::module_ st = m.attr("stats").cast<py::module_>();
  result_class<RegressionMap>(st, "RegressionMap",
                              "per-vertex fits of one pyNIBS model (stats/regression.h): model (linear, exp, "
                              "sigmoid4), r2 (n_vertices,) = 1 - SS_res / SS_tot in [0, 1], parameter_names, "
                              "parameters {name: (n_vertices,)} in original units (x0: field at half-maximum)")
      .def_property_readonly("model", [](const RegressionMap& r) { return regression_model_name(r.model); })
      .def_property_readonly("r2", [](const RegressionMap& r) { return to_numpy(r.r2); })
      .def_readonly("parameter_names", &RegressionMap::parameter_names)
      .def_property_readonly("parameters", [](const RegressionMap& r) {
        py::dict d;
        for (size_t k = 0; k < r.parameter_names.size(); ++k) d[py::str(r.parameter_names[k])] = to_numpy(r.parameters[k]);
        return d;
      });
  st.def(
      "regression",
      [](const FieldMatrix& X, const std::vector<double>& y, const std::string& model, const std::string& device) {
        if (size_t(X.cols()) != y.size())
          throw py::value_error("X has " + std::to_string(X.cols()) + " pulses (columns) but y has " +
                                std::to_string(y.size()) + " responses");
        if (!X.allFinite()) throw py::value_error("X contains a non-finite value");
        const RegressionModel mdl = parse_regression_model(model);
        const bool cl = field::resolve_device(field::parse_device(device)) == field::Device::OpenCL;
        const PreparedResponses p = prepare_responses(y, "y");
        const HostMatrix hm = vertex_major(X.data(), size_t(X.rows()), y.size());
        RegressionMap r;
        {
          py::gil_scoped_release release;
          r = cl ? regression_map_opencl(mdl, p, hm) : regression_map_cpu(mdl, p, hm);
        }
        if (p.constant) PyErr_WarnEx(PyExc_RuntimeWarning, "responses are constant: the map is all zeros", 1);
        return r;
      },
      py::arg("X"), py::arg("y"), py::arg("model") = "sigmoid4", py::arg("device") = "auto",
      "per-vertex least-squares fit of y on each row of X (n_vertices, n_pulses) with a pyNIBS model "
      "(linear, exp, sigmoid4; bounds and starts in kernels/stats_regression.h): a RegressionMap");
}

}  // namespace cm::py_bindings
