#pragma once
// The field of a coil at points for one pose, exact or tabulated: what `corticomap field --field exact|grid`
// and Python's corticomap.field.efield/bfield/afield(field=...) compute.
#include "coil/coil.h"
#include "core/point_matrix.h"
#include "field/field_request.h"

namespace cm::field {

// coil_field (coil_field.h) when !tabulated; else grid_field (sampled_grid.h) from the default GridSpec grid of
// request.quantity sampled on request.device (trilinear inside its box, exact outside). points N x 3 world mm,
// coil_to_world ^W T_C; returns N x 3 (E in V/m, B in T, A in T*m).
PointMatrix field_at_points(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                            const FieldRequest& request, bool tabulated);

}  // namespace cm::field
