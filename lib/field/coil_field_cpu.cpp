#include "coil_field_sum.h"
#include "core/input_error.h"
#include "core/validate.h"
#include "field/coil_field.h"
#include "field/internal/packed_coil.h"
#include "field/sampled_grid.h"
#include "sphere_field.h"

namespace cm::field {

PointMatrix coil_field_cpu(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                           const FieldRequest& request) {
  const PackedCoil<double> pc = pack_coil<double>(coil);
  const std::vector<double> pose = pack_pose<double>(coil_to_world);
  const int quantity = request.quantity == Quantity::B ? CM_QUANTITY_B : CM_QUANTITY_A;
  const double scale = quantity_scale(request);
  const bool sphere = request.head_model.kind == HeadModelKind::Sphere;
  const std::vector<double> c =
      sphere ? sphere_centres_in_coil(pose_spheres(request.head_model, {coil_to_world}), {coil_to_world})
             : std::vector<double>(3);
  const long n = static_cast<long>(points.rows());
  PointMatrix out(n, 3);
#pragma omp parallel for schedule(dynamic, 256)
  for (long i = 0; i < n; ++i) {
    cm_vec3 pc_point = cm_world_to_coil(pose.data(), cm_v(points(i, 0), points(i, 1), points(i, 2)));
    cm_vec3 f = sphere ? cm_coil_sphere_A_at(pc_point, c[0], c[1], c[2], pc.segments.data(), pc.n_segments,
                                             pc.rings.data(), pc.n_rings, pc.dipoles.data(), pc.n_dipoles)
                       : cm_coil_field_at(pc_point, pc.segments.data(), pc.n_segments, pc.rings.data(), pc.n_rings,
                                          pc.dipoles.data(), pc.n_dipoles, quantity);
    cm_vec3 w = cm_scale(cm_coil_to_world_vector(pose.data(), f), scale);
    out(i, 0) = w.x;
    out(i, 1) = w.y;
    out(i, 2) = w.z;
  }
  return out;
}

void check_field_inputs(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                        const FieldRequest& request) {
  coil::validate_coil(coil, coil.name.empty() ? "coil" : "coil '" + coil.name + "'");
  require_finite(points.data(), size_t(points.rows()), 3, "points");
  require_rigid(coil_to_world, "pose");
  validate_request(request);
  check_sphere_geometry(request.head_model, pose_spheres(request.head_model, {coil_to_world}), coil, points,
                        {coil_to_world});
}

PointMatrix coil_field(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                       const FieldRequest& request) {
  check_field_inputs(coil, points, coil_to_world, request);
  if (coil.potential) {  // a sampled coil: its grid, zero outside it
    if (request.quantity == Quantity::B)
      throw InputError("coil '" + coil.name + "' is a sampled A field: B (the curl of A) is not computed from it");
    if (request.head_model.kind == HeadModelKind::Sphere)
      throw InputError("coil '" + coil.name +
                       "' is a sampled A field: the sphere model needs B of current elements; "
                       "use a coil with elements (.json, .ccd, .tcd)");
    return grid_field(potential_grid(*coil.potential), coil, points, coil_to_world, request);
  }
  return resolve_device(request.device) == Device::OpenCL ? coil_field_opencl(coil, points, coil_to_world, request)
                                                          : coil_field_cpu(coil, points, coil_to_world, request);
}

}  // namespace cm::field
