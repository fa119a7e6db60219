#pragma once
// A coil's field tabulated once on a regular grid in the coil frame, then evaluated anywhere by
// trilinear interpolation (kernels/grid_sample.h); points outside the grid get the exact field.
// Accuracy against the exact field is measured in docs/field-accuracy.md and checked by tests.
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "coil/coil.h"
#include "core/point_matrix.h"
#include "field/field_request.h"

namespace cm::field {

struct GridSpec {
  Eigen::Vector3d min{-120, -120, 0};  // coil frame, mm; z >= 0 is the head side
  Eigen::Vector3d max{120, 120, 180};
  double spacing = 1.5;  // mm
};

struct SampledGrid {
  Eigen::Vector3d origin;  // node (0,0,0), mm
  double spacing = 1;      // mm
  int nx = 0, ny = 0, nz = 0;
  Quantity tabulated = Quantity::A;  // A (T*m/A) or B (T/A): the per-ampere vector field
  std::vector<float> values;         // 4 floats per node (kernels/grid_sample.h): x, y, z, 0; x fastest
  // The values in an OpenCL buffer, uploaded on first device use and shared by copies.
  mutable std::shared_ptr<struct DeviceGridValues> device;
};

// Tabulates the per-ampere A (for E and A requests) or B on spec's nodes (box rounded outwards
// to whole spacings), using the exact elements on `device`.
SampledGrid sample_coil_grid(const coil::Coil& coil, const GridSpec& spec, Quantity quantity, Device device);

// The requested quantity at world points for pose ^W T_C, from the grid inside its box and
// from the exact elements outside. request.quantity must match the grid (E and A use an A grid).
// A sphere head model is refused (InputError): the grid holds the coil-frame field in air.
PointMatrix grid_field(const SampledGrid& grid, const coil::Coil& coil, const PointsRef& points,
                       const Eigen::Matrix4d& coil_to_world, const FieldRequest& request);

// A sampled coil's potential (coil::SampledPotential, e.g. a SimNIBS .nii.gz) as a grid of A.
SampledGrid potential_grid(const coil::SampledPotential& potential);

// The coil's A per ampere on spec's nodes as a sampled coil's potential (coil convert to .nii.gz).
coil::SampledPotential sample_potential(const coil::Coil& coil, const GridSpec& spec, Device device);

// Which quantity a grid must tabulate to serve a request (E -> A).
Quantity tabulated_quantity(Quantity requested);

}  // namespace cm::field
