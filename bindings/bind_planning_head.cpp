// The head-surface parts of corticomap.planning: target ([Matthaeus2008] Sec. 3.4.1), grid (Sec. 5.1.1
// method 3), trajectory (Sec. 3.4.2), casing collision checks and the plan_trajectory workflow
// (trajectory -> collision check -> joint path -> FK). mm and degrees, image coordinates.
#include <variant>

#include "convert.h"
#include "headsurface/head_surface.h"
#include "planning/plan_trajectory.h"
#include "planning/planning_json.h"

namespace cm::py_bindings {
namespace {
using headsurface::HeadSurface;
using namespace cm::planning;
using V3 = Eigen::Vector3d;
}  // namespace

void bind_planning_head(py::module_& m) {
  auto hs = m.def_submodule("headsurface", "Embree queries on a closed head surface (mm)");
  bind_results<headsurface::RayHits, headsurface::ClosestPoints>(hs);  // first: the signatures name them
  py::class_<HeadSurface>(hs, "HeadSurface",
                          "Embree scene over a closed triangle mesh: ray casts, closest points, neighbourhood normals, "
                          "signed distance (+ outside)")
      .def(py::init([](const PointMatrix& vertices, const MeshFaces& faces) {
             return std::make_unique<HeadSurface>(mesh_from_numpy(vertices, faces, "mesh arrays"), "mesh arrays");
           }),
           "vertices"_a, "faces"_a)
      .def_static("load", &HeadSurface::load, "path"_a,
                  "any mesh read_mesh reads (.vtp, .stl, .ply, .obj, .gii, FreeSurfer)")
      .def_property_readonly("vertices", [](const HeadSurface& s) { return s.mesh().vertices; })
      .def("ray_cast", py::overload_cast<const PointMatrix&, const PointMatrix&>(&HeadSurface::ray_cast, py::const_),
           "origins"_a, "directions"_a, "first hits (rtcIntersect16) as RayHits")
      .def("closest_point", &HeadSurface::closest_points, "points"_a, "closest surface points as ClosestPoints")
      .def("normal", &HeadSurface::normal, "point"_a, "radius"_a = 10.0,
           "unit outward normal from the faces within radius (mm)")
      .def("signed_distance", &HeadSurface::signed_distances, "points"_a,
           "mm, + outside, - inside (ray parity: the mesh must be closed)")
      .def("centroid", &HeadSurface::centroid);

  auto pl = m.def_submodule("planning");
  bind_results<CoilTarget, GridTarget, TargetGrid, HeuristicTrajectory, PathCollision, TrajectoryPlan>(pl);

  def_options<TargetSpec, TargetFrame>(
      pl, "target",
      [](const HeadSurface& head, const V3& point, TargetSpec s, const TargetFrame& f) {
        s.point = point;
        return coil_target(head, s, f);
      },
      "Tangential coil pose ^I T_C at the head point closest to `point` (Sec. 3.4.1), shifted along the coil x/y axes. "
      "Returns a CoilTarget.",
      "head"_a, "point"_a);
  def_options<TargetSpec, GridSpec, TargetFrame>(
      pl, "grid",
      [](const HeadSurface& head, const V3& point, TargetSpec s, const GridSpec& g, const TargetFrame& f) {
        s.point = point;
        return target_grid(head, s, g, f);
      },
      "Grid of targets (Sec. 5.1.1 method 3, Fig. 5.2) in the x-y plane of the base target at `point`, each grid "
      "point projected along the base z axis ('ray') or to its closest head point ('closest'), each a target with the "
      "base distance and yaw. Returns a TargetGrid.",
      "head"_a, "point"_a);
  def_options<TrajectoryHeuristic>(
      pl, "trajectory",
      [](const HeadSurface& head, const Pose& start, const Pose& target, const std::optional<V3>& centre,
         const TrajectoryHeuristic& h) {
        return heuristic_trajectory(head, start, target, centre.value_or(head.centroid()), h);
      },
      "Lift-arc-lower coil trajectory (Sec. 3.4.2) from the start to the target coil pose (4x4, image coordinates) "
      "about the head centre (default: the surface's area centroid).",
      "head"_a, "start"_a, "target"_a, "centre"_a = py::none());
  def_options<CoilCasing>(pl, "check_collision", &check_path_collision,
                          "The coil casing and handle against the head along coil poses (n, 4, 4).", "head"_a,
                          "poses"_a);
  const auto identity = Pose(Pose::Identity());
  def_options<TrajectoryRequest>(
      pl, "plan_trajectory",
      [](const HeadSurface& head, const Pose& target, const std::optional<Pose>& start,
         const std::optional<std::variant<robot::Robot, std::string>>& robot,
         const std::optional<robot::Joints>& start_joints, const Pose& image_to_robot, const Pose& tool,
         TrajectoryRequest r) {
        r.start = start, r.start_joints = start_joints, r.target = target;
        std::optional<RobotPlacement> placement;
        if (robot)
          placement = RobotPlacement{std::holds_alternative<robot::Robot>(*robot)
                                         ? std::get<robot::Robot>(*robot)
                                         : robot::Robot::load(std::get<std::string>(*robot)),
                                     image_to_robot, tool};
        return plan_trajectory(head, r, placement);
      },
      "The CLI's `plan trajectory` as one call (planning/plan_trajectory.h): lift-arc-lower trajectory from the "
      "start (a coil pose, or the FK of start_joints of robot, a Robot or a shipped name) to the target; without "
      "a robot every move's casing and handle are checked (InputError naming the first colliding pose), with a "
      "robot the optimal joint path among collision-free paths (casing, handle and links checked at every "
      "candidate and along every joint-interpolated move). Returns a TrajectoryPlan.",
      "head"_a, "target"_a, "start"_a = py::none(), "robot"_a = py::none(), "start_joints"_a = py::none(),
      "image_to_robot"_a = identity, "tool"_a = identity);
}

}  // namespace cm::py_bindings
