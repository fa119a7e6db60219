#include "field/coil_field.h"
#include "field/internal/device_field.h"

namespace cm::field {

PointMatrix coil_field_opencl(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                              const FieldRequest& request) {
  const size_t n = static_cast<size_t>(points.rows());
  if (n == 0) return PointMatrix(0, 3);
  struct CoilFieldArgs {
    DeviceCoil coil;
    PointFieldArgs points;
    auto fields() const { return std::tie(coil, points); }
  } args{upload_coil(coil), point_field_args(points, coil_to_world, quantity_scale(request))};
  const size_t lanes = 16;  // CM_LANES in kernels/coil_field.cl: points per work-item
  if (request.head_model.kind == HeadModelKind::Sphere) {
    const std::vector<double> c =
        sphere_centres_in_coil(pose_spheres(request.head_model, {coil_to_world}), {coil_to_world});
    struct SphereFieldArgs {
      DeviceCoil coil;
      cl_float4 centre;
      PointFieldArgs points;
      auto fields() const { return std::tie(coil, centre, points); }
    } sargs{args.coil, cl_float4{{float(c[0]), float(c[1]), float(c[2]), 0.f}}, args.points};
    opencl::run("coil_field.cl", "coil_field_E_sphere", sargs, (n + lanes - 1) / lanes);
    return opencl::read_points(args.points.out, n);
  }
  opencl::run("coil_field.cl", request.quantity == Quantity::B ? "coil_field_B" : "coil_field_A", args,
              (n + lanes - 1) / lanes);
  return opencl::read_points(args.points.out, n);
}

}  // namespace cm::field
