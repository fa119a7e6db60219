#include "field/sampled_grid.h"

#include <cmath>
#include <stdexcept>

#include "coil_field_sum.h"
#include "core/input_error.h"
#include "field/coil_field.h"
#include "field/internal/device_field.h"
#include "field/internal/packed_coil.h"
#include "grid_sample.h"

namespace cm::field {

cm_grid kernel_grid(const SampledGrid& g) {
  cm_grid k;
  k.ox = g.origin.x();
  k.oy = g.origin.y();
  k.oz = g.origin.z();
  k.h = g.spacing;
  k.nx = g.nx;
  k.ny = g.ny;
  k.nz = g.nz;
  return k;
}

Quantity tabulated_quantity(Quantity requested) { return requested == Quantity::B ? Quantity::B : Quantity::A; }

SampledGrid sample_coil_grid(const coil::Coil& coil, const GridSpec& spec, Quantity quantity, Device device) {
  if (!(spec.spacing > 0)) throw std::invalid_argument("grid spacing must be positive");
  SampledGrid g;
  g.spacing = spec.spacing;
  g.origin = spec.min;
  g.tabulated = tabulated_quantity(quantity);
  auto count = [&](int k) {
    return static_cast<int>(std::ceil((spec.max[k] - spec.min[k]) / spec.spacing - 1e-9)) + 1;
  };
  g.nx = count(0);
  g.ny = count(1);
  g.nz = count(2);
  const long n = static_cast<long>(g.nx) * g.ny * g.nz;
  PointMatrix nodes(n, 3);
  for (int iz = 0; iz < g.nz; ++iz)
    for (int iy = 0; iy < g.ny; ++iy)
      for (int ix = 0; ix < g.nx; ++ix) {
        long i = ix + static_cast<long>(g.nx) * (iy + static_cast<long>(g.ny) * iz);
        nodes.row(i) = g.origin + g.spacing * Eigen::Vector3d(ix, iy, iz);
      }
  FieldRequest per_ampere;
  per_ampere.quantity = g.tabulated;
  per_ampere.current = 1.0;
  per_ampere.device = device;
  PointMatrix v = coil_field(coil, nodes, Eigen::Matrix4d::Identity(), per_ampere);
  g.values.assign(CM_GRID_NODE_STRIDE * n, 0.0f);
  for (long i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) g.values[CM_GRID_NODE_STRIDE * i + k] = static_cast<float>(v(i, k));
  // Tabulated for OpenCL: the table goes to the device now, once, not on its first lookup.
  if (resolve_device(device) == Device::OpenCL) device_grid(g);
  return g;
}

SampledGrid potential_grid(const coil::SampledPotential& p) {
  return SampledGrid{p.origin, p.spacing, p.nx, p.ny, p.nz, Quantity::A, p.values, nullptr};
}

coil::SampledPotential sample_potential(const coil::Coil& coil, const GridSpec& spec, Device device) {
  SampledGrid g = sample_coil_grid(coil, spec, Quantity::A, device);
  return coil::SampledPotential{g.origin, g.spacing, g.nx, g.ny, g.nz, std::move(g.values)};
}

namespace {

PointMatrix grid_field_cpu(const SampledGrid& grid, const coil::Coil& coil, const PointsRef& points,
                           const Eigen::Matrix4d& coil_to_world, const FieldRequest& request) {
  const PackedCoil<double> pc = pack_coil<double>(coil);
  const std::vector<double> pose = pack_pose<double>(coil_to_world);
  const cm_grid kg = kernel_grid(grid);
  const int quantity = grid.tabulated == Quantity::B ? CM_QUANTITY_B : CM_QUANTITY_A;
  const double scale = quantity_scale(request);
  const long n = static_cast<long>(points.rows());
  PointMatrix out(n, 3);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    cm_vec3 p = cm_world_to_coil(pose.data(), cm_v(points(i, 0), points(i, 1), points(i, 2)));
    cm_vec3 f;
    if (!cm_grid_sample(kg, grid.values.data(), p, &f))
      f = cm_coil_field_at(p, pc.segments.data(), pc.n_segments, pc.rings.data(), pc.n_rings, pc.dipoles.data(),
                           pc.n_dipoles, quantity);
    cm_vec3 w = cm_scale(cm_coil_to_world_vector(pose.data(), f), scale);
    out(i, 0) = w.x;
    out(i, 1) = w.y;
    out(i, 2) = w.z;
  }
  return out;
}

PointMatrix grid_field_opencl(const SampledGrid& grid, const coil::Coil& coil, const PointsRef& points,
                              const Eigen::Matrix4d& coil_to_world, const FieldRequest& request) {
  const size_t n = static_cast<size_t>(points.rows());
  if (n == 0) return PointMatrix(0, 3);
  struct GridFieldArgs {
    DeviceGrid grid;
    PointFieldArgs points;
    auto fields() const { return std::tie(grid, points); }
  } args{device_grid(grid), point_field_args(points, coil_to_world, quantity_scale(request))};
  opencl::run("grid_field.cl", "grid_field", args, n);
  PointMatrix out = opencl::read_points(args.points.out, n);
  // Points outside the grid (NaN) get the exact field.
  std::vector<Eigen::Index> outside;
  for (Eigen::Index i = 0; i < out.rows(); ++i)
    if (std::isnan(out(i, 0))) outside.push_back(i);
  if (!outside.empty()) {
    PointMatrix p(outside.size(), 3);
    for (size_t j = 0; j < outside.size(); ++j) p.row(j) = points.row(outside[j]);
    FieldRequest exact = request;
    exact.quantity = grid.tabulated == Quantity::B ? Quantity::B : request.quantity;
    PointMatrix f = coil_field_opencl(coil, p, coil_to_world, exact);
    for (size_t j = 0; j < outside.size(); ++j) out.row(outside[j]) = f.row(j);
  }
  return out;
}

}  // namespace

PointMatrix grid_field(const SampledGrid& grid, const coil::Coil& coil, const PointsRef& points,
                       const Eigen::Matrix4d& coil_to_world, const FieldRequest& request) {
  if (tabulated_quantity(request.quantity) != grid.tabulated)
    throw std::invalid_argument("grid tabulates a different quantity than requested");
  if (request.head_model.kind == HeadModelKind::Sphere)
    throw InputError(
        "head model sphere needs the exact field (--field exact): the grid tabulates the coil's "
        "field in the coil frame, which does not hold the sphere's surface charges");
  check_field_inputs(coil, points, coil_to_world, request);
  return resolve_device(request.device) == Device::OpenCL
             ? grid_field_opencl(grid, coil, points, coil_to_world, request)
             : grid_field_cpu(grid, coil, points, coil_to_world, request);
}

}  // namespace cm::field
