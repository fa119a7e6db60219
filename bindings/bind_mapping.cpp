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
using Muscles = std::vector<std::string>;
using Stack = std::vector<Pose>;

TriangleMesh cortex_mesh(const PointMatrix& vertices, const MeshFaces& faces,
                         const std::optional<PointMatrix>& normals) {
  TriangleMesh m = mesh_from_numpy(vertices, faces, "vertices/faces");
  if (normals && normals->rows() != m.vertices.rows()) throw py::value_error("normals must match vertices");
  if (normals) m.normals = *normals;
  return m;
}

}  // namespace

StimulationRecords stimulation_records(const Stack& poses, const Eigen::MatrixXd& responses,
                                       const std::optional<Muscles>& muscles, const Floats& didt) {
  return make_stimulation_records(poses, responses, muscles.value_or(Muscles{}), didt.value_or(std::vector<double>{}));
}

void bind_mapping(py::module_& m) {
  auto mp = m.def_submodule("mapping", "motor-cortex maps ([Matthaeus2008] ch. 4)");
  bind_results<StimulationRecords, Hotspot, ArtificialZeros, MapResult>(mp);

  using MO = MapOptions;
  CM_MEMBERS(Options<MO>(mp, "MapOptions",
                         "map's options, named and defaulted as `corticomap map`'s: stat (a name, 'all' or a list), "
                         "quantity, field, far_field (multipole|direct), response_kind, device, grid_spacing (mm), "
                         "field_summary, "
                         "no_response_value, artificial_zeros and artificial_radius (mm), permutations, bootstrap, "
                         "seed, confidence, metric_fraction, permutation_slice / bootstrap_slice (begin, end: one "
                         "shard of the seeded resamples, end -1: to the last; corticomap.study_map joins them)")
                 .prop(
                     "stat", [](const MO& o) { return collect(o.statistics, stats::statistic_name); },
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
  def_options<MO, HeadModelArgs>(
      mp, "map",
      [](const PointMatrix& vertices, const MeshFaces& faces, const std::vector<Pose>& poses,
         const Eigen::MatrixXd& responses, const coil::Coil& coil, const std::optional<Muscles>& muscles,
         const Floats& didt, const std::optional<PointMatrix>& normals, MO o, const HeadModelArgs& h) {
        o.head_model = h.model();
        return run_map(cortex_mesh(vertices, faces, normals), stimulation_records(poses, responses, muscles, didt),
                       coil, o);
      },
      "Maps of every muscle (response column) and statistic over the cortex (vertices (N, 3) mm, faces (F, 3)) from "
      "coil poses (n, 4, 4) ^M T_C and responses (n,) or (n, m); same names and defaults as `corticomap map`; head "
      "model options as in corticomap.efield. Returns a MapResult.",
      "vertices"_a, "faces"_a, "poses"_a, "responses"_a, "coil"_a, "muscles"_a = py::none(), "didt"_a = py::none(),
      "normals"_a = py::none());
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
      "vertices"_a, "normals"_a, "poses"_a, "coil"_a, "didt"_a = py::none(),
      "quantity"_a = field_quantity_name(MO{}.quantity), "field"_a = field_mode_name(MO{}.field),
      "grid_spacing"_a = MO{}.grid_spacing, "far_field"_a = far_field_name(MO{}.far_field),
      "x_i(p): the (n_vertices, n_pulses) field-quantity matrix of a session (CPU, double); same defaults as map");
  using MB = bench::MapBenchmarkOptions;
  CM_OPTIONS(mp, bench::MapBenchmarkOptions, "what bench map times", cpu, large_n, uncertainty);
  def_options<MB>(
      mp, "benchmark",
      [](const std::string& cortex, const std::string& head, const std::string& coil, MB o) {
        o.cortex = cortex, o.head = head, o.coil = coil;
        return bench::run_map_benchmark(o);
      },
      "native mapping throughput (see corticomap bench map)", "cortex"_a, "head"_a, "coil"_a);
  const auto muscles = "muscles"_a = Muscles{}, didt = "didt"_a = py::none();
  mp.def(
      "check_stimuli",
      [](const Stack& p, const Eigen::MatrixXd& r, const Muscles& names, const Floats& d) {
        stimulation_records(p, r, names, d);
      },
      "poses"_a, "responses"_a, muscles, didt,
      "raises ValueError where write_stimuli would (>= 3 pulses, rigid poses, finite)");
  mp.def(
      "write_stimuli",
      [](const std::string& path, const Stack& p, const Eigen::MatrixXd& r, const Muscles& names, const Floats& d) {
        write_stimulation_records(path, stimulation_records(p, r, names, d));
      },
      "path"_a, "poses"_a, "responses"_a, muscles, didt,
      "writes stimulation records CSV (the input of `corticomap map`): poses (n, 4, 4), responses (n,) or (n, m)");
  mp.def("read_stimuli", &read_stimulation_records, "path"_a, "tolerance"_a = 1e-3,
         "stimulation records CSV -> StimulationRecords (poses (n,4,4), didt (n,), muscles, responses (n,m))");
  using MS = MappingSimulation;
  CM_MEMBERS(Options<MS>(mp, "MappingSimulation",
                         "a synthetic session: n pulses, seed, noise, spread (mm), yaw_jitter and handle_angle (deg), "
                         "mep_max, muscle, didt (A/s), quantity")
                 .rw("n", &MS::n_pulses)
                 .choice("quantity", &MS::quantity, parse_field_quantity, field_quantity_name),
             rw, MS, seed, noise, spread, yaw_jitter, handle_angle, mep_max, muscle, didt);
  def_options<MS>(
      mp, "simulate",
      [](const PointMatrix& cv, const MeshFaces& cf, const PointMatrix& sv, const MeshFaces& sf, const coil::Coil& coil,
         int hotspot_vertex, MS s) {
        s.hotspot_vertex = hotspot_vertex;
        return simulate_mapping(cortex_mesh(cv, cf, std::nullopt), cortex_mesh(sv, sf, std::nullopt), coil, s);
      },
      "a synthetic mapping session (see corticomap simulate mapping) as StimulationRecords", "cortex_vertices"_a,
      "cortex_faces"_a, "scalp_vertices"_a, "scalp_faces"_a, "coil"_a, "hotspot_vertex"_a);
}

}  // namespace cm::py_bindings
