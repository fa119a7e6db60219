// corticomap.io: surface meshes in (VTK, STL, PLY, OBJ, GIFTI, FreeSurfer) and maps out (.vtp,
// NIfTI). Vertices (N, 3) float64 mm, faces (F, 3) int32 0-based, normals (N, 3) unit.
#include <variant>

#include "convert.h"
#include "io/nifti_file.h"
#include "io/read_mesh.h"
#include "io/vtp_file.h"

namespace cm::py_bindings {

void bind_io(py::module_& m) {
  auto io = m.def_submodule("io", "surface meshes in, maps out");
  io.def(
      "read_mesh",
      [](const std::string& path, bool apply_gifti_transform) {
        TriangleMesh t = io::read_mesh(path, {apply_gifti_transform});
        return std::make_tuple(t.vertices, t.faces, t.normals);
      },
      "path"_a, "apply_gifti_transform"_a = false, py::call_guard<py::gil_scoped_release>(),
      "(vertices (N,3) mm, faces (F,3) int32, normals (N,3) area-weighted unit) from .vtp .vtk .stl .ply "
      ".obj .gii .gii.gz or a FreeSurfer surface (lh.pial). GIFTI transforms are ignored unless asked.");
  io.def(
      "write_vtp",
      [](const std::string& path, const PointMatrix& vertices, const MeshFaces& faces,
         const std::map<std::string, Eigen::MatrixXd>& arrays) {
        const TriangleMesh t = mesh_from_numpy(vertices, faces, "write_vtp");
        io::PointArrays point_arrays;
        for (const auto& [name, a] : arrays) {
          if (a.rows() != vertices.rows() || !(a.cols() == 1 || a.cols() == 3))
            throw py::value_error("array \"" + name +
                                  "\" must have shape (N,) or (N, 3) with N = " + std::to_string(vertices.rows()));
          const RowMatrix r = a;
          point_arrays[name].assign(r.data(), r.data() + r.size());
        }
        io::write_vtp(path, t, point_arrays);
      },
      "path"_a, "vertices"_a, "faces"_a, "arrays"_a = std::map<std::string, Eigen::MatrixXd>{},
      "Writes a .vtp surface (atomically) with point arrays {name: (N,) or (N,3)} and vertex normals.");
  io.def(
      "read_vtp_arrays",
      [](const std::string& path) {
        long n = 0;
        std::map<std::string, std::variant<std::vector<double>, RowMatrix>> out;
        for (auto& [name, values] : io::read_vtp_arrays(path, &n)) {
          const Eigen::Index rows = n > 0 ? n : Eigen::Index(values.size()), cols = Eigen::Index(values.size()) / rows;
          if (cols == 1)
            out[name] = std::move(values);
          else
            out[name] = RowMatrix(Eigen::Map<const RowMatrix>(values.data(), rows, cols));
        }
        return out;
      },
      "path"_a, "{name: (N,) or (N,k) float64} point arrays of a .vtp file (without the normals).");
  io.def(
      "write_nifti",
      [](const std::string& path, const py::array_t<double, py::array::f_style | py::array::forcecast>& values,
         const std::array<double, 3>& origin, const std::array<double, 3>& spacing) {
        if (values.ndim() != 3) throw py::value_error("values must have shape (nx, ny, nz)");
        const std::array<int, 3> dims = {int(values.shape(0)), int(values.shape(1)), int(values.shape(2))};
        io::write_nifti(path, std::vector<double>(values.data(), values.data() + values.size()), origin, spacing, dims);
      },
      "path"_a, "values"_a, "origin"_a, "spacing"_a,
      "Writes values[i,j,k] at origin + (i,j,k)*spacing mm as NIfTI-1 (.nii/.nii.gz), qform = sform.");
}

}  // namespace cm::py_bindings
