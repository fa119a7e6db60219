// corticomap.registration: head-to-image registration ([Matthaeus2008] §3.3.3; lib/registration). Points
// (N, 3) float64 mm, surfaces as (vertices (N, 3) float64, faces (F, 3) int32), transforms 4x4
// ^I T_H (image <- head marker).
#include "convert.h"
#include "core/validate.h"
#include "registration/icp_registration.h"
#include "registration/simulate_digitization.h"

namespace cm::py_bindings {
namespace {
using namespace cm::registration;

}  // namespace

void bind_registration(py::module_& m) {
  auto reg =
      m.def_submodule("registration", "head-to-image registration: Horn landmarks, ICP, 3 x RMS outlier deletion");
  bind_results<LandmarkTransform, IcpResult, HeadRegistration, NamedPointPairs, Digitization>(reg);

  reg.def(
      "horn",
      [](const PointMatrix& P, const PointMatrix& Q) {
        require_finite(P, "P"), require_finite(Q, "Q");
        return horn_points(P, Q);
      },
      "P"_a, "Q"_a, "Horn's closed form: rigid 4x4 T minimising sum |Q_i - T P_i|^2; (N, 3) arrays, mm.");
  using Names = std::vector<std::string>;
  reg.def(
      "landmark_transform",
      [](const PointMatrix& head, const PointMatrix& image, const Names& names) {
        return landmark_transform(head, image, names);
      },
      "head"_a, "image"_a, "names"_a = Names{},
      "^I T_H from >= 3 non-collinear landmark pairs and its FRE (mm); names label the residuals in to_dict().");
  reg.def(
      "closest_points",
      [](const PointMatrix& vertices, const MeshFaces& faces, const PointMatrix& queries) {
        const TriangleMesh s = mesh_from_numpy(vertices, faces);
        std::pair<PointMatrix, Eigen::VectorXd> out;
        py::gil_scoped_release release;
        SurfaceClosestPoint(s).closest(queries, out.first, out.second);
        return out;
      },
      "vertices"_a, "faces"_a, "queries"_a, "Exact closest points on the triangles and their distances (mm).");
  def_options<IcpOptions>(
      reg, "icp",
      [](const PointMatrix& vertices, const MeshFaces& faces, const PointMatrix& points, const Pose& start,
         const IcpOptions& o) { return icp(SurfaceClosestPoint(mesh_from_numpy(vertices, faces)), points, start, o); },
      "Point-to-point ICP (Besl-McKay accelerated) from `start`, 3 x RMS outlier deletion until none is left.",
      "vertices"_a, "faces"_a, "points"_a, "start"_a);
  def_options<IcpOptions>(
      reg, "register",
      [](const PointMatrix& vertices, const MeshFaces& faces, const PointMatrix& points,
         const PointMatrix& head_landmarks, const PointMatrix& image_landmarks, const Names& names,
         const IcpOptions& o) {
        return register_head(SurfaceClosestPoint(mesh_from_numpy(vertices, faces)), points, head_landmarks,
                             image_landmarks, o, names);
      },
      "[Matthaeus2008] §3.3.3: landmark transform (Horn) then ICP with outlier deletion (CLI `register`).",
      "vertices"_a, "faces"_a, "points"_a, "head_landmarks"_a, "image_landmarks"_a, "landmark_names"_a = Names{});
  reg.def(
      "target_errors",
      [](const Pose& T, const PointMatrix& head, const PointMatrix& image) { return target_errors(T, head, image); },
      "T"_a, "head"_a, "image"_a, "|T head_i - image_i| (mm).");
  reg.def("read_fiducials", &read_fiducials, "path"_a,
          "meshes/fsaverage_fiducials.json: {name: (3,) mm} with nasion, lpa, rpa and the 10-20 positions.");
  def_options<DigitizationOptions>(
      reg, "simulate_digitization",
      [](const PointMatrix& vertices, const MeshFaces& faces, const Fiducials& fiducials,
         const DigitizationOptions& o) {
        return simulate_digitization(mesh_from_numpy(vertices, faces), fiducials, o);
      },
      "Synthetic digitisation (hat + face points, noisy landmarks, random head pose).", "vertices"_a, "faces"_a,
      "fiducials"_a);
}

}  // namespace cm::py_bindings
