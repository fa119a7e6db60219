#include <optional>

#include "bindings.h"
#include "field/coil_field.h"
#include "bench/field_benchmark.h"
#include "field/sampled_grid.h"

namespace cm::py_bindings {
namespace {

using PointsMap = Eigen::Map<const cm::PointMatrix>;

cm::PointMatrix evaluate(const coil::Coil& coil, const Points& points, const std::optional<Eigen::Matrix4d>& pose,
                         field::Quantity q, double didt, double current, const std::string& device,
                         const std::string& mode, const field::HeadModel& head_model = {}) {
  size_t n = check_points(points, "points");
  field::FieldRequest r;
  r.quantity = q;
  r.didt = didt;
  r.current = current;
  r.device = field::parse_device(device);
  r.head_model = head_model;
  if (mode != "exact" && mode != "grid") throw py::value_error("field must be 'exact' or 'grid'");
  PointsMap p(points.data(), static_cast<Eigen::Index>(n), 3);
  Eigen::Matrix4d T = pose.value_or(Eigen::Matrix4d::Identity());
  py::gil_scoped_release release;
  if (mode == "grid") {
    field::SampledGrid g = field::sample_coil_grid(coil, field::GridSpec{}, q, r.device);
    return field::grid_field(g, coil, p, T, r);
  }
  return field::coil_field(coil, p, T, r);
}

}  // namespace

void bind_field(py::module_& m) {
  auto f = m.def_submodule("field", "coil fields: E = -dI/dt A (V/m), B (T), A (T*m)");
  f.def(
      "efield",
      [](const coil::Coil& c, const Points& p, std::optional<Eigen::Matrix4d> pose, double didt,
         const std::string& device, const std::string& field, const std::string& head_model,
         std::optional<Eigen::Vector3d> sphere_centre, std::optional<double> sphere_radius,
         std::optional<cm::PointMatrix> scalp) {
        const field::HeadModel hm = field::make_head_model(field::parse_head_model(head_model), sphere_centre,
                                                           sphere_radius, scalp ? &*scalp : nullptr);
        return evaluate(c, p, pose, field::Quantity::E, didt, 1.0, device, field, hm);
      },
      py::arg("coil"), py::arg("points"), py::arg("pose") = py::none(), py::arg("didt") = 1e6,
      py::arg("device") = "auto", py::arg("field") = "exact",
      py::arg("head_model") = field::head_model_name(field::HeadModel{}.kind), py::arg("sphere_centre") = py::none(),
      py::arg("sphere_radius") = py::none(), py::arg("scalp") = py::none(),
      "E (V/m) at points (N, 3) mm in world coordinates for coil pose ^W T_C (4x4; None = coil frame). "
      "head_model 'sphere': the total E in a homogeneous sphere (sphere_centre (3,) and sphere_radius mm, or "
      "scalp vertices (N, 3) for a local fit under the coil; exact field only; field/head_model.h).");
  f.def(
      "bfield",
      [](const coil::Coil& c, const Points& p, std::optional<Eigen::Matrix4d> pose, double current,
         const std::string& device, const std::string& field) {
        return evaluate(c, p, pose, field::Quantity::B, 1e6, current, device, field);
      },
      py::arg("coil"), py::arg("points"), py::arg("pose") = py::none(), py::arg("current") = 1.0,
      py::arg("device") = "auto", py::arg("field") = "exact", "B (T) at points for the coil current (A).");
  f.def(
      "afield",
      [](const coil::Coil& c, const Points& p, std::optional<Eigen::Matrix4d> pose, double current,
         const std::string& device, const std::string& field) {
        return evaluate(c, p, pose, field::Quantity::A, 1e6, current, device, field);
      },
      py::arg("coil"), py::arg("points"), py::arg("pose") = py::none(), py::arg("current") = 1.0,
      py::arg("device") = "auto", py::arg("field") = "exact", "A (T*m) at points for the coil current (A).");
  f.def(
      "benchmark",
      [](int points, double seconds) {
        bench::FieldBenchmarkOptions o;
        o.points = points;
        o.min_seconds = seconds;
        py::gil_scoped_release release;
        return bench::run_field_benchmark(o);
      },
      py::arg("points") = 100000, py::arg("seconds") = 0.5, "native field throughput figures (see bench field)");
  f.def("opencl_available", [] { return field::resolve_device(field::Device::Auto) == field::Device::OpenCL; });
}

}  // namespace cm::py_bindings
