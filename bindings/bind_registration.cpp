// corticomap.registration: head-to-image registration ([Matthaeus2008] §3.3.3; lib/registration). Points
// (N, 3) float64 mm, surfaces as (vertices (N, 3) float64, faces (F, 3) int32), transforms 4x4
// ^I T_H (image <- head marker).
#include "convert.h"
#include "core/horn_absolute_orientation.h"
#include "core/validate.h"
#include "registration/icp_registration.h"
#include "registration/simulate_digitization.h"

namespace cm::py_bindings {
namespace {
using namespace cm::registration;

py::array flags(const std::vector<char>& v) { return to_numpy(column(v, [](char c) { return c != 0; })); }

IcpOptions icp_options(bool reject, double factor, double tolerance, int max_iterations) {
  IcpOptions o;
  o.reject_outliers = reject, o.outlier_factor = factor, o.tolerance = tolerance, o.max_iterations = max_iterations;
  return o;
}

const IcpOptions kIcp;
#define CM_ICP_ARGS                                                                                 \
  py::arg("reject_outliers") = kIcp.reject_outliers, py::arg("outlier_factor") = kIcp.outlier_factor, \
      py::arg("tolerance") = kIcp.tolerance, py::arg("max_iterations") = kIcp.max_iterations
}  // namespace

void bind_registration(py::module_& m) {
  auto reg = m.def_submodule("registration", "head-to-image registration: Horn landmarks, ICP, 3 x RMS outlier deletion");
  fields(result_class<LandmarkTransform>(reg, "LandmarkTransform",
                                         "^I T_H from landmark pairs (Horn): T, residuals |image_i - T head_i| per "
                                         "landmark and fre_rms, their RMS (mm), names of the landmarks"),
         "T", &LandmarkTransform::T, "residuals", &LandmarkTransform::residuals, "fre_rms", &LandmarkTransform::fre_rms,
         "names", &LandmarkTransform::names);
  fields(result_class<IcpResult>(reg, "IcpResult",
                                 "point-to-point ICP with 3 x RMS outlier deletion: T = ^I T_H, inlier (N,) bool, "
                                 "distance (N,) of T p to the surface after the last run, iterations (all runs), "
                                 "rounds (runs), outliers (deleted points), rms, mean, max of the kept points (mm)"),
         "T", &IcpResult::T, "distance", &IcpResult::distance, "iterations", &IcpResult::iterations, "rounds",
         &IcpResult::rounds, "outliers", &IcpResult::outliers, "rms", &IcpResult::rms, "mean", &IcpResult::mean, "max",
         &IcpResult::max)
      .def_property_readonly("inlier", [](const IcpResult& r) { return flags(r.inlier); });
  fields(result_class<HeadRegistration>(reg, "HeadRegistration", "CLI `register`: landmark transform, then ICP"),
         "landmarks", &HeadRegistration::landmarks, "icp", &HeadRegistration::icp);
  fields(py::class_<NamedPointPairs>(reg, "NamedPointPairs", "named points: image and head (N, 3) coordinates, mm"),
         "names", &NamedPointPairs::names, "image", &NamedPointPairs::image, "head", &NamedPointPairs::head);
  fields(result_class<Digitization>(reg, "Digitization",
                                    "a simulated digitisation: points (n, 3) head-marker mm, outlier (n,) bool "
                                    "(planted), landmarks (image = fiducial, head = noisy digitised landmark), "
                                    "targets (true positions in both frames), T_head_from_image"),
         "points", &Digitization::points, "landmarks", &Digitization::landmarks, "targets", &Digitization::targets,
         "T_head_from_image", &Digitization::T_head_from_image)
      .def_property_readonly("outlier", [](const Digitization& d) { return flags(d.outlier); });

  reg.def("horn", [](const PointMatrix& P, const PointMatrix& Q) {
        if (P.rows() != Q.rows()) throw py::value_error("P and Q need the same number of points");
        require_finite(P, "P"), require_finite(Q, "Q");
        return horn_absolute_orientation(P.transpose(), Q.transpose());
      },
      py::arg("P"), py::arg("Q"), "Horn's closed form: rigid 4x4 T minimising sum |Q_i - T P_i|^2; (N, 3) arrays, mm.");
  using Names = std::optional<std::vector<std::string>>;
  reg.def(
      "landmark_transform",
      [](const PointMatrix& head, const PointMatrix& image, const Names& names) {
        LandmarkTransform t = landmark_transform(head, image);
        t.names = names.value_or(std::vector<std::string>{});
        return t;
      },
      py::arg("head"), py::arg("image"), py::arg("names") = py::none(),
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
      py::arg("vertices"), py::arg("faces"), py::arg("queries"),
      "Exact closest points on the triangles and their distances (mm).");
  reg.def(
      "icp",
      [](const PointMatrix& vertices, const MeshFaces& faces, const PointMatrix& points, const Pose& start, bool reject,
         double factor, double tolerance, int max_iterations) {
        const TriangleMesh s = mesh_from_numpy(vertices, faces);
        py::gil_scoped_release release;
        return icp(SurfaceClosestPoint(s), points, start, icp_options(reject, factor, tolerance, max_iterations));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("points"), py::arg("start"), CM_ICP_ARGS,
      "Point-to-point ICP (Besl-McKay accelerated) from `start`, 3 x RMS outlier deletion until none is left.");
  reg.def(
      "register",
      [](const PointMatrix& vertices, const MeshFaces& faces, const PointMatrix& points, const PointMatrix& head_landmarks,
         const PointMatrix& image_landmarks, bool reject, double factor, double tolerance, int max_iterations,
         const Names& names) {
        const TriangleMesh s = mesh_from_numpy(vertices, faces);
        py::gil_scoped_release release;
        HeadRegistration r = register_head(SurfaceClosestPoint(s), points, head_landmarks, image_landmarks,
                                           icp_options(reject, factor, tolerance, max_iterations));
        r.landmarks.names = names.value_or(std::vector<std::string>{});
        return r;
      },
      py::arg("vertices"), py::arg("faces"), py::arg("points"), py::arg("head_landmarks"), py::arg("image_landmarks"),
      CM_ICP_ARGS, py::arg("landmark_names") = py::none(), "[Matthaeus2008] §3.3.3: landmark transform (Horn) then ICP with outlier deletion (CLI `register`).");
  reg.def("target_errors", [](const Pose& T, const PointMatrix& head, const PointMatrix& image) {
        require_rigid(T, "T");
        return Eigen::VectorXd(target_errors(T, head, image));
      },
      py::arg("T"), py::arg("head"), py::arg("image"), "|T head_i - image_i| (mm).");
  reg.def("read_fiducials", &read_fiducials, py::arg("path"),
          "meshes/fsaverage_fiducials.json: {name: (3,) mm} with nasion, lpa, rpa and the 10-20 positions.");
  const DigitizationOptions d;
  reg.def(
      "simulate_digitization",
      [](const PointMatrix& vertices, const MeshFaces& faces, const Fiducials& fiducials, int n, double noise,
         double landmark_noise, double max_translation, double max_rotation, double face_fraction,
         double outlier_fraction, unsigned long long seed) {
        DigitizationOptions o;
        o.n = n, o.noise = noise, o.landmark_noise = landmark_noise, o.max_translation = max_translation;
        o.max_rotation = max_rotation, o.face_fraction = face_fraction, o.outlier_fraction = outlier_fraction;
        o.seed = seed;
        return simulate_digitization(mesh_from_numpy(vertices, faces), fiducials, o);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("fiducials"), py::arg("n") = d.n, py::arg("noise") = d.noise,
      py::arg("landmark_noise") = d.landmark_noise, py::arg("max_translation") = d.max_translation,
      py::arg("max_rotation") = d.max_rotation, py::arg("face_fraction") = d.face_fraction,
      py::arg("outlier_fraction") = d.outlier_fraction, py::arg("seed") = d.seed,
      "Synthetic digitisation (hat + face points, noisy landmarks, random head pose); see "
      "lib/registration/simulate_digitization.h.");
}

}  // namespace cm::py_bindings
