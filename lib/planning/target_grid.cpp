#include "planning/target_grid.h"

#include <cmath>
#include <sstream>

#include "core/enum_names.h"
#include "core/input_error.h"

namespace cm::planning {

namespace {
const EnumNames<GridProjection> kProjections = {{GridProjection::ray, "ray"}, {GridProjection::closest, "closest"}};
}

GridProjection parse_grid_projection(const std::string& name) { return parse_enum(kProjections, name, "projection"); }
const char* grid_projection_name(GridProjection p) { return enum_name(kProjections, p); }

TargetGrid target_grid(const headsurface::HeadSurface& head, const TargetSpec& base, const GridSpec& grid,
                       const TargetFrame& frame) {
  if (!(grid.spacing_x_mm > 0) || !(grid.spacing_y_mm > 0) || !std::isfinite(grid.spacing_x_mm) ||
      !std::isfinite(grid.spacing_y_mm))
    throw InputError("target grid: spacings must be positive numbers of mm");
  if (grid.x_plus < 0 || grid.x_minus < 0 || grid.y_plus < 0 || grid.y_minus < 0)
    throw InputError("target grid: extents x+, x-, y+, y- must be >= 0");
  if (static_cast<long>(grid.x_plus + grid.x_minus + 1) * (grid.y_plus + grid.y_minus + 1) > 100000)
    throw InputError("target grid: more than 100000 grid points");
  TargetGrid out;
  out.base = coil_target(head, base, frame);
  const Pose& B = out.base.pose;
  const Eigen::Vector3d z = B.block<3, 1>(0, 2);
  constexpr double kBehind = 500;  // mm: rays start this far outside the grid plane
  const TargetSpec at_point{Eigen::Vector3d::Zero(), base.distance_mm, base.yaw_deg, 0, 0};
  for (int j = -grid.y_minus; j <= grid.y_plus; ++j)
    for (int i = -grid.x_minus; i <= grid.x_plus; ++i) {
      GridTarget g;
      g.i = i;
      g.j = j;
      g.grid_point = (B * Eigen::Vector4d(i * grid.spacing_x_mm, j * grid.spacing_y_mm, 0, 1)).head<3>();
      Eigen::Vector3d h;
      if (grid.projection == GridProjection::ray) {
        const auto hit = head.ray_cast(g.grid_point - kBehind * z, z);
        if (!hit.hit) {
          std::ostringstream msg;
          msg << "target grid: the ray through grid point (" << i << ", " << j << ") at (" << g.grid_point.transpose()
              << ") mm along the base pose's z axis misses the head; reduce the extent or spacing";
          throw InputError(msg.str());
        }
        h = hit.point;
      } else {
        h = head.closest_point(g.grid_point).point;
      }
      g.target = tangential_pose(h, head.normal(h, frame.normal_radius_mm), at_point, frame);
      out.targets.push_back(g);
    }
  return out;
}

}  // namespace cm::planning
