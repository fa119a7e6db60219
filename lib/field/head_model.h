#pragma once
// The conductor an E field is computed in: air (E = -dA/dt of the coil alone, [Matthaeus2008]
// §2.2.2.2) or a homogeneous sphere (the total E including the surface-charge field,
// kernels/sphere_field.h; [HellerVanHulsteyn1992], [Eaton1992]). Positions in the points' (world /
// mesh) frame, mm. Inside a sphere the total E depends on the centre only, not on the radius; the
// radius says where the model holds.
//   explicit sphere: one centre and radius for every pose; every field point must lie inside it
//     and every coil element outside it at every pose.
//   fitted sphere (a scalp surface): for each pose a least-squares sphere through the scalp
//     vertices within fit_radius_mm of the coil origin (a local sphere under the coil; global fits
//     of a head mesh with neck and face are poor, docs/field-accuracy.md). The scalp under the coil
//     lies within ~2 mm of that sphere on both sides, so its radius cannot separate points and coil
//     by itself: a point is valid when it is closer to the centre than every coil element (the
//     field is then that of the concentric sphere through the point's shell, which contains the
//     point and excludes the coil; E inside does not depend on which radius).
#include <Eigen/Dense>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "coil/coil.h"
#include "core/point_matrix.h"

namespace cm::field {

enum class HeadModelKind { Air, Sphere };

HeadModelKind parse_head_model(const std::string& s);  // "air" | "sphere"; throws InputError
const char* head_model_name(HeadModelKind k);          // "air", "sphere"

struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mm, world frame
  double radius = 0;                                 // mm
  double fit_rms_mm = 0;                             // fitted: RMS residual of the scalp vertices used
};

struct HeadModel {
  HeadModelKind kind = HeadModelKind::Air;
  Sphere sphere;                             // explicit sphere (when scalp is null)
  std::shared_ptr<const PointMatrix> scalp;  // fitted: scalp vertices (mm, world frame)
  double fit_radius_mm = 50;                 // fitted: neighbourhood of the coil origin used
};

// {"kind"} and for a sphere either {"fit": "explicit", "centre_mm", "radius_mm"} or
// {"fit": "local", "fit_radius_mm", "scalp_vertices"}: the CLI's JSON and to_dict().
void to_json(nlohmann::json& j, const HeadModel& m);

// Sphere: an explicit centre finite within the coordinate limits and radius finite and > 0, or a
// scalp of at least 4 finite vertices and fit_radius_mm > 0; else InputError. Air: nothing.
void validate_head_model(const HeadModel& model);

// The sphere of each pose ^W T_C: the explicit one, or the local fit under the coil origin
// (InputError when fewer than 4 scalp vertices lie within fit_radius_mm of it, naming the pose).
std::vector<Sphere> pose_spheres(const HeadModel& model, const std::vector<Eigen::Matrix4d>& coil_to_world);

// Sphere only (Air returns 0 at once). Throws InputError naming the first coil element (segment,
// ring or dipole, 0-based) with any part inside an explicit sphere, and the pose (0-based). Points
// for which the model does not hold (explicit: outside the sphere; fitted: not closer to the
// centre than every coil element) throw InputError naming the first (0-based row) and the pose when
// refuse_points, else they are counted: returns how many points fail at one pose at least (the
// mapping engine evaluates the formula there too and warns; see docs/field-accuracy.md).
size_t check_sphere_geometry(const HeadModel& model, const std::vector<Sphere>& spheres, const coil::Coil& coil,
                             const PointsRef& points, const std::vector<Eigen::Matrix4d>& coil_to_world,
                             bool refuse_points = true);

// Each pose's sphere centre in its coil frame, R^T (c - t): 3 per pose (the kernels' input).
std::vector<double> sphere_centres_in_coil(const std::vector<Sphere>& spheres,
                                           const std::vector<Eigen::Matrix4d>& coil_to_world);

// The head model of a run. Air: centre, radius and scalp must be absent. Sphere: the given centre
// and radius, or else the scalp vertices for local fits; InputError for anything else (only one of
// centre and radius, both and a scalp, none).
HeadModel make_head_model(HeadModelKind kind, const std::optional<Eigen::Vector3d>& centre,
                          const std::optional<double>& radius, const PointMatrix* scalp_vertices);

}  // namespace cm::field
