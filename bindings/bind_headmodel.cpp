// corticomap.headmodel: the virtual head outline ([Matthaeus2008] §3.3.2; lib/headmodel) from a NIfTI MRI
// or from digitised points. Meshes out as (vertices (N, 3) float64 mm, faces (F, 3) int32,
// normals (N, 3) outward unit vectors).
#include "convert.h"
#include "headmodel/head_from_mri.h"
#include "headmodel/head_from_points.h"
#include "headmodel/otsu_threshold.h"
#include "headmodel/surface_cleanup.h"

namespace cm::py_bindings {
namespace {
using namespace cm::headmodel;
using MeshTuple = std::tuple<PointMatrix, MeshFaces, PointMatrix>;
MeshTuple mesh_tuple(const TriangleMesh& m) { return {m.vertices, m.faces, m.normals}; }
}  // namespace

void bind_headmodel(py::module_& m) {
  auto hm = m.def_submodule("headmodel", "virtual head surface from an MRI or from digitised scalp points");
  py::class_<MriHead>(hm, "MriHead", "a head surface from an MRI (scanner mm)")
      .def_property_readonly(
          "vertices", [](const MriHead& h) { return h.mesh.vertices; }, "(N, 3) mm")
      .def_property_readonly(
          "faces", [](const MriHead& h) { return h.mesh.faces; }, "(F, 3)")
      .def_property_readonly(
          "normals", [](const MriHead& h) { return h.mesh.normals; }, "(N, 3) outward unit")
      .def_readonly("threshold", &MriHead::threshold, "the intensity threshold used")
      .def_readonly("regions", &MriHead::regions, "connected surfaces before keeping the largest")
      .def_readonly("frame", &MriHead::frame, "'sform', 'qform' or 'voxel'");
  CM_MEMBERS(result_class<EdgeCounts>(hm, "EdgeCounts", "boundary and non-manifold edge counts (0, 0: watertight)"),
             def_readonly, EdgeCounts, boundary, non_manifold, total);
  Options<MriHeadOptions>(hm, "MriHeadOptions", "threshold (None: Otsu), median kernel, smooth iterations, decimate")
      .rw("threshold", &MriHeadOptions::threshold, "median", &MriHeadOptions::median_kernel, "smooth",
          &MriHeadOptions::smooth_iterations, "decimate", &MriHeadOptions::decimate);
  hm.def(
      "from_mri",
      [](const std::string& path, const py::kwargs& kw) {
        const auto o = options<MriHeadOptions>(kw);
        py::gil_scoped_release release;
        return head_from_mri(path, o);
      },
      py::arg("path"),
      options_doc<MriHeadOptions>(
          "NIfTI -> median -> threshold (Otsu when None) -> flying edges -> largest surface -> smoothing/decimation.")
          .c_str());
  Options<PointsHeadOptions>(hm, "PointsHeadOptions",
                             "method (advancing-front, scale-space, poisson), smooth iterations, neighbours, max_edge")
      .choice("method", &PointsHeadOptions::method, parse_reconstruction, reconstruction_name)
      .rw("smooth", &PointsHeadOptions::smooth_iterations, "neighbours", &PointsHeadOptions::neighbours, "max_edge",
          &PointsHeadOptions::max_edge);
  hm.def(
      "from_points",
      [](const PointMatrix& points, const py::kwargs& kw) {
        const auto o = options<PointsHeadOptions>(kw);
        py::gil_scoped_release release;
        return mesh_tuple(head_from_points(points, o));
      },
      py::arg("points"),
      options_doc<PointsHeadOptions>("CGAL reconstruction + smoothing: (vertices, faces, normals).").c_str());
  hm.def("otsu_threshold", &otsu_threshold, py::arg("values"), py::arg("bins") = 256,
         "Otsu's threshold over a histogram with `bins` bins.");
  hm.def(
      "smooth",
      [](const PointMatrix& v, const MeshFaces& f, int iterations, double pass_band) {
        return mesh_tuple(smooth_surface(mesh_from_numpy(v, f), iterations, pass_band));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("iterations") = 10, py::arg("pass_band") = 0.1,
      "Windowed-sinc smoothing: (vertices, faces, normals).");
  hm.def(
      "count_edges", [](const PointMatrix& v, const MeshFaces& f) { return count_edges(mesh_from_numpy(v, f)); },
      py::arg("vertices"), py::arg("faces"), "Boundary and non-manifold edge counts (0, 0: watertight).");
}

}  // namespace cm::py_bindings
