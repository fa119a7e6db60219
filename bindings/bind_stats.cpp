// corticomap.stats: per-vertex mapping statistics on a given field matrix X (numpy float64,
// (n_vertices, n_pulses)) and responses y ((n_pulses,)), returning (n_vertices,) float64 arrays.
// device: "auto" (OpenCL when a device exists), "cpu" (double), "opencl" (float). Constant
// responses give zeros and a RuntimeWarning.
#include "convert.h"
#include "field/field_request.h"
#include "stats/centre_of_gravity.h"
#include "bench/stats_benchmark.h"
#include "stats/stats_cpu.h"
#include "stats/stats_opencl.h"

namespace cm::py_bindings {
namespace {

using namespace cm::stats;
using FieldMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void warn_if(bool constant) {
  if (constant) PyErr_WarnEx(PyExc_RuntimeWarning, "responses are constant: the map is all zeros", 1);
}

Eigen::VectorXd map_statistic(Statistic s, const FieldMatrix& X, const std::vector<double>& y,
                              const std::string& device, const std::string& kind, const std::string& method) {
  if (size_t(X.cols()) != y.size())
    throw py::value_error("X has " + std::to_string(X.cols()) + " pulses (columns) but y has " +
                          std::to_string(y.size()) + " responses");
  if (!X.allFinite()) throw py::value_error("X contains a non-finite value");
  const StatOptions o{parse_response_kind(kind), parse_kendall_method(method)};
  const bool cl = field::resolve_device(field::parse_device(device)) == field::Device::OpenCL;
  const PreparedResponses p = prepare_responses(y, "y");
  const HostMatrix hm = vertex_major(X.data(), size_t(X.rows()), y.size());
  std::vector<double> out;
  {
    py::gil_scoped_release release;
    out = cl ? statistic_map_opencl(s, p, hm, o) : statistic_map_cpu(s, p, hm, o);
  }
  warn_if(p.constant);
  return Eigen::Map<Eigen::VectorXd>(out.data(), Eigen::Index(out.size()));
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
        [s](const FieldMatrix& X, const std::vector<double>& y, const std::string& device, const std::string& kind,
            const std::string& method) { return map_statistic(s, X, y, device, kind, method); },
        py::arg("X"), py::arg("y"), py::arg("device") = field::device_name(field::Device::Auto),
        py::arg("response_kind") = response_kind_name(d.kind), py::arg("method") = kendall_method_name(d.kendall),
        (e.doc + common).c_str());
  }
  st.def(
      "centre_of_gravity",
      [](const PointMatrix& vertices, const PointMatrix& coil_centres, const std::vector<double>& y,
         const std::string& kind, double no_response_value) {
        const CentreOfGravity g =
            centre_of_gravity(vertices, coil_centres, y, parse_response_kind(kind), no_response_value);
        warn_if(g.constant_responses);
        return g.map;
      },
      py::arg("vertices"), py::arg("coil_centres"), py::arg("y"), py::arg("response_kind") = response_kind_name(d.kind),
      py::arg("no_response_value") = kDefaultNoResponseValue,
      "Centre-of-gravity map ([Matthaeus2008] Eq. 4.15): normalised distance of each vertex (N, 3) mm to the "
      "response-weighted mean of the coil centres (n, 3) mm; nearest 0, farthest 1 (hotspot = minimum).");
  st.def(
      "centre_of_gravity_point",
      [](const PointMatrix& coil_centres, const std::vector<double>& y, const std::string& kind,
         double no_response_value) {
        const CentreOfGravity g =
            centre_of_gravity(PointMatrix(0, 3), coil_centres, y, parse_response_kind(kind), no_response_value);
        warn_if(g.constant_responses);
        return g.point;
      },
      py::arg("coil_centres"), py::arg("y"), py::arg("response_kind") = response_kind_name(d.kind),
      py::arg("no_response_value") = kDefaultNoResponseValue,
      "The weighted centre p_cog (3,) mm of Eq. 4.15 (threshold data, Eq. 4.18: sites with y >= "
      "no_response_value are non-responders and carry no weight; y_max is the largest responder threshold, "
      "weights y_max - y).");
  st.def("sturges_bins", &sturges_bins, py::arg("n"), "NMI bin count for n pulses: ceil(log2 n) + 1.");
  using SB = bench::StatsBenchmark;
  fields(result_class<SB>(st, "StatsBenchmark",
                          "statistic timings: opencl_device ('' without OpenCL), cpu_threads, timings (stat, device, "
                          "method, n_vertices, n_pulses, seconds, checksum per case)"),
         "opencl_device", &SB::opencl_device, "cpu_threads", &SB::cpu_threads)
      .def_property_readonly("timings", [](const SB& b) { return nlohmann::json(b)["timings"]; });
  const bench::StatsBenchmarkCase bc;
  st.def(
      "run_benchmark",
      [](const std::vector<std::pair<size_t, int>>& sizes, const std::string& stat, const std::string& method,
         bool opencl, bool cpu, int repeats) {
        std::vector<bench::StatsBenchmarkCase> cases = sizes.empty() ? bench::default_stats_benchmark_cases()
                                                                     : std::vector<bench::StatsBenchmarkCase>(sizes.size());
        for (size_t i = 0; i < sizes.size(); ++i) cases[i].n_vertices = sizes[i].first, cases[i].n_pulses = sizes[i].second;
        for (auto& c : cases) c.stat = parse_statistic(stat), c.kendall = parse_kendall_method(method), c.opencl = opencl, c.cpu = cpu;
        py::gil_scoped_release release;
        return bench::run_stats_benchmark(cases, repeats);
      },
      py::arg("sizes") = std::vector<std::pair<size_t, int>>{}, py::arg("stat") = statistic_name(bc.stat),
      py::arg("method") = kendall_method_name(bc.kendall), py::arg("opencl") = bc.opencl, py::arg("cpu") = bc.cpu,
      py::arg("repeats") = 3,
      "Statistic-only timings over synthetic field matrices; sizes [(n_vertices, n_pulses), ...], "
      "default 327,684 x 34 and 100,000 x 1000. Not a test.");
}

}  // namespace cm::py_bindings
