// corticomap.mapping: motor-cortex maps ([Matthaeus2008] ch. 4), field matrices, stimulation records and
// simulated sessions. Poses (n, 4, 4) ^M T_C, responses (n,) or (n, m), mm, A/s.
#include <variant>

#include "bench/map_benchmark.h"
#include "convert.h"
#include "field/field_request.h"
#include "field/head_model.h"
#include "mapping/map_outputs.h"
#include "mapping/simulate_mapping.h"
#include "mapping/stimulation_records.h"

namespace cm::py_bindings {
namespace {
using namespace cm::mapping;
using Stats = std::variant<std::string, std::vector<std::string>>;
using Floats = std::optional<std::vector<double>>;

TriangleMesh cortex_mesh(const PointMatrix& vertices, const MeshFaces& faces,
                         const std::optional<PointMatrix>& normals) {
  TriangleMesh m = mesh_from_numpy(vertices, faces, "vertices/faces");
  if (normals && normals->rows() != m.vertices.rows()) throw py::value_error("normals must match vertices");
  if (normals) m.normals = *normals;
  return m;
}

// {layer name: member} of the layers whose member is not empty.
template <class T>
auto per_layer(std::vector<T> MapLayer::*member) {
  return [member](const MapResult& r) {
    std::map<std::string, std::vector<T>> out;
    for (const auto& l : r.map.layers)
      if (!(l.*member).empty()) out[layer_name(l)] = l.*member;
    return out;
  };
}

}  // namespace

void bind_mapping(py::module_& m) {
  auto mp = m.def_submodule("mapping", "motor-cortex maps ([Matthaeus2008] ch. 4)");
  using SR = StimulationRecords;
  CM_MEMBERS(
      py::class_<SR>(mp, "StimulationRecords",
                     "a mapping session: poses (n, 4, 4) ^M T_C (coil -> mesh, mm), didt (n,) A/s, muscles, "
                     "responses (n, m) one column per muscle, lines (file line of each pulse, 0: not from a file)"),
      def_readonly, SR, poses, didt, muscles, responses, lines);
  CM_MEMBERS(
      result_class<Hotspot>(mp, "Hotspot",
                            "the best vertex of one map (muscle, stat): vertex, position_mm, value and n_max_regions, "
                            "the connected regions within 5 % of it ([Matthaeus2008] §4.5.3)"),
      def_readonly, Hotspot, muscle, stat, vertex, position_mm, value, n_max_regions);
  using AZ = ArtificialZeros;
  CM_MEMBERS(
      py::class_<AZ>(mp, "ArtificialZeros",
                     "[Matthaeus2008] §4.5.3.1-2: the sites added far from the stimulated region: poses (n, 4, 4) "
                     "^M T_C, their response value, radius_mm (the ring's geodesic distance), sphere_centre and "
                     "sphere_radius (mm)"),
      def_readonly, AZ, poses, value, radius_mm, sphere_centre, sphere_radius);
  result_class<MapResult>(mp, "MapResult", "a mapping run; to_dict() is the CLI's summary JSON")
      .def_property_readonly(
          "maps",
          [](const MapResult& r) {
            std::map<std::string, Eigen::VectorXd> maps;
            for (const auto& l : r.map.layers)
              for (const auto& [name, v] : layer_arrays(l))
                maps[name] = Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
            return maps;
          },
          "{'<muscle>_<stat>': (n_vertices,) array}, with '<muscle>_<stat>_<parameter>' (r2-*), '_pfwe' "
          "(permutations), '_region95' (bootstrap mask); metrics, permutations, bootstrap in to_dict()['maps']")
      .def_readonly("hotspots", &MapResult::hotspots, "one Hotspot per map")
      .def_property_readonly(
          "null_maxima", per_layer(&MapLayer::null_maxima),
          "with permutations: {'<muscle>_<stat>': the map maximum under each permutation (sorted ascending)}")
      .def_property_readonly(
          "bootstrap_hotspots", per_layer(&MapLayer::bootstrap_hotspots),
          "with bootstrap: {'<muscle>_<stat>': the hotspot vertex of each resampled map, in resample order}")
      .def_property_readonly("timing_s", [](const MapResult& r) { return r.map.timing_s; })
      .def_property_readonly("warnings", [](const MapResult& r) { return r.map.warnings; })
      .def_property_readonly("device", [](const MapResult& r) { return r.map.device; })
      .def_property_readonly(
          "field_mean", [](const MapResult& r) { return r.map.field_mean; }, "with field_summary")
      .def_property_readonly(
          "field_max", [](const MapResult& r) { return r.map.field_max; }, "with field_summary")
      .def_property_readonly("artificial_zeros", [](const MapResult& r) { return r.map.artificial; })
      .def_readonly("n_vertices", &MapResult::n_vertices)
      .def_readonly("n_pulses", &MapResult::n_pulses);

  using MO = MapOptions;
  CM_MEMBERS(
      Options<MO>(
          mp, "MapOptions",
          "map's options, named and defaulted as `corticomap map`'s: stat (a name, 'all' or a list), "
          "quantity, field, far_field (multipole|direct), response_kind, device, grid_spacing (mm), field_summary, "
          "no_response_value, artificial_zeros and artificial_radius (mm), permutations, bootstrap, "
          "seed, confidence, metric_fraction, permutation_slice / bootstrap_slice (begin, end: one "
          "shard of the seeded resamples, end -1: to the last; corticomap.study_map joins them)")
          .prop(
              "stat", [](const MO& o) { return column(o.statistics, stats::statistic_name); },
              [](MO& o, const Stats& stat) {
                o.statistics.clear();
                for (const auto& s : std::holds_alternative<std::string>(stat)
                                         ? std::vector<std::string>{std::get<std::string>(stat)}
                                         : std::get<1>(stat))
                  for (auto x : parse_statistics(s)) o.statistics.push_back(x);
              })
          .choice("quantity", &MO::quantity, parse_field_quantity, field_quantity_name)
          .choice("field", &MO::field, parse_field_mode, field_mode_name)
          .choice("far_field", &MO::far_field, parse_far_field, far_field_name)
          .choice("response_kind", &MO::kind, stats::parse_response_kind, stats::response_kind_name)
          .choice("device", &MO::device, field::parse_device, field::device_name),
      rw, MO, grid_spacing, field_summary, no_response_value, artificial_zeros, artificial_radius, permutations,
      bootstrap, seed, confidence, metric_fraction, permutation_slice, bootstrap_slice);
  mp.def(
      "map",
      [](const PointMatrix& vertices, const MeshFaces& faces, const std::vector<Pose>& poses,
         const Eigen::MatrixXd& responses, const coil::Coil& coil,
         const std::optional<std::vector<std::string>>& muscles, const Floats& didt,
         const std::optional<PointMatrix>& normals, const py::kwargs& kw) {
        const TriangleMesh cortex = cortex_mesh(vertices, faces, normals);
        const StimulationRecords rec = make_stimulation_records(
            poses, responses, muscles.value_or(std::vector<std::string>{}), didt.value_or(std::vector<double>{}));
        MO o;
        HeadModelArgs h;
        set_options(kw, o, h);
        o.head_model = h.model();
        py::gil_scoped_release release;
        return run_map(cortex, rec, coil, o);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("poses"), py::arg("responses"), py::arg("coil"),
      py::arg("muscles") = py::none(), py::arg("didt") = py::none(), py::arg("normals") = py::none(),
      options_doc<MO, HeadModelArgs>(
          "Maps of every muscle (response column) and statistic over the cortex (vertices (N, 3) mm, faces (F, 3)) "
          "from coil poses (n, 4, 4) ^M T_C and responses (n,) or (n, m); same names and defaults as `corticomap "
          "map`; head model options as in corticomap.efield. Returns a MapResult.")
          .c_str());
  mp.def(
      "field_matrix",
      [](const PointMatrix& vertices, const PointMatrix& normals, const std::vector<Pose>& poses,
         const coil::Coil& coil, const Floats& didt, const std::string& quantity, const std::string& field,
         double grid_spacing, const std::string& far_field) {
        if (normals.rows() != vertices.rows()) throw py::value_error("normals must match vertices");
        const std::vector<double> d1(poses.size(), field::FieldRequest{}.didt);  // 1 A/us
        FieldMatrixInput in{
            &coil, nullptr, poses, didt.value_or(d1), parse_field_quantity(quantity), {}, parse_far_field(far_field)};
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
      py::arg("quantity") = field_quantity_name(MO{}.quantity), py::arg("field") = field_mode_name(MO{}.field),
      py::arg("grid_spacing") = MO{}.grid_spacing, py::arg("far_field") = far_field_name(MO{}.far_field),
      "x_i(p): the (n_vertices, n_pulses) field-quantity matrix of a session (CPU, double); same defaults as map");
  CM_MEMBERS(Options<bench::MapBenchmarkOptions>(mp, "MapBenchmarkOptions", "what bench map times"), rw,
             bench::MapBenchmarkOptions, cpu, large_n, uncertainty);
  mp.def(
      "benchmark",
      [](const std::string& cortex, const std::string& head, const std::string& coil, const py::kwargs& kw) {
        auto o = options<bench::MapBenchmarkOptions>(kw);
        o.cortex = cortex, o.head = head, o.coil = coil;
        py::gil_scoped_release release;
        return bench::run_map_benchmark(o);
      },
      py::arg("cortex"), py::arg("head"), py::arg("coil"),
      options_doc<bench::MapBenchmarkOptions>("native mapping throughput (see corticomap bench map)").c_str());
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
                const Muscles& muscles,
                const Floats& didt) { write_stimulation_records(path, records(poses, responses, muscles, didt)); },
      py::arg("path"), py::arg("poses"), py::arg("responses"), py::arg("muscles") = Muscles{},
      py::arg("didt") = py::none(),
      "writes stimulation records CSV (the input of `corticomap map`): poses (n, 4, 4), responses (n,) or (n, m)");
  mp.def(
      "read_stimuli", [](const std::string& path) { return read_stimulation_records(path); }, py::arg("path"),
      "stimulation records CSV -> StimulationRecords (poses (n,4,4), didt (n,), muscles, responses (n,m))");
  using MS = MappingSimulation;
  CM_MEMBERS(Options<MS>(mp, "MappingSimulation",
                         "a synthetic session: n pulses, seed, noise, spread (mm), yaw_jitter and handle_angle (deg), "
                         "mep_max, muscle, didt (A/s), quantity")
                 .rw("n", &MS::n_pulses)
                 .choice("quantity", &MS::quantity, parse_field_quantity, field_quantity_name),
             rw, MS, seed, noise, spread, yaw_jitter, handle_angle, mep_max, muscle, didt);
  mp.def(
      "simulate",
      [](const PointMatrix& cv, const MeshFaces& cf, const PointMatrix& sv, const MeshFaces& sf, const coil::Coil& coil,
         int hotspot_vertex, const py::kwargs& kw) {
        MS s = options<MS>(kw);
        s.hotspot_vertex = hotspot_vertex;
        const TriangleMesh cortex = cortex_mesh(cv, cf, std::nullopt), scalp = cortex_mesh(sv, sf, std::nullopt);
        py::gil_scoped_release release;
        return simulate_mapping(cortex, scalp, coil, s);
      },
      py::arg("cortex_vertices"), py::arg("cortex_faces"), py::arg("scalp_vertices"), py::arg("scalp_faces"),
      py::arg("coil"), py::arg("hotspot_vertex"),
      options_doc<MS>("a synthetic mapping session (see corticomap simulate mapping) as StimulationRecords").c_str());
}

}  // namespace cm::py_bindings
