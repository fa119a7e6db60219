#pragma once
// Internal: a coil's packed elements and a sampled grid's values on the OpenCL device, as the
// argument groups every field kernel takes (kernels/coil_field.cl, grid_field.cl, field_matrix*.cl).
#include <tuple>

#include "coil/coil.h"
#include "core/point_matrix.h"
#include "field/sampled_grid.h"
#include "opencl/internal/kernel_args.h"

namespace cm::field {

// (segments, n_segments, rings, n_rings, dipoles, n_dipoles)
struct DeviceCoil {
  cl::Buffer segments;
  cl_int n_segments = 0;
  cl::Buffer rings;
  cl_int n_rings = 0;
  cl::Buffer dipoles;
  cl_int n_dipoles = 0;
  auto fields() const { return std::tie(segments, n_segments, rings, n_rings, dipoles, n_dipoles); }
};

DeviceCoil upload_coil(const coil::Coil& coil);

// (grouped_rings, groups, n_groups, far_field): the coil's rings by coaxial group (packed_coil.h
// pack_ring_groups, kernels/ring_multipole.h) and whether kernels use them (1) or every ring's closed form (0).
struct DeviceRingGroups {
  cl::Buffer rings, groups;
  cl_int n_groups = 0;
  cl_int far_field = 0;
  auto fields() const { return std::tie(rings, groups, n_groups, far_field); }
};

DeviceRingGroups upload_ring_groups(const coil::Coil& coil, bool far_field);

// (grid_values, grid_origin_h, grid_dims): values uploaded once per grid (kept in grid.device).
struct DeviceGrid {
  cl::Buffer values;
  cl_float4 origin_h;  // origin x, y, z and spacing, mm
  cl_int4 dims;        // nx, ny, nz, 0
  auto fields() const { return std::tie(values, origin_h, dims); }
};

DeviceGrid device_grid(const SampledGrid& grid);

// (pose, points, n_points, scale, out): what coil_field.cl and grid_field.cl take after the coil
// or grid group. The pose and the points are uploaded; out is allocated (3 floats per point).
struct PointFieldArgs {
  cl::Buffer pose, points;
  cl_int n_points = 0;
  cl_float scale = 0;
  cl::Buffer out;
  auto fields() const { return std::tie(pose, points, n_points, scale, out); }
};

PointFieldArgs point_field_args(const PointsRef& points, const Eigen::Matrix4d& coil_to_world, double scale);

}  // namespace cm::field
