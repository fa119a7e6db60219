#include "bindings.h"

#include <cmath>

#include "core/input_error.h"
#include "core/validate.h"
#include "io/per_vertex_normals.h"

namespace cm::py_bindings {

size_t check_points(const Points& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + " must have shape (N, 3), mm");
  require_finite(a.data(), size_t(a.shape(0)), 3, name);
  return static_cast<size_t>(a.shape(0));
}

MeshFaces faces_from_numpy(const Faces& faces, size_t n_vertices, const char* name) {
  if (faces.ndim() != 2 || faces.shape(1) != 3)
    throw py::value_error(std::string(name) + " must have shape (F, 3), vertex indices");
  const char kind = faces.dtype().kind();
  if (kind == 'f') {
    const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(faces);
    for (py::ssize_t i = 0; i < d.size(); ++i)
      if (!(d.data()[i] == std::floor(d.data()[i])))
        throw py::value_error(std::string(name) + ": face " + std::to_string(i / 3) + " has the non-integer index " +
                              std::to_string(d.data()[i]) + " (expected integer vertex indices)");
  } else if (kind != 'i' && kind != 'u') {
    throw py::value_error(std::string(name) + " must hold integer vertex indices (got dtype " +
                          std::string(py::str(faces.dtype())) + ")");
  }
  // Floats were checked to be whole; out-of-range values (also huge floats) are caught below.
  const auto f = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(faces);
  if (!f) throw py::value_error(std::string(name) + ": cannot read the vertex indices");
  return faces_from_indices(f.data(), size_t(f.shape(0)), n_vertices, name);
}

TriangleMesh mesh_from_numpy(const Points& vertices, const Faces& faces, const char* what) {
  const size_t n = check_points(vertices, "vertices");
  TriangleMesh m;
  m.vertices = Eigen::Map<const PointMatrix>(vertices.data(), Eigen::Index(n), 3);
  m.faces = faces_from_numpy(faces, n);
  validate_mesh(m, what);
  m.normals = io::per_vertex_normals(m.vertices, m.faces);
  return m;
}

py::array_t<double> poses_to_numpy(const std::vector<Eigen::Matrix4d>& poses) {
  py::array_t<double> a({static_cast<py::ssize_t>(poses.size()), py::ssize_t(4), py::ssize_t(4)});
  auto r = a.mutable_unchecked<3>();
  for (size_t i = 0; i < poses.size(); ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r(i, j, k) = poses[i](j, k);
  return a;
}

std::vector<Eigen::Matrix4d> poses_from_numpy(const Points& a) {
  using RowMajor4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
  if (a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4) return {Eigen::Map<const RowMajor4>(a.data())};
  if (a.ndim() != 3 || a.shape(1) != 4 || a.shape(2) != 4)
    throw py::value_error("poses must have shape (n, 4, 4) (or (4, 4) for one)");
  std::vector<Eigen::Matrix4d> out(static_cast<size_t>(a.shape(0)));
  for (size_t i = 0; i < out.size(); ++i) out[i] = Eigen::Map<const RowMajor4>(a.data() + 16 * i);
  return out;
}

}  // namespace cm::py_bindings

PYBIND11_MODULE(_corticomap, m) {
  namespace b = cm::py_bindings;
  m.doc() = "corticomap native core (use the corticomap package, not this module)";
  pybind11::register_exception<cm::InputError>(m, "InputError", PyExc_ValueError);
  b::bind_core(m);
  b::bind_io(m);
  b::bind_coil(m);
  b::bind_field(m);
  b::bind_calibration(m);
  b::bind_robot(m);
  b::bind_planning(m);
  b::bind_planning_head(m);
  b::bind_planning_safety(m);
  b::bind_stats(m);
  b::bind_regression(m);
  b::bind_mapping(m);
  b::bind_registration(m);
  b::bind_headmodel(m);
  b::bind_navigator(m);
}
