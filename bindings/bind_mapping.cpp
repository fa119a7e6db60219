// corticomap.mapping: motor-cortex maps ([Matthaeus2008] ch. 4), field matrices, stimulation records and
// simulated sessions. Poses (n, 4, 4) ^M T_C, responses (n,) or (n, m), mm, A/s.
#include <variant>

#include "convert.h"
#include "field/head_model.h"
#include "bench/map_benchmark.h"
#include "field/field_request.h"
#include "mapping/map_outputs.h"
#include "mapping/simulate_mapping.h"
#include "mapping/stimulation_records.h"

namespace cm::py_bindings {
namespace {
using namespace cm::mapping;
using Stats = std::variant<std::string, std::vector<std::string>>;
using Floats = std::optional<std::vector<double>>;

TriangleMesh cortex_mesh(const PointMatrix& vertices, const MeshFaces& faces, const std::optional<PointMatrix>& normals) {
  TriangleMesh m = mesh_from_numpy(vertices, faces, "vertices/faces");
  if (normals && normals->rows() != m.vertices.rows()) throw py::value_error("normals must match vertices");
  if (normals) m.normals = *normals;
  return m;
}

}  // namespace

void bind_mapping(py::module_& m) {
  auto mp = m.def_submodule("mapping", "motor-cortex maps ([Matthaeus2008] ch. 4)");
  using SR = StimulationRecords;
  fields(py::class_<SR>(mp, "StimulationRecords",
                        "a mapping session: poses (n, 4, 4) ^M T_C (coil -> mesh, mm), didt (n,) A/s, muscles, "
                        "responses (n, m) one column per muscle, lines (file line of each pulse, 0: not from a file)"),
         "poses", &SR::poses, "didt", &SR::didt, "muscles", &SR::muscles, "responses", &SR::responses, "lines", &SR::lines);
  fields(result_class<Hotspot>(mp, "Hotspot",
                               "the best vertex of one map (muscle, stat): vertex, position_mm, value and n_max_regions, "
                               "the connected regions within 5 % of it ([Matthaeus2008] §4.5.3)"),
         "muscle", &Hotspot::muscle, "stat", &Hotspot::stat, "vertex", &Hotspot::vertex, "position_mm",
         &Hotspot::position_mm, "value", &Hotspot::value, "n_max_regions", &Hotspot::n_max_regions);
  using AZ = ArtificialZeros;
  fields(py::class_<AZ>(mp, "ArtificialZeros",
                        "[Matthaeus2008] §4.5.3.1-2: the sites added far from the stimulated region: poses (n, 4, 4) "
                        "^M T_C, their response value, radius_mm (the ring's geodesic distance), sphere_centre and "
                        "sphere_radius (mm)"),
         "poses", &AZ::poses, "value", &AZ::value, "radius_mm", &AZ::radius_mm, "sphere_centre", &AZ::sphere_centre,
         "sphere_radius", &AZ::sphere_radius);
  result_class<MapResult>(mp, "MapResult", "a mapping run; to_dict() is the CLI's summary JSON")
      .def_property_readonly("maps", [](const MapResult& r) {
        std::map<std::string, Eigen::VectorXd> maps;
        for (const auto& l : r.map.layers)
          for (const auto& [name, v] : layer_arrays(l)) maps[name] = Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
        return maps;
      }, "{'<muscle>_<stat>': (n_vertices,) array}, with '<muscle>_<stat>_<parameter>' (r2-*), '_pfwe' "
         "(permutations), '_region95' (bootstrap mask); metrics, permutations, bootstrap in to_dict()['maps']")
      .def_readonly("hotspots", &MapResult::hotspots, "one Hotspot per map")
      .def_property_readonly("timing_s", [](const MapResult& r) { return r.map.timing_s; })
      .def_property_readonly("warnings", [](const MapResult& r) { return r.map.warnings; })
      .def_property_readonly("device", [](const MapResult& r) { return r.map.device; })
      .def_property_readonly("field_mean", [](const MapResult& r) { return r.map.field_mean; }, "with field_summary")
      .def_property_readonly("field_max", [](const MapResult& r) { return r.map.field_max; }, "with field_summary")
      .def_property_readonly("artificial_zeros", [](const MapResult& r) { return r.map.artificial; })
      .def_readonly("n_vertices", &MapResult::n_vertices)
      .def_readonly("n_pulses", &MapResult::n_pulses);

  const MapOptions d;
  mp.def(
      "map",
      [](const PointMatrix& vertices, const MeshFaces& faces, const std::vector<Pose>& poses,
         const Eigen::MatrixXd& responses, const coil::Coil& coil, const Stats& stat, const std::string& quantity,
         const std::string& field, const std::string& response_kind, const std::string& device,
         const std::optional<std::vector<std::string>>& muscles, const Floats& didt,
         const std::optional<PointMatrix>& normals, double grid_spacing, bool field_summary, double no_response_value,
         int artificial_zeros, double artificial_radius, const std::string& head_model,
         const std::optional<Eigen::Vector3d>& sphere_centre, std::optional<double> sphere_radius,
         const std::optional<PointMatrix>& scalp, int permutations, int bootstrap,
         std::uint64_t seed, double confidence, double metric_fraction) {
        const TriangleMesh cortex = cortex_mesh(vertices, faces, normals);
        const StimulationRecords rec =
            make_stimulation_records(poses, responses, muscles.value_or(std::vector<std::string>{}), didt.value_or(std::vector<double>{}));
        MapOptions o;
        o.statistics.clear();
        for (const auto& s : std::holds_alternative<std::string>(stat) ? std::vector<std::string>{std::get<std::string>(stat)} : std::get<1>(stat))
          for (auto x : parse_statistics(s)) o.statistics.push_back(x);
        o.quantity = parse_field_quantity(quantity);
        o.field = parse_field_mode(field);
        o.kind = stats::parse_response_kind(response_kind);
        o.device = field::parse_device(device);
        o.grid_spacing = grid_spacing;
        o.field_summary = field_summary;
        o.no_response_value = no_response_value, o.artificial_zeros = artificial_zeros;
        o.artificial_radius = artificial_radius;
        o.head_model = field::make_head_model(field::parse_head_model(head_model), sphere_centre, sphere_radius,
                                              scalp ? &*scalp : nullptr);
        o.permutations = permutations, o.bootstrap = bootstrap, o.seed = seed;
        o.confidence = confidence, o.metric_fraction = metric_fraction;
        py::gil_scoped_release release;
        return run_map(cortex, rec, coil, o);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("poses"), py::arg("responses"), py::arg("coil"),
      py::arg("stat") = stats::statistic_name(d.statistics[0]), py::arg("quantity") = field_quantity_name(d.quantity),
      py::arg("field") = field_mode_name(d.field), py::arg("response_kind") = stats::response_kind_name(d.kind),
      py::arg("device") = field::device_name(d.device), py::arg("muscles") = py::none(), py::arg("didt") = py::none(),
      py::arg("normals") = py::none(), py::arg("grid_spacing") = d.grid_spacing,
      py::arg("field_summary") = d.field_summary, py::arg("no_response_value") = d.no_response_value,
      py::arg("artificial_zeros") = d.artificial_zeros, py::arg("artificial_radius") = d.artificial_radius,
      py::arg("head_model") = field::head_model_name(d.head_model.kind), py::arg("sphere_centre") = py::none(),
      py::arg("sphere_radius") = py::none(), py::arg("scalp") = py::none(),
      py::arg("permutations") = d.permutations, py::arg("bootstrap") = d.bootstrap, py::arg("seed") = d.seed,
      py::arg("confidence") = d.confidence, py::arg("metric_fraction") = d.metric_fraction,
      "Maps of every muscle (response column) and statistic (a name, 'all' or a list) over the cortex (vertices "
      "(N, 3) mm, faces (F, 3)) from coil poses (n, 4, 4) ^M T_C and responses (n,) or (n, m); same names and "
      "defaults as `corticomap map`; head_model 'sphere' (field 'exact') with sphere_centre + sphere_radius or scalp "
      "vertices as in corticomap.efield. Returns a MapResult.");
  mp.def(
      "field_matrix",
      [](const PointMatrix& vertices, const PointMatrix& normals, const std::vector<Pose>& poses,
         const coil::Coil& coil, const Floats& didt, const std::string& quantity, const std::string& field,
         double grid_spacing) {
        if (normals.rows() != vertices.rows()) throw py::value_error("normals must match vertices");
        const std::vector<double> d1(poses.size(), field::FieldRequest{}.didt);  // 1 A/us
        FieldMatrixInput in{&coil, nullptr, poses, didt.value_or(d1), parse_field_quantity(quantity), {}};
        if (in.didt.size() != in.poses.size()) throw py::value_error("didt needs one value per pose");
        const bool grid = parse_field_mode(field) == FieldMode::Grid;
        py::gil_scoped_release release;
        std::unique_ptr<field::SampledGrid> g;
        if (grid)
          g = std::make_unique<field::SampledGrid>(field::sample_coil_grid(
              coil, mapping_grid_spec(vertices, in.poses, grid_spacing), field::Quantity::E, field::Device::Cpu));
        in.grid = g.get();
        Eigen::MatrixXd X(vertices.rows(), Eigen::Index(poses.size()));  // column-major = pulse-major
        field_matrix_cpu(in, vertices, normals, X.data());
        return X;
      },
      py::arg("vertices"), py::arg("normals"), py::arg("poses"), py::arg("coil"), py::arg("didt") = py::none(),
      py::arg("quantity") = field_quantity_name(d.quantity), py::arg("field") = field_mode_name(d.field),
      py::arg("grid_spacing") = d.grid_spacing,
      "x_i(p): the (n_vertices, n_pulses) field-quantity matrix of a session (CPU, double); same defaults as map");
  mp.def(
      "benchmark",
      [](const std::string& cortex, const std::string& head, const std::string& coil, bool cpu, bool large_n) {
        bench::MapBenchmarkOptions o;
        o.cortex = cortex, o.head = head, o.coil = coil, o.cpu = cpu, o.large_n = large_n;
        return bench::run_map_benchmark(o);
      },
      py::arg("cortex"), py::arg("head"), py::arg("coil"), py::arg("cpu") = true, py::arg("large_n") = true,
      py::call_guard<py::gil_scoped_release>(), "native mapping throughput (see corticomap bench map)");
  using Muscles = std::vector<std::string>;
  auto records = [](const std::vector<Pose>& poses, const Eigen::MatrixXd& responses, const Muscles& muscles,
                    const Floats& didt) {
    return make_stimulation_records(poses, responses, muscles, didt.value_or(std::vector<double>{}));
  };
  mp.def(
      "check_stimuli",
      [records](const std::vector<Pose>& poses, const Eigen::MatrixXd& responses, const Muscles& muscles,
                const Floats& didt) { records(poses, responses, muscles, didt); },
      py::arg("poses"), py::arg("responses"), py::arg("muscles") = Muscles{}, py::arg("didt") = py::none(),
      "raises ValueError where write_stimuli would (>= 3 pulses, rigid poses, finite)");
  mp.def(
      "write_stimuli",
      [records](const std::string& path, const std::vector<Pose>& poses, const Eigen::MatrixXd& responses,
                const Muscles& muscles, const Floats& didt) {
        write_stimulation_records(path, records(poses, responses, muscles, didt));
      },
      py::arg("path"), py::arg("poses"), py::arg("responses"), py::arg("muscles") = Muscles{},
      py::arg("didt") = py::none(),
      "writes stimulation records CSV (the input of `corticomap map`): poses (n, 4, 4), responses (n,) or (n, m)");
  mp.def("read_stimuli", [](const std::string& path) { return read_stimulation_records(path); }, py::arg("path"),
         "stimulation records CSV -> StimulationRecords (poses (n,4,4), didt (n,), muscles, responses (n,m))");
  const MappingSimulation sd;
  mp.def(
      "simulate",
      [](const PointMatrix& cv, const MeshFaces& cf, const PointMatrix& sv, const MeshFaces& sf, const coil::Coil& coil,
         int hotspot_vertex, int n, std::uint64_t seed, double noise, double spread, double yaw_jitter,
         const std::string& muscle, double didt) {
        MappingSimulation s;
        s.hotspot_vertex = hotspot_vertex, s.n_pulses = n, s.seed = seed, s.noise = noise, s.spread = spread;
        s.yaw_jitter = yaw_jitter, s.muscle = muscle, s.didt = didt;
        const TriangleMesh cortex = cortex_mesh(cv, cf, std::nullopt), scalp = cortex_mesh(sv, sf, std::nullopt);
        py::gil_scoped_release release;
        return simulate_mapping(cortex, scalp, coil, s);
      },
      py::arg("cortex_vertices"), py::arg("cortex_faces"), py::arg("scalp_vertices"), py::arg("scalp_faces"),
      py::arg("coil"), py::arg("hotspot_vertex"), py::arg("n") = sd.n_pulses, py::arg("seed") = sd.seed,
      py::arg("noise") = sd.noise, py::arg("spread") = sd.spread, py::arg("yaw_jitter") = sd.yaw_jitter,
      py::arg("muscle") = sd.muscle, py::arg("didt") = sd.didt,
      "a synthetic mapping session (see corticomap simulate mapping) as StimulationRecords");
}

}  // namespace cm::py_bindings
