#pragma once
// The head model as the user names it (field.efield, mapping.map and the CLI's `field` and `map`):
// head_model 'air' or 'sphere', the sphere (sphere_centre (3,) mm, sphere_radius mm) or scalp
// vertices (N, 3) mm for a local least-squares fit under the coil (the CLI's --scalp is a mesh
// file); model() is field::make_head_model's (InputError for a bad combination).
#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/option_table.h"
#include "core/point_matrix.h"
#include "field/head_model.h"

namespace cm::field {

struct HeadModelArgs {
  std::string head_model = head_model_name(HeadModel{}.kind);
  std::optional<Eigen::Vector3d> sphere_centre;
  std::optional<double> sphere_radius;
  std::optional<PointMatrix> scalp;
  HeadModel model() const {
    return make_head_model(parse_head_model(head_model), sphere_centre, sphere_radius, scalp ? &*scalp : nullptr);
  }
};
inline auto options(const HeadModelArgs*) {
  using H = HeadModelArgs;
  return option_table<H>(
      "HeadModelArgs",
      option("head_model", &H::head_model,
             "air (E = -dA/dt of the coil) or sphere (total E in a homogeneous sphere, with the surface-charge field; "
             "exact field only)"),
      option("sphere_centre", &H::sphere_centre, "sphere centre x,y,z (mm, world/mesh frame)"),
      option("sphere_radius", &H::sphere_radius, "sphere radius (mm); points must lie inside it, the coil outside"),
      option("scalp", &H::scalp,
             "instead of sphere_centre/sphere_radius: the scalp (vertices (N, 3) mm; the CLI: a surface file); each "
             "pose gets the least-squares sphere through the scalp vertices within 50 mm of the coil origin")
          .cli(""));
}

}  // namespace cm::field
