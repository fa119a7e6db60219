#include "field/field_at_points.h"

#include "field/coil_field.h"
#include "field/sampled_grid.h"

namespace cm::field {

PointMatrix field_at_points(const coil::Coil& coil, const PointsRef& points, const Eigen::Matrix4d& coil_to_world,
                            const FieldRequest& request, bool tabulated) {
  if (!tabulated) return coil_field(coil, points, coil_to_world, request);
  const SampledGrid grid = sample_coil_grid(coil, GridSpec{}, request.quantity, request.device);
  return grid_field(grid, coil, points, coil_to_world, request);
}

}  // namespace cm::field
