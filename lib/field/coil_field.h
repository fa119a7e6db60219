#pragma once
// The field of a coil at points, for one coil pose: the package's core evaluation.
//   points         N x 3, world coordinates, mm
//   coil_to_world  ^W T_C, the coil pose (identity: points are in the coil frame)
//   returns        N x 3 in world axes: E (V/m) for request.didt, or B (T) / A (T*m) for
//                  request.current
// Points within 1e-6 mm of a filament or dipole get no contribution from that element
// (finite, documented; see kernels/cm_real.h).
#include "coil/coil.h"
#include "core/point_matrix.h"
#include "field/field_request.h"

namespace cm::field {

// Throws InputError when the coil fails coil::validate_coil, a point is not finite (names the
// row), coil_to_world is not rigid (require_rigid) or the request fails validate_request. Called by
// coil_field and grid_field, so the CLI and Python check the same.
void check_field_inputs(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                        const FieldRequest& request);

PointMatrix coil_field(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                       const FieldRequest& request);

// The two back ends, callable directly (tests, benchmarks). The CPU one is the double-precision
// reference (OpenMP over points); the OpenCL one computes in float.
PointMatrix coil_field_cpu(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                           const FieldRequest& request);
PointMatrix coil_field_opencl(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                              const FieldRequest& request);

}  // namespace cm::field
