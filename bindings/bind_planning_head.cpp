// The head-surface parts of corticomap.planning: target ([Matthaeus2008] Sec. 3.4.1), grid (Sec. 5.1.1
// method 3), trajectory (Sec. 3.4.2), casing collision checks and the plan_trajectory workflow
// (trajectory -> collision check -> joint path -> FK). mm and degrees, image coordinates.
#include <cmath>
#include <variant>

#include "convert.h"
#include "headsurface/head_surface.h"
#include "io/read_mesh.h"
#include "planning/plan_trajectory.h"
#include "planning/planning_json.h"

namespace cm::py_bindings {
namespace {
using headsurface::HeadSurface;
using namespace cm::planning;
using V3 = Eigen::Vector3d;

using headsurface::ClosestPoint;
using headsurface::RayHit;

// Per-query results of HeadSurface queries, bound as classes of columns (arrays).
struct RayHits {
  std::vector<RayHit> hits;
};
CM_DESCRIBE(RayHits, "first hits of rays; NaN distance and point, face -1 where a ray misses",
            (hit, numbers(column(&RayHits::hits, &RayHit::hit)), "(N,) bool"),
            (distance, column(&RayHits::hits, [](const RayHit& h) { return h.hit ? h.distance_mm : std::nan(""); }),
             "(N,) mm"),
            (point,
             column(&RayHits::hits, [](const RayHit& h) { return h.hit ? h.point : V3(V3::Constant(std::nan(""))); }),
             "(N, 3)"),
            (face, numbers(column(&RayHits::hits, &RayHit::face)), "(N,)"))
struct ClosestPoints {
  std::vector<ClosestPoint> points;
};
CM_DESCRIBE(ClosestPoints, "closest surface points",
            (point, column(&ClosestPoints::points, &ClosestPoint::point), "(N, 3)"),
            (distance, column(&ClosestPoints::points, &ClosestPoint::distance_mm), "(N,) mm"),
            (face, numbers(column(&ClosestPoints::points, &ClosestPoint::face)), "(N,)"))

}  // namespace

void bind_planning_head(py::module_& m) {
  auto hs = m.def_submodule("headsurface", "Embree queries on a closed head surface (mm)");
  py::class_<HeadSurface>(hs, "HeadSurface",
                          "Embree scene over a closed triangle mesh: ray casts, closest points, neighbourhood normals, "
                          "signed distance (+ outside)")
      .def(py::init([](const PointMatrix& vertices, const MeshFaces& faces) {
             return std::make_unique<HeadSurface>(mesh_from_numpy(vertices, faces, "mesh arrays"), "mesh arrays");
           }),
           "vertices"_a, "faces"_a)
      .def_static(
          "load", [](const std::string& path) { return std::make_unique<HeadSurface>(io::read_mesh(path), path); },
          "path"_a, "any mesh read_mesh reads (.vtp, .stl, .ply, .obj, .gii, FreeSurfer)")
      .def_property_readonly("vertices", [](const HeadSurface& s) { return s.mesh().vertices; })
      .def(
          "ray_cast",
          [](const HeadSurface& s, const PointMatrix& origins, const PointMatrix& directions) {
            if (origins.rows() != directions.rows()) throw py::value_error("origins and directions differ in number");
            return RayHits{s.ray_cast(origins, directions)};
          },
          "origins"_a, "directions"_a, "first hits (rtcIntersect16) as RayHits")
      .def(
          "closest_point",
          [](const HeadSurface& s, const PointMatrix& points) {
            return ClosestPoints{per_row(points, [&s](const V3& p) { return s.closest_point(p); })};
          },
          "points"_a, "closest surface points as ClosestPoints")
      .def("normal", &HeadSurface::normal, "point"_a, "radius"_a = 10.0,
           "unit outward normal from the faces within radius (mm)")
      .def(
          "signed_distance",
          [](const HeadSurface& s, const PointMatrix& points) {
            return per_row(points, [&s](const V3& p) { return s.signed_distance(p); });
          },
          "points"_a, "mm, + outside, - inside (ray parity: the mesh must be closed)")
      .def("centroid", &HeadSurface::centroid);

  bind_results<RayHits, ClosestPoints>(hs);

  auto pl = m.def_submodule("planning");
  bind_results<CoilTarget, GridTarget, TargetGrid, HeuristicTrajectory, PathCollision, TrajectoryPlan>(pl);

  Options<TargetSpec>(pl, "TargetSpec", "a target's distance d_C outside the scalp (mm), yaw (deg), shifts (mm)")
      .rw("distance", &TargetSpec::distance_mm, "yaw", &TargetSpec::yaw_deg, "shift_x", &TargetSpec::shift_x_mm,
          "shift_y", &TargetSpec::shift_y_mm);
  Options<TargetFrame>(pl, "TargetFrame",
                       "anterior: the coronal-plane normal N (image coordinates); gamma = 0 puts the coil's +y "
                       "(handle) along N projected onto the tangent plane, positive gamma turns about the coil's +z "
                       "(into the head); superior: projected instead where N is normal to the surface; "
                       "normal_radius: neighbourhood of the normal (mm)")
      .rw("anterior", &TargetFrame::anterior, "superior", &TargetFrame::superior, "normal_radius",
          &TargetFrame::normal_radius_mm);
  Options<GridSpec>(pl, "GridSpec", "spacing (s_x, s_y) mm, extent (x+, x-, y+, y-), projection 'ray' or 'closest'")
      .tuple("spacing", &GridSpec::spacing_x_mm, &GridSpec::spacing_y_mm)
      .tuple("extent", &GridSpec::x_plus, &GridSpec::x_minus, &GridSpec::y_plus, &GridSpec::y_minus)
      .choice("projection", &GridSpec::projection, parse_grid_projection, grid_projection_name);
  using TH = TrajectoryHeuristic;
  Options<TH>(pl, "TrajectoryHeuristic",
              "lift = (min mm, mm per deg of arc, max mm), arc_poses = (deg per pose, max), lower_poses = (deg per "
              "extra pose, max), skip_lift_beyond (mm)")
      .tuple("lift", &TH::lift_min_mm, &TH::lift_per_deg, &TH::lift_max_mm)
      .tuple("arc_poses", &TH::arc_deg_per_pose, &TH::arc_poses_max)
      .tuple("lower_poses", &TH::lower_deg_per_pose, &TH::lower_poses_max)
      .rw("skip_lift_beyond", &TH::skip_lift_beyond_mm);
  using CC = CoilCasing;
  Options<CC>(pl, "CoilCasing",
              "casing box (x_min, x_max, y_min, y_max, z_min, z_max in the coil frame, mm), handle box (length, "
              "x_min, x_max, z_min, z_max; length 0: none), sampled every `spacing` mm; contact_tolerance (mm)")
      .tuple("casing", &CC::x_min, &CC::x_max, &CC::y_min, &CC::y_max, &CC::z_min, &CC::z_max)
      .tuple("handle", &CC::handle_length_mm, &CC::handle_x_min, &CC::handle_x_max, &CC::handle_z_min,
             &CC::handle_z_max)
      .rw("spacing", &CC::sample_spacing_mm, "contact_tolerance", &CC::contact_tolerance_mm);
  Options<CollisionModel>(pl, "CollisionModel", "max_step = (mm, deg) between checked poses; check_links (robot)")
      .tuple("max_step", &CollisionModel::max_step_mm, &CollisionModel::max_step_deg)
      .rw("check_links", &CollisionModel::check_links)
      .nest(&CollisionModel::casing);
  using TR = TrajectoryRequest;
  Options<TR>(pl, "TrajectoryRequest", "plan_trajectory's centre, collision checks, objective, solver, two_step")
      .rw("centre", &TR::centre, "check_collisions", &TR::check_collisions)
      .choice("objective", &TR::objective, parse_objective, objective_name)
      .choice("solver", &TR::solver, parse_solver, solver_name)
      .rw("relax", &TR::relax, "two_step", &TR::two_step_deg)
      .nest(&TR::heuristic)
      .nest(&TR::collision);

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
  def_options<TH>(
      pl, "trajectory",
      [](const HeadSurface& head, const Pose& start, const Pose& target, const std::optional<V3>& centre, const TH& h) {
        return heuristic_trajectory(head, start, target, centre.value_or(head.centroid()), h);
      },
      "Lift-arc-lower coil trajectory (Sec. 3.4.2) from the start to the target coil pose (4x4, image coordinates) "
      "about the head centre (default: the surface's area centroid).",
      "head"_a, "start"_a, "target"_a, "centre"_a = py::none());
  def_options<CC>(pl, "check_collision", &check_path_collision,
                  "The coil casing and handle against the head along coil poses (n, 4, 4).", "head"_a, "poses"_a);
  const auto identity = Pose(Pose::Identity());
  def_options<TR>(
      pl, "plan_trajectory",
      [](const HeadSurface& head, const Pose& target, const std::optional<Pose>& start,
         const std::optional<std::variant<robot::Robot, std::string>>& robot,
         const std::optional<robot::Joints>& start_joints, const Pose& image_to_robot, const Pose& tool, TR r) {
        if (robot.has_value() == start.has_value() || robot.has_value() != start_joints.has_value())
          throw py::value_error("give start (a coil pose) or robot and start_joints (the start follows by FK)");
        r.start = start.value_or(Pose::Identity()), r.target = target;
        r.start_joints = start_joints.value_or(robot::Joints::Zero());
        std::optional<RobotPlacement> placement;
        if (robot)
          placement = RobotPlacement{std::holds_alternative<robot::Robot>(*robot)
                                         ? std::get<robot::Robot>(*robot)
                                         : robot::Robot::load(std::get<std::string>(*robot)),
                                     image_to_robot, tool};
        return plan_trajectory(head, r, placement ? &*placement : nullptr);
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
