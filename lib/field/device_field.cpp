#include "field/internal/device_field.h"

#include <memory>

#include "field/internal/packed_coil.h"

namespace cm::field {

struct DeviceGridValues {
  cl::Buffer values;
};

DeviceCoil upload_coil(const coil::Coil& coil) {
  const PackedCoil<float> p = pack_coil<float>(coil);
  DeviceCoil d;
  d.segments = opencl::upload(p.segments);
  d.n_segments = p.n_segments;
  d.rings = opencl::upload(p.rings);
  d.n_rings = p.n_rings;
  d.dipoles = opencl::upload(p.dipoles);
  d.n_dipoles = p.n_dipoles;
  return d;
}

DeviceRingGroups upload_ring_groups(const coil::Coil& coil, bool far_field) {
  const PackedRingGroups<float> p = pack_ring_groups<float>(coil);
  return {opencl::upload(p.rings), opencl::upload(p.groups), p.n_groups, far_field ? 1 : 0};
}

DeviceGrid device_grid(const SampledGrid& grid) {
  if (!grid.device) grid.device = std::make_shared<DeviceGridValues>(DeviceGridValues{opencl::upload(grid.values)});
  DeviceGrid d;
  d.values = grid.device->values;
  d.origin_h = cl_float4{{float(grid.origin.x()), float(grid.origin.y()), float(grid.origin.z()), float(grid.spacing)}};
  d.dims = cl_int4{{grid.nx, grid.ny, grid.nz, 0}};
  return d;
}

PointFieldArgs point_field_args(const PointsRef& points, const Eigen::Matrix4d& coil_to_world, double scale) {
  const size_t n = static_cast<size_t>(points.rows());
  return {opencl::upload(pack_pose<float>(coil_to_world)), opencl::upload_points(points), static_cast<cl_int>(n),
          static_cast<cl_float>(scale), opencl::device_buffer<float>(3 * n, CL_MEM_WRITE_ONLY)};
}

}  // namespace cm::field
