#include "bindings.h"
#include "bench/map_benchmark.h"
#include "mapping/map_outputs.h"
#include "mapping/motor_map.h"
#include "mapping/simulate_mapping.h"
#include "mapping/stimulation_records.h"

namespace cm::py_bindings {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IntArray = Faces;  // converted by faces_from_numpy (checked, never wrapped)

TriangleMesh mesh_from_arrays(const Array& vertices, const IntArray& faces, const py::object& normals) {
  TriangleMesh m = mesh_from_numpy(vertices, faces, "vertices/faces");
  if (!normals.is_none()) {
    Array nrm = normals.cast<Array>();
    if (check_points(nrm, "normals") != static_cast<size_t>(m.vertices.rows()))
      throw py::value_error("normals must match vertices");
    m.normals = Eigen::Map<const PointMatrix>(nrm.data(), m.vertices.rows(), 3);
  }
  return m;
}

py::array_t<double> to_numpy(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// Records as a dict of arrays: poses (n,4,4), didt (n,), muscles, responses (n, m), or (n,)
// when single_muscle_vector and there is one muscle.
py::dict records_to_dict(const mapping::StimulationRecords& r, bool single_muscle_vector) {
  py::dict d;
  d["poses"] = poses_to_numpy(r.poses);
  d["didt"] = to_numpy(r.didt);
  d["muscles"] = r.muscles;
  const Eigen::MatrixXd& Y = r.responses;
  if (single_muscle_vector && Y.cols() == 1) {
    d["responses"] = to_numpy(std::vector<double>(Y.data(), Y.data() + Y.rows()));
    return d;
  }
  py::array_t<double> y({static_cast<py::ssize_t>(Y.rows()), static_cast<py::ssize_t>(Y.cols())});
  for (Eigen::Index i = 0; i < Y.rows(); ++i)
    for (Eigen::Index j = 0; j < Y.cols(); ++j) y.mutable_at(i, j) = Y(i, j);
  d["responses"] = y;
  return d;
}

}  // namespace

void bind_mapping(py::module_& m) {
  auto mp = m.def_submodule("mapping", "motor-cortex maps (thesis ch. 4)");
  mp.def(
      "map",
      [](const Array& vertices, const IntArray& faces, const Array& poses, const Array& responses,
         const coil::Coil& coil, const std::vector<std::string>& stats, const std::string& quantity,
         const std::string& field, const std::string& response_kind, const std::string& device,
         std::vector<std::string> muscles, std::vector<double> didt, const py::object& normals, double grid_spacing,
         bool field_summary, double no_response_value, int artificial_zeros, double artificial_radius,
         int permutations, int bootstrap, std::uint64_t seed, double confidence, double metric_fraction) {
        TriangleMesh cortex = mesh_from_arrays(vertices, faces, normals);
        auto P = poses_from_numpy(poses);
        Eigen::MatrixXd Y;
        if (responses.ndim() == 1) {
          Y = Eigen::Map<const Eigen::VectorXd>(responses.data(), responses.shape(0));
        } else if (responses.ndim() == 2) {
          Y = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
              responses.data(), responses.shape(0), responses.shape(1));
        } else {
          throw py::value_error("responses must have shape (n,) or (n, m)");
        }
        mapping::StimulationRecords rec = mapping::make_stimulation_records(P, Y, muscles, didt);
        mapping::MapOptions o;
        o.statistics.clear();
        for (const auto& s : stats) {
          if (s == "all") o.statistics = stats::all_statistics();
          else o.statistics.push_back(stats::parse_statistic(s));
        }
        o.quantity = mapping::parse_field_quantity(quantity);
        o.field = mapping::parse_field_mode(field);
        o.kind = stats::parse_response_kind(response_kind);
        o.device = field::parse_device(device);
        o.grid_spacing = grid_spacing;
        o.field_summary = field_summary;
        o.no_response_value = no_response_value;
        o.artificial_zeros = artificial_zeros;
        o.artificial_radius = artificial_radius;
        o.permutations = permutations;
        o.bootstrap = bootstrap;
        o.seed = seed;
        o.confidence = confidence;
        o.metric_fraction = metric_fraction;
        mapping::MotorMap result;
        std::vector<mapping::Hotspot> hs;
        {
          py::gil_scoped_release release;
          result = mapping::compute_motor_map(cortex, rec, coil, o);
          hs = mapping::map_hotspots(result, cortex);
        }
        py::dict maps, timing;
        py::list hotspots;
        for (size_t k = 0; k < result.layers.size(); ++k) {
          for (const auto& [name, values] : mapping::layer_arrays(result.layers[k])) maps[py::str(name)] = to_numpy(values);
          // The summary JSON's "maps" entry (map_outputs.h).
          hotspots.append(py::module_::import("json").attr("loads")(
              mapping::layer_summary_json(result.layers[k], hs[k], seed).dump()));
        }
        for (const auto& [k, v] : result.timing_s) timing[py::str(k)] = v;
        py::dict out;
        out["maps"] = maps;
        out["hotspots"] = hotspots;
        out["timing_s"] = timing;
        out["warnings"] = result.warnings;
        out["device"] = result.device;
        py::dict az;
        az["count"] = result.artificial.poses.size();
        az["radius_mm"] = result.artificial.radius_mm;
        az["value"] = result.artificial.value;
        az["poses"] = poses_to_numpy(result.artificial.poses);
        out["artificial_zeros"] = az;
        if (result.grid_nodes > 0) {
          py::dict grid;
          grid["nodes"] = result.grid_nodes;
          grid["spacing_mm"] = result.grid_spacing_mm;
          out["grid"] = grid;
        }
        if (field_summary) {
          out["field_mean"] = to_numpy(result.field_mean);
          out["field_max"] = to_numpy(result.field_max);
        }
        return out;
      },
      py::arg("vertices"), py::arg("faces"), py::arg("poses"), py::arg("responses"), py::arg("coil"),
      py::arg("stat") = std::vector<std::string>{"kendall"}, py::arg("quantity") = "magnitude",
      py::arg("field") = "grid", py::arg("response_kind") = "amplitude", py::arg("device") = "auto",
      py::arg("muscles") = std::vector<std::string>{}, py::arg("didt") = std::vector<double>{},
      py::arg("normals") = py::none(), py::arg("grid_spacing") = 1.5, py::arg("field_summary") = false,
      py::arg("no_response_value") = mapping::MapOptions{}.no_response_value,
      py::arg("artificial_zeros") = mapping::MapOptions{}.artificial_zeros,
      py::arg("artificial_radius") = mapping::MapOptions{}.artificial_radius,
      py::arg("permutations") = mapping::MapOptions{}.permutations, py::arg("bootstrap") = mapping::MapOptions{}.bootstrap,
      py::arg("seed") = mapping::MapOptions{}.seed, py::arg("confidence") = mapping::MapOptions{}.confidence,
      py::arg("metric_fraction") = mapping::MapOptions{}.metric_fraction);
  mp.def(
      "field_matrix",
      [](const Array& vertices, const Array& normals, const Array& poses, const coil::Coil& coil,
         std::vector<double> didt, const std::string& quantity, const std::string& field, double grid_spacing) {
        size_t V = check_points(vertices, "vertices");
        if (check_points(normals, "normals") != V) throw py::value_error("normals must match vertices");
        mapping::FieldMatrixInput in;
        in.coil = &coil;
        in.poses = poses_from_numpy(poses);
        in.didt = didt.empty() ? std::vector<double>(in.poses.size(), 1e6) : didt;
        if (in.didt.size() != in.poses.size()) throw py::value_error("didt needs one value per pose");
        in.quantity = mapping::parse_field_quantity(quantity);
        Eigen::Map<const cm::PointMatrix> P(vertices.data(), V, 3), N(normals.data(), V, 3);
        std::unique_ptr<field::SampledGrid> grid;
        const size_t n = in.poses.size();
        py::array_t<double> out({static_cast<py::ssize_t>(V), static_cast<py::ssize_t>(n)});
        std::vector<double> X(V * n);
        {
          py::gil_scoped_release release;
          if (mapping::parse_field_mode(field) == mapping::FieldMode::Grid) {
            grid = std::make_unique<field::SampledGrid>(field::sample_coil_grid(
                coil, mapping::mapping_grid_spec(P, in.poses, grid_spacing), field::Quantity::E, field::Device::Cpu));
            in.grid = grid.get();
          }
          mapping::field_matrix_cpu(in, P, N, X.data());
        }
        auto o = out.mutable_unchecked<2>();
        for (size_t i = 0; i < n; ++i)
          for (size_t v = 0; v < V; ++v) o(v, i) = X[i * V + v];
        return out;
      },
      py::arg("vertices"), py::arg("normals"), py::arg("poses"), py::arg("coil"),
      py::arg("didt") = std::vector<double>{}, py::arg("quantity") = "magnitude", py::arg("field") = "exact",
      py::arg("grid_spacing") = 1.5,
      "x_i(p): the (n_vertices, n_pulses) field-quantity matrix of a session (CPU, double)");
  mp.def(
      "benchmark",
      [](const std::string& cortex, const std::string& head, const std::string& coil, bool cpu, bool large_n) {
        bench::MapBenchmarkOptions o;
        o.cortex = cortex;
        o.head = head;
        o.coil = coil;
        o.cpu = cpu;
        o.large_n = large_n;
        py::gil_scoped_release release;
        return bench::run_map_benchmark(o);
      },
      py::arg("cortex"), py::arg("head"), py::arg("coil"), py::arg("cpu") = true, py::arg("large_n") = true,
      "native mapping throughput (see corticomap bench map)");
  auto records_from = [](const Array& poses, const Array& responses, const std::vector<std::string>& muscles,
                         const std::vector<double>& didt) {
    Eigen::MatrixXd Y;
    if (responses.ndim() == 1) Y = Eigen::Map<const Eigen::VectorXd>(responses.data(), responses.shape(0));
    else if (responses.ndim() == 2)
      Y = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          responses.data(), responses.shape(0), responses.shape(1));
    else throw py::value_error("responses must have shape (n,) or (n, m)");
    return mapping::make_stimulation_records(poses_from_numpy(poses), Y, muscles, didt);
  };
  mp.def(
      "check_stimuli",
      [records_from](const Array& poses, const Array& responses, const std::vector<std::string>& muscles,
                     const std::vector<double>& didt) { records_from(poses, responses, muscles, didt); },
      py::arg("poses"), py::arg("responses"), py::arg("muscles") = std::vector<std::string>{},
      py::arg("didt") = std::vector<double>{}, "raises ValueError where write_stimuli would (>= 3 pulses, rigid poses, finite)");
  mp.def(
      "write_stimuli",
      [records_from](const std::string& path, const Array& poses, const Array& responses,
                     const std::vector<std::string>& muscles, const std::vector<double>& didt) {
        mapping::write_stimulation_records(path, records_from(poses, responses, muscles, didt));
      },
      py::arg("path"), py::arg("poses"), py::arg("responses"), py::arg("muscles") = std::vector<std::string>{},
      py::arg("didt") = std::vector<double>{},
      "writes stimulation records CSV (the input of `corticomap map`): poses (n,4,4), responses (n,) or (n,m)");
  mp.def(
      "read_stimuli",
      [](const std::string& path) {
        return records_to_dict(mapping::read_stimulation_records(path), false);
      },
      py::arg("path"), "stimulation records CSV -> dict(poses (n,4,4), didt (n,), muscles, responses (n,m))");
  mp.def(
      "simulate",
      [](const Array& cv, const IntArray& cf, const Array& sv, const IntArray& sf, const coil::Coil& coil,
         int hotspot_vertex, int n, std::uint64_t seed, double noise, double spread, double yaw_jitter,
         const std::string& muscle, double didt) {
        TriangleMesh cortex = mesh_from_arrays(cv, cf, py::none()), scalp = mesh_from_arrays(sv, sf, py::none());
        mapping::MappingSimulation s;
        s.hotspot_vertex = hotspot_vertex;
        s.n_pulses = n;
        s.seed = seed;
        s.noise = noise;
        s.spread = spread;
        s.yaw_jitter = yaw_jitter;
        s.muscle = muscle;
        s.didt = didt;
        mapping::StimulationRecords r;
        {
          py::gil_scoped_release release;
          r = mapping::simulate_mapping(cortex, scalp, coil, s);
        }
        return records_to_dict(r, true);
      },
      py::arg("cortex_vertices"), py::arg("cortex_faces"), py::arg("scalp_vertices"), py::arg("scalp_faces"),
      py::arg("coil"), py::arg("hotspot_vertex"), py::arg("n") = 40, py::arg("seed") = 1, py::arg("noise") = 0.2,
      py::arg("spread") = 20.0, py::arg("yaw_jitter") = 10.0, py::arg("muscle") = "APB", py::arg("didt") = 1e6,
      "a synthetic mapping session (see corticomap simulate mapping)");
}

}  // namespace cm::py_bindings
