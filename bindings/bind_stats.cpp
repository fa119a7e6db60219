// corticomap.stats: per-vertex mapping statistics on a given field matrix X (numpy float64,
// (n_vertices, n_pulses)) and responses y ((n_pulses,)), returning (n_vertices,) float64 arrays.
// device: "auto" (OpenCL when a device exists), "cpu" (double), "opencl" (float). Constant
// responses give zeros and a RuntimeWarning. corticomap.stats.regression: per-vertex pyNIBS-model fits
// and their R^2 (stats/regression.h).
#include "bench/stats_benchmark.h"
#include "convert.h"
#include "field/field_request.h"
#include "stats/centre_of_gravity.h"
#include "stats/map_on_device.h"

namespace cm::py_bindings {
namespace {

using namespace cm::stats;
void warn_if(bool constant) {
  if (constant) PyErr_WarnEx(PyExc_RuntimeWarning, "responses are constant: the map is all zeros", 1);
}

// run(prepared y, vertex-major X) without the GIL on the checked field matrix X and responses y, then the
// constant-responses warning.
template <class F>
auto without_gil(const RowMatrix& X, const std::vector<double>& y, F run) {
  const HostMatrix hm = checked_vertex_major(X.data(), size_t(X.rows()), size_t(X.cols()), y.size(), "X");
  const PreparedResponses p = prepare_responses(y, "y");
  decltype(run(p, hm)) out;
  {
    py::gil_scoped_release release;
    out = run(p, hm);
  }
  warn_if(p.constant);
  return out;
}

// centre_of_gravity with the constant-responses warning (vertices (0, 3): the point alone).
CentreOfGravity warned_cog(const PointMatrix& vertices, const PointMatrix& coil_centres, const std::vector<double>& y,
                           const std::string& kind, double no_response_value) {
  const CentreOfGravity g = centre_of_gravity(vertices, coil_centres, y, parse_response_kind(kind), no_response_value);
  warn_if(g.constant_responses);
  return g;
}

std::vector<double> map_statistic(Statistic s, const RowMatrix& X, const std::vector<double>& y,
                                  const std::string& device, const std::string& kind, const std::string& method) {
  const StatOptions o{parse_response_kind(kind), parse_kendall_method(method)};
  const field::Device on = field::parse_device(device);
  return without_gil(
      X, y, [&](const PreparedResponses& p, const HostMatrix& hm) { return statistic_map_on(s, p, hm, o, on); });
}

}  // namespace

void bind_stats(py::module_& m) {
  auto st = m.def_submodule("stats", "per-vertex mapping statistics ([Matthaeus2008] §4.3) on a field matrix");
  const StatOptions d;
  const std::string common =
      "X: (n_vertices, n_pulses) field values; y: (n_pulses,) responses; device 'auto'|'cpu'|'opencl'; "
      "response_kind 'amplitude'|'threshold'. Returns (n_vertices,).";
  struct Entry {
    const char* name;
    Statistic stat;
    const char* doc;
  };
  for (const Entry& e : {Entry{"kendall_tau_b", Statistic::Kendall,
                               "Kendall's tau-b with ties per vertex (|tau| for threshold data); method "
                               "'auto'|'pairs'|'merge' (Kendall only). "},
                         Entry{"pearson", Statistic::Pearson, "Pearson's rho per vertex (|rho| for threshold data). "},
                         Entry{"correlation_ratio", Statistic::Ratio,
                               "Correlation ratio eta(Y|X), hybrid Parzen formula ([Matthaeus2008] 4.14). "},
                         Entry{"nmi", Statistic::NMI, "Normalised mutual information, Sturges' equal-width bins. "}}) {
    const Statistic s = e.stat;
    st.def(
        e.name,
        [s](const RowMatrix& X, const std::vector<double>& y, const std::string& device, const std::string& kind,
            const std::string& method) { return map_statistic(s, X, y, device, kind, method); },
        "X"_a, "y"_a, "device"_a = field::device_name(field::Device::Auto),
        "response_kind"_a = response_kind_name(d.kind), "method"_a = kendall_method_name(d.kendall),
        (e.doc + common).c_str());
  }
  const auto kind_arg = "response_kind"_a = response_kind_name(d.kind),
             no_response = "no_response_value"_a = kDefaultNoResponseValue;
  st.def(
      "centre_of_gravity",
      [](const PointMatrix& vertices, const PointMatrix& coil_centres, const std::vector<double>& y,
         const std::string& k,
         double no_response_value) { return warned_cog(vertices, coil_centres, y, k, no_response_value).map; },
      "vertices"_a, "coil_centres"_a, "y"_a, kind_arg, no_response,
      "Centre-of-gravity map ([Matthaeus2008] Eq. 4.15): normalised distance of each vertex (N, 3) mm to the "
      "response-weighted mean of the coil centres (n, 3) mm; nearest 0, farthest 1 (hotspot = minimum).");
  st.def(
      "centre_of_gravity_point",
      [](const PointMatrix& coil_centres, const std::vector<double>& y, const std::string& k,
         double no_response_value) {
        return warned_cog(PointMatrix(0, 3), coil_centres, y, k, no_response_value).point;
      },
      "coil_centres"_a, "y"_a, kind_arg, no_response,
      "The weighted centre p_cog (3,) mm of Eq. 4.15 (threshold data, Eq. 4.18: sites with y >= "
      "no_response_value are non-responders and carry no weight; y_max is the largest responder threshold, "
      "weights y_max - y).");
  st.def("sturges_bins", &sturges_bins, "n"_a, "NMI bin count for n pulses: ceil(log2 n) + 1.");
  bind_results<RegressionMap, bench::StatsBenchmark>(st);
  st.def(
      "regression",
      [](const RowMatrix& X, const std::vector<double>& y, const std::string& model, const std::string& device) {
        const RegressionModel kind = parse_regression_model(model);
        const field::Device on = field::parse_device(device);
        return without_gil(
            X, y, [&](const PreparedResponses& p, const HostMatrix& hm) { return regression_map_on(kind, p, hm, on); });
      },
      "X"_a, "y"_a, "model"_a = regression_model_name(RegressionModel::Sigmoid4),
      "device"_a = field::device_name(field::Device::Auto),
      "per-vertex least-squares fit of y on each row of X (n_vertices, n_pulses) with a pyNIBS model "
      "(linear, exp, sigmoid4; bounds and starts in kernels/stats_regression.h): a RegressionMap");
  using SC = bench::StatsBenchmarkCase;
  bind_option_classes<SC>(st);
  st.def(
      "run_benchmark",
      [](const std::vector<std::pair<size_t, int>>& sizes, int repeats, const py::kwargs& kw) {
        std::vector<SC> cases = sizes.empty() ? bench::default_stats_benchmark_cases() : std::vector<SC>(sizes.size());
        for (size_t i = 0; i < sizes.size(); ++i) std::tie(cases[i].n_vertices, cases[i].n_pulses) = sizes[i];
        for (auto& c : cases) set_options(kw, c);
        py::gil_scoped_release release;
        return bench::run_stats_benchmark(cases, repeats);
      },
      "sizes"_a = std::vector<std::pair<size_t, int>>{}, "repeats"_a = 3,
      options_doc<SC>("Statistic-only timings over synthetic field matrices; sizes [(n_vertices, n_pulses), ...], "
                      "default 327,684 x 34 and 100,000 x 1000. Not a test.")
          .c_str());
}

}  // namespace cm::py_bindings
