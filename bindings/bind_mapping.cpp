// corticomap.mapping: motor-cortex maps ([Matthaeus2008] ch. 4), field matrices, stimulation records and
// simulated sessions. Poses (n, 4, 4) ^M T_C, responses (n,) or (n, m), mm, A/s.
#include "bench/map_benchmark.h"
#include "convert.h"
#include "field/field_request.h"
#include "field/head_model.h"
#include "field/head_model_args.h"
#include "mapping/map_options.h"
#include "mapping/map_outputs.h"
#include "mapping/session_field_matrix.h"
#include "mapping/simulate_mapping.h"
#include "mapping/stimulation_records.h"

namespace cm::py_bindings {
namespace {
using namespace cm::mapping;
using Muscles = std::vector<std::string>;
using Stack = std::vector<Pose>;
}  // namespace

StimulationRecords stimulation_records(const Stack& poses, const Eigen::MatrixXd& responses,
                                       const std::optional<Muscles>& muscles, const Floats& didt) {
  return make_stimulation_records(poses, responses, muscles.value_or(Muscles{}), didt.value_or(std::vector<double>{}));
}

void bind_mapping(py::module_& m) {
  auto mp = m.def_submodule("mapping", "motor-cortex maps ([Matthaeus2008] ch. 4)");
  bind_results<StimulationRecords, Hotspot, ArtificialZeros, MapResult>(mp);

  using MO = MapOptions;
  def_options<MO, field::HeadModelArgs>(
      mp, "map",
      [](const PointMatrix& vertices, const MeshFaces& faces, const std::vector<Pose>& poses,
         const Eigen::MatrixXd& responses, const coil::Coil& coil, const std::optional<Muscles>& muscles,
         const Floats& didt, const std::optional<PointMatrix>& normals, MO o, const field::HeadModelArgs& h) {
        o.head_model = h.model();
        return run_map(mesh_from_numpy(vertices, faces, "vertices/faces", normals),
                       stimulation_records(poses, responses, muscles, didt), coil, o);
      },
      "Maps of every muscle (response column) and statistic over the cortex (vertices (N, 3) mm, faces (F, 3)) from "
      "coil poses (n, 4, 4) ^M T_C and responses (n,) or (n, m); same names and defaults as `corticomap map`; head "
      "model options as in corticomap.efield. Returns a MapResult.",
      "vertices"_a, "faces"_a, "poses"_a, "responses"_a, "coil"_a, "muscles"_a = py::none(), "didt"_a = py::none(),
      "normals"_a = py::none());
  mp.def(
      "field_matrix",
      [](const PointMatrix& vertices, const PointMatrix& normals, const Stack& poses, const coil::Coil& coil,
         const Floats& didt, const std::string& quantity, const std::string& field, double grid_spacing,
         const std::string& far_field) {
        MO o;
        o.quantity = parse_field_quantity(quantity);
        o.field = parse_field_mode(field);
        o.grid_spacing = grid_spacing;
        o.far_field = parse_far_field(far_field);
        py::gil_scoped_release release;
        return session_field_matrix(vertices, normals, poses, didt.value_or(std::vector<double>{}), coil, o);
      },
      "vertices"_a, "normals"_a, "poses"_a, "coil"_a, "didt"_a = py::none(),
      "quantity"_a = field_quantity_name(MO{}.quantity), "field"_a = field_mode_name(MO{}.field),
      "grid_spacing"_a = MO{}.grid_spacing, "far_field"_a = far_field_name(MO{}.far_field),
      "x_i(p): the (n_vertices, n_pulses) field-quantity matrix of a session (CPU, double); same defaults as map");
  using MB = bench::MapBenchmarkOptions;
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
  def_options<MS>(
      mp, "simulate",
      [](const PointMatrix& cv, const MeshFaces& cf, const PointMatrix& sv, const MeshFaces& sf, const coil::Coil& coil,
         int hotspot_vertex, MS s) {
        s.hotspot_vertex = hotspot_vertex;
        return simulate_mapping(mesh_from_numpy(cv, cf, "vertices/faces"), mesh_from_numpy(sv, sf, "vertices/faces"),
                                coil, s);
      },
      "a synthetic mapping session (see corticomap simulate mapping) as StimulationRecords", "cortex_vertices"_a,
      "cortex_faces"_a, "scalp_vertices"_a, "scalp_faces"_a, "coil"_a, "hotspot_vertex"_a);
}

}  // namespace cm::py_bindings
