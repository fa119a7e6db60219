// corticomap.field: coil fields at points (CPU double or OpenCL float), exact or from a sampled grid.
#include <optional>

#include "bench/field_benchmark.h"
#include "convert.h"
#include "field/field_at_points.h"
#include "field/head_model.h"
#include "field/head_model_args.h"
#include "mapping/field_matrix.h"

namespace cm::py_bindings {
namespace {

// One evaluation (without the GIL): exact elements or the default sampled grid (exact outside it); E also in a head
// model.
PointMatrix evaluate(field::Quantity q, const coil::Coil& coil, const PointMatrix& points,
                     const std::optional<Pose>& pose, double scale, const std::string& device, const std::string& mode,
                     const field::HeadModel& head_model = {}) {
  field::FieldRequest r;
  r.quantity = q;
  (q == field::Quantity::E ? r.didt : r.current) = scale;
  r.device = field::parse_device(device);
  r.head_model = head_model;
  const bool tabulated = mapping::parse_field_mode(mode) == mapping::FieldMode::Grid;
  return field::field_at_points(coil, points, pose.value_or(Pose::Identity()), r, tabulated);
}
auto evaluate(field::Quantity q) {
  return [q](const coil::Coil& coil, const PointMatrix& points, const std::optional<Pose>& pose, double scale,
             const std::string& device,
             const std::string& mode) { return evaluate(q, coil, points, pose, scale, device, mode); };
}

}  // namespace

void bind_field(py::module_& m) {
  auto f = m.def_submodule("field", "coil fields: E = -dI/dt A (V/m), B (T), A (T*m)");
  const field::FieldRequest d;
  const auto nogil = py::call_guard<py::gil_scoped_release>();
#define CM_FIELD_ARGS "coil"_a, "points"_a, "pose"_a = py::none()
#define CM_FIELD_WHERE "device"_a = field::device_name(d.device), "field"_a = "exact"
  using field::HeadModelArgs;
  def_options<HeadModelArgs>(
      f, "efield",
      [](const coil::Coil& c, const PointMatrix& p, const std::optional<Pose>& pose, double didt,
         const std::string& device, const std::string& field,
         const HeadModelArgs& h) { return evaluate(field::Quantity::E, c, p, pose, didt, device, field, h.model()); },
      "E (V/m) at points (N, 3) mm in world coordinates for coil pose ^W T_C (4x4; None = coil frame).", CM_FIELD_ARGS,
      "didt"_a = d.didt, CM_FIELD_WHERE);
  f.def("bfield", evaluate(field::Quantity::B), CM_FIELD_ARGS, "current"_a = d.current, CM_FIELD_WHERE, nogil,
        "B (T) at points for the coil current (A).");
  f.def("afield", evaluate(field::Quantity::A), CM_FIELD_ARGS, "current"_a = d.current, CM_FIELD_WHERE, nogil,
        "A (T*m) at points for the coil current (A).");
  using FB = bench::FieldBenchmarkOptions;
  def_options<FB>(f, "benchmark", &bench::run_field_benchmark, "native field throughput figures (see bench field)");
  f.def("opencl_available", [] { return field::resolve_device(field::Device::Auto) == field::Device::OpenCL; });
}

}  // namespace cm::py_bindings
