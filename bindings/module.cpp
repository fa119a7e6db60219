#include "convert.h"
#include "core/data_dir.h"
#include "core/horn_absolute_orientation.h"
#include "core/input_error.h"
#include "core/validate.h"
#include "io/per_vertex_normals.h"

namespace cm::py_bindings {

py::object json_to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

TriangleMesh mesh_from_numpy(const PointMatrix& vertices, const MeshFaces& faces, const char* what,
                             const std::optional<PointMatrix>& normals) {
  TriangleMesh m;
  m.vertices = vertices;
  m.faces = faces;
  validate_mesh(m, what);
  if (normals && normals->rows() != m.vertices.rows()) throw py::value_error("normals must match vertices");
  m.normals = normals ? *normals : io::per_vertex_normals(m.vertices, m.faces);
  return m;
}

Pose horn_points(const PointMatrix& source, const PointMatrix& target) {
  if (source.rows() != target.rows()) throw py::value_error("source and target need the same number of rows");
  require_finite(source, "source"), require_finite(target, "target");
  return horn_absolute_orientation(source.transpose(), target.transpose());
}

void bind_core(py::module_& m) {
  auto core = m.def_submodule("core", "frames and transforms");
  core.def("read_pose_file", &read_pose_file, "path"_a, "tolerance"_a = 1e-3,
           "4x4 pose from a file of 4 rows of 4 numbers (^A T_B, row-major).");
  core.def("rigid_inverse", &rigid_inverse, "T"_a);
  core.def("data_directory", &data_directory,
           "The folder of the shipped data (coils/, robots/): $CORTICOMAP_DATA_DIR, else the installed one.");
  core.def("set_data_directory", &set_data_directory, "path"_a,
           "Data folder used when CORTICOMAP_DATA_DIR is unset (the package sets the installed one).");
}

}  // namespace cm::py_bindings

PYBIND11_MODULE(_corticomap, m) {
  namespace b = cm::py_bindings;
  m.doc() = "corticomap native core (use the corticomap package, not this module)";
  pybind11::register_exception<cm::InputError>(m, "InputError", PyExc_ValueError);
  for (auto bind :
       {b::bind_core, b::bind_io, b::bind_coil, b::bind_field, b::bind_calibration, b::bind_robot, b::bind_planning,
        b::bind_planning_head, b::bind_planning_safety, b::bind_stats, b::bind_mapping, b::bind_map_uncertainty,
        b::bind_next_site, b::bind_registration, b::bind_headmodel, b::bind_navigator})
    bind(m);
}
