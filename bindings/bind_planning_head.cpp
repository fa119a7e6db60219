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

// Per-query results of HeadSurface queries, bound as classes of columns (arrays).
struct RayHits {
  std::vector<headsurface::RayHit> hits;
};
struct ClosestPoints {
  std::vector<headsurface::ClosestPoint> points;
};
using headsurface::ClosestPoint;
using headsurface::RayHit;

TargetFrame frame_arg(const V3& anterior, const V3& superior, double radius) { return {anterior, superior, radius}; }

const TargetFrame kFrame;
const TrajectoryHeuristic kHeuristic;
const CoilCasing kCasing;
#define CM_FRAME_ARGS                                                                                \
  py::arg("anterior") = kFrame.anterior, py::arg("superior") = kFrame.superior,                      \
      py::arg("normal_radius") = kFrame.normal_radius_mm
#define CM_HEURISTIC_ARGS                                                                                          \
  py::arg("centre") = py::none(),                                                                                  \
      py::arg("lift") = std::tuple(kHeuristic.lift_min_mm, kHeuristic.lift_per_deg, kHeuristic.lift_max_mm),       \
      py::arg("arc_poses") = std::pair(kHeuristic.arc_deg_per_pose, kHeuristic.arc_poses_max),                     \
      py::arg("lower_poses") = std::pair(kHeuristic.lower_deg_per_pose, kHeuristic.lower_poses_max),               \
      py::arg("skip_lift_beyond") = kHeuristic.skip_lift_beyond_mm
#define CM_CASING_ARGS                                                                                              \
  py::arg("casing") = std::array{kCasing.x_min, kCasing.x_max, kCasing.y_min, kCasing.y_max, kCasing.z_min,        \
                                 kCasing.z_max},                                                                    \
      py::arg("handle") = std::array{kCasing.handle_length_mm, kCasing.handle_x_min, kCasing.handle_x_max,          \
                                     kCasing.handle_z_min, kCasing.handle_z_max},                                   \
      py::arg("spacing") = kCasing.sample_spacing_mm, py::arg("contact_tolerance") = kCasing.contact_tolerance_mm

TrajectoryHeuristic heuristic(std::tuple<double, double, double> lift, std::pair<double, int> arc,
                              std::pair<double, int> lower, double skip_lift_beyond) {
  TrajectoryHeuristic P;
  std::tie(P.lift_min_mm, P.lift_per_deg, P.lift_max_mm) = lift;
  std::tie(P.arc_deg_per_pose, P.arc_poses_max) = arc;
  std::tie(P.lower_deg_per_pose, P.lower_poses_max) = lower;
  P.skip_lift_beyond_mm = skip_lift_beyond;
  return P;
}

using Box = std::array<double, 6>;
using Handle = std::array<double, 5>;
CoilCasing casing(const Box& b, const Handle& h, double spacing, double tolerance) {
  return {b[0], b[1], b[2], b[3], b[4], b[5], spacing, tolerance, h[0], h[1], h[2], h[3], h[4]};
}

const char* kFrameDoc =
    " anterior: the coronal-plane normal N (image coordinates); gamma = 0 puts the coil's +y (handle) along "
    "N projected onto the tangent plane, positive gamma turns about the coil's +z (into the head); superior: "
    "projected instead where N is normal to the surface; normal_radius: neighbourhood of the normal (mm).";

}  // namespace

void bind_planning_head(py::module_& m) {
  auto hs = m.def_submodule("headsurface", "Embree queries on a closed head surface (mm)");
  py::class_<HeadSurface>(hs, "HeadSurface",
                          "Embree scene over a closed triangle mesh: ray casts, closest points, neighbourhood normals, "
                          "signed distance (+ outside)")
      .def(py::init([](const PointMatrix& vertices, const MeshFaces& faces) {
             return std::make_unique<HeadSurface>(mesh_from_numpy(vertices, faces, "mesh arrays"), "mesh arrays");
           }),
           py::arg("vertices"), py::arg("faces"))
      .def_static(
          "load", [](const std::string& path) { return std::make_unique<HeadSurface>(io::read_mesh(path), path); },
          py::arg("path"), "any mesh read_mesh reads (.vtp, .stl, .ply, .obj, .gii, FreeSurfer)")
      .def_property_readonly("vertices", [](const HeadSurface& s) { return s.mesh().vertices; })
      .def(
          "ray_cast",
          [](const HeadSurface& s, const PointMatrix& origins, const PointMatrix& directions) {
            if (origins.rows() != directions.rows()) throw py::value_error("origins and directions differ in number");
            return RayHits{s.ray_cast(origins, directions)};
          },
          py::arg("origins"), py::arg("directions"), "first hits (rtcIntersect16) as RayHits")
      .def(
          "closest_point",
          [](const HeadSurface& s, const PointMatrix& points) {
            ClosestPoints c;
            for (Eigen::Index i = 0; i < points.rows(); ++i) c.points.push_back(s.closest_point(points.row(i).transpose()));
            return c;
          },
          py::arg("points"), "closest surface points as ClosestPoints")
      .def("normal", &HeadSurface::normal, py::arg("point"), py::arg("radius") = 10.0,
           "unit outward normal from the faces within radius (mm)")
      .def(
          "signed_distance",
          [](const HeadSurface& s, const PointMatrix& points) {
            Eigen::VectorXd d(points.rows());
            for (Eigen::Index i = 0; i < points.rows(); ++i) d[i] = s.signed_distance(points.row(i).transpose());
            return d;
          },
          py::arg("points"), "mm, + outside, - inside (ray parity: the mesh must be closed)")
      .def("centroid", &HeadSurface::centroid);

  const V3 nan = V3::Constant(std::nan(""));
  auto hits = [](auto f) { return [f](const RayHits& h) { return column(h.hits, f); }; };
  py::class_<RayHits>(hs, "RayHits", "first hits of rays: hit (N,) bool, distance (N,) mm, point (N, 3), face (N,); "
                                    "NaN distance and point, face -1 where a ray misses")
      .def_property_readonly("hit", [](const RayHits& h) { return to_numpy(column(h.hits, [](const RayHit& x) { return x.hit; })); })
      .def_property_readonly("distance", hits([](const RayHit& h) { return h.hit ? h.distance_mm : std::nan(""); }))
      .def_property_readonly("point", hits([nan](const RayHit& h) { return h.hit ? h.point : nan; }))
      .def_property_readonly("face", [](const RayHits& h) { return to_numpy(column(h.hits, [](const RayHit& x) { return x.face; })); });
  auto closest = [](auto f) { return [f](const ClosestPoints& c) { return column(c.points, f); }; };
  py::class_<ClosestPoints>(hs, "ClosestPoints", "closest surface points: point (N, 3), distance (N,) mm, face (N,)")
      .def_property_readonly("point", closest([](const ClosestPoint& c) { return c.point; }))
      .def_property_readonly("distance", closest([](const ClosestPoint& c) { return c.distance_mm; }))
      .def_property_readonly("face", [](const ClosestPoints& c) {
        return to_numpy(column(c.points, [](const ClosestPoint& x) { return x.face; }));
      });

  auto pl = m.def_submodule("planning");
  fields(result_class<CoilTarget>(pl, "CoilTarget",
                                  "a tangential coil pose on the head (Sec. 3.4.1): pose ^I T_C, surface_point p (mm), "
                                  "outward normal n, yaw_reference N_par (the handle direction at yaw 0)"),
         "pose", &CoilTarget::pose, "surface_point", &CoilTarget::surface_point, "normal", &CoilTarget::normal,
         "yaw_reference", &CoilTarget::yaw_reference);
  fields(result_class<GridTarget>(pl, "GridTarget", "grid indices i (x), j (y), grid point g_ij (mm) and its target"),
         "i", &GridTarget::i, "j", &GridTarget::j, "grid_point", &GridTarget::grid_point, "target", &GridTarget::target);
  auto targets = [](auto f) { return [f](const TargetGrid& g) { return column(g.targets, f); }; };
  fields(result_class<TargetGrid>(pl, "TargetGrid",
                                  "targets projected from the base pose's x-y plane (Sec. 5.1.1), row-major (j from -y- "
                                  "to y+, then i from -x- to x+), also as arrays: poses (n, 4, 4), indices (i, j), "
                                  "grid_points, surface_points, normals (n, 3)"),
         "base", &TargetGrid::base, "targets", &TargetGrid::targets)
      .def_property_readonly("poses", targets([](const GridTarget& t) { return t.target.pose; }))
      .def_property_readonly("indices", targets([](const GridTarget& t) { return std::array{t.i, t.j}; }))
      .def_property_readonly("grid_points", targets([](const GridTarget& t) { return t.grid_point; }))
      .def_property_readonly("surface_points", targets([](const GridTarget& t) { return t.target.surface_point; }))
      .def_property_readonly("normals", targets([](const GridTarget& t) { return t.target.normal; }));
  using HT = HeuristicTrajectory;
  fields(result_class<HT>(pl, "HeuristicTrajectory",
                          "lift-arc-lower coil trajectory (Sec. 3.4.2): poses (n+1, 4, 4) ^I T_C^i with pose 0 the "
                          "start, segments ('start', 'lift', 'arc', 'lower'), arc_t (t on the arc, -1 elsewhere) and "
                          "yaw_deg (gamma(t), 0 elsewhere), head_centre, arc_axis, arc_deg, lift_mm, lift_skipped, "
                          "start_yaw_deg, end_yaw_deg, n_a, n_t, lower_turn_deg (from the last arc pose to the first "
                          "lowering pose)"),
         "poses", &HT::poses, "arc_t", &HT::arc_t, "yaw_deg", &HT::yaw_deg, "head_centre", &HT::head_centre,
         "arc_axis", &HT::arc_axis, "arc_deg", &HT::arc_deg, "lift_mm", &HT::lift_mm, "lift_skipped",
         &HT::lift_skipped, "start_yaw_deg", &HT::start_yaw_deg, "end_yaw_deg", &HT::end_yaw_deg, "n_a", &HT::n_a,
         "n_t", &HT::n_t, "lower_turn_deg", &HT::lower_turn_deg)
      .def_property_readonly("segments", [](const HT& t) { return column(t.segments, segment_name); });
  fields(result_class<PathCollision>(pl, "PathCollision",
                                     "casing check along coil poses: first_colliding_pose (-1: none), its "
                                     "penetration_mm, clearance_mm per pose (smallest sample signed distance)"),
         "first_colliding_pose", &PathCollision::first_colliding_pose, "penetration_mm", &PathCollision::penetration_mm,
         "clearance_mm", &PathCollision::clearance_mm);
  using TP = TrajectoryPlan;
  auto pose_column = [](auto f) { return [f](const TP& p) { return column(p.poses, f); }; };
  fields(result_class<TP>(pl, "TrajectoryPlan",
                          "CLI `plan trajectory`: the trajectory (HeuristicTrajectory, image coordinates), per pose "
                          "head_distance_mm (signed, coil centre) and casing_clearance_mm (casing + handle; NaN for "
                          "the start and unchecked poses); with a robot its name, the objective, the path "
                          "(PlannedPath: one pose per move), joints_deg (n+1, 6; the start first) and robot_coil_poses "
                          "(n, 4, 4) ^R T_C by FK"),
         "trajectory", &TP::heuristic, "path", &TP::path, "robot", &TP::robot_name, "objective", &TP::objective)
      .def_property_readonly("poses", pose_column([](const TrajectoryPose& p) { return p.pose; }))
      .def_property_readonly("head_distance_mm", pose_column([](const TrajectoryPose& p) { return p.head_distance_mm; }))
      .def_property_readonly("casing_clearance_mm", pose_column([](const TrajectoryPose& p) {
                               return p.casing_clearance_mm.value_or(std::nan(""));
                             }))
      .def_property_readonly("joints_deg", [](const TP& p) {
        return p.path ? column(p.poses, [](const TrajectoryPose& q) { return *q.joints_deg; }) : std::vector<robot::Joints>{};
      })
      .def_property_readonly("robot_coil_poses", [](const TP& p) {
        return p.path ? column(std::vector<TrajectoryPose>(p.poses.begin() + 1, p.poses.end()),
                               [](const TrajectoryPose& q) { return *q.robot_coil_pose; })
                      : std::vector<Pose>{};
      })
      .def_property_readonly("value_deg", [](const TP& p) { return p.path ? p.path->value : std::nan(""); },
                             "objective value of the joint path (NaN without a robot)");

  pl.def(
      "target",
      [](const HeadSurface& head, const V3& point, double distance, double yaw, double shift_x, double shift_y,
         const V3& anterior, const V3& superior, double normal_radius) {
        return coil_target(head, {point, distance, yaw, shift_x, shift_y}, frame_arg(anterior, superior, normal_radius));
      },
      py::arg("head"), py::arg("point"), py::arg("distance") = 0.0, py::arg("yaw") = 0.0, py::arg("shift_x") = 0.0,
      py::arg("shift_y") = 0.0, CM_FRAME_ARGS,
      (std::string("Tangential coil pose ^I T_C at the head point closest to `point` (Sec. 3.4.1): distance d_C "
                   "outside the scalp (mm), yaw (deg), shifts along the coil x/y axes (mm).") + kFrameDoc).c_str());
  const GridSpec gd;
  pl.def(
      "grid",
      [](const HeadSurface& head, const V3& point, double distance, double yaw, std::pair<double, double> spacing,
         std::tuple<int, int, int, int> extent, const std::string& projection, const V3& anterior,
         const V3& superior, double normal_radius) {
        GridSpec g;
        std::tie(g.spacing_x_mm, g.spacing_y_mm) = spacing;
        std::tie(g.x_plus, g.x_minus, g.y_plus, g.y_minus) = extent;
        g.projection = parse_grid_projection(projection);
        return target_grid(head, {point, distance, yaw, 0, 0}, g, frame_arg(anterior, superior, normal_radius));
      },
      py::arg("head"), py::arg("point"), py::arg("distance") = 0.0, py::arg("yaw") = 0.0,
      py::arg("spacing") = std::pair(gd.spacing_x_mm, gd.spacing_y_mm), py::arg("extent") = std::tuple(1, 1, 1, 1),
      py::arg("projection") = grid_projection_name(gd.projection), CM_FRAME_ARGS,
      "Grid of targets (Sec. 5.1.1 method 3, Fig. 5.2) in the x-y plane of the base target at `point`: spacing "
      "(s_x, s_y) mm, extent (x+, x-, y+, y-), each grid point projected along the base z axis ('ray') or to its "
      "closest head point ('closest'), each a target with the base distance and yaw.");
  pl.def(
      "trajectory",
      [](const HeadSurface& head, const Pose& start, const Pose& target, const std::optional<V3>& centre,
         std::tuple<double, double, double> lift, std::pair<double, int> arc_poses, std::pair<double, int> lower_poses,
         double skip_lift_beyond) {
        return heuristic_trajectory(head, start, target, centre.value_or(head.centroid()),
                                    heuristic(lift, arc_poses, lower_poses, skip_lift_beyond));
      },
      py::arg("head"), py::arg("start"), py::arg("target"), CM_HEURISTIC_ARGS,
      "Lift-arc-lower coil trajectory (Sec. 3.4.2) from the start to the target coil pose (4x4, image coordinates) "
      "about the head centre (default: the surface's area centroid). lift = (min mm, mm per deg of arc, max mm), "
      "arc_poses = (deg per pose, max), lower_poses = (deg per extra pose, max).");
  pl.def(
      "check_collision",
      [](const HeadSurface& head, const std::vector<Pose>& poses, const Box& box, const Handle& handle, double spacing,
         double tolerance) { return check_path_collision(head, poses, casing(box, handle, spacing, tolerance)); },
      py::arg("head"), py::arg("poses"), CM_CASING_ARGS,
      "Coil casing box (x_min, x_max, y_min, y_max, z_min, z_max in the coil frame, mm) and handle box (length, "
      "x_min, x_max, z_min, z_max; length 0: none) sampled every `spacing` mm against the head along coil poses "
      "(n, 4, 4).");
  const TrajectoryRequest rd;
  pl.def(
      "plan_trajectory",
      [](const HeadSurface& head, const Pose& target, const std::optional<Pose>& start,
         const std::optional<std::variant<robot::Robot, std::string>>& robot,
         const std::optional<robot::Joints>& start_joints, const std::optional<Pose>& image_to_robot,
         const std::optional<Pose>& tool, const std::optional<V3>& centre, std::tuple<double, double, double> lift,
         std::pair<double, int> arc_poses, std::pair<double, int> lower_poses, double skip_lift_beyond,
         bool check_collisions, const Box& box, const Handle& handle, double spacing, double tolerance,
         std::pair<double, double> max_step, bool check_links, const std::string& objective, const std::string& solver,
         bool relax, std::optional<double> two_step) {
        if (robot.has_value() == start.has_value() || robot.has_value() != start_joints.has_value())
          throw py::value_error("give start (a coil pose) or robot and start_joints (the start follows by FK)");
        TrajectoryRequest r;
        r.start = start.value_or(Pose::Identity()), r.target = target, r.centre = centre;
        r.start_joints = start_joints.value_or(robot::Joints::Zero());
        r.heuristic = heuristic(lift, arc_poses, lower_poses, skip_lift_beyond);
        r.check_collisions = check_collisions;
        r.collision.casing = casing(box, handle, spacing, tolerance);
        std::tie(r.collision.max_step_mm, r.collision.max_step_deg) = max_step;
        r.collision.check_links = check_links;
        r.objective = parse_objective(objective), r.solver = parse_solver(solver), r.relax = relax;
        r.two_step_deg = two_step;
        std::optional<RobotPlacement> placement;
        if (robot)
          placement = RobotPlacement{std::holds_alternative<robot::Robot>(*robot)
                                         ? std::get<robot::Robot>(*robot)
                                         : robot::Robot::load(std::get<std::string>(*robot)),
                                     image_to_robot.value_or(Pose::Identity()), tool.value_or(Pose::Identity())};
        py::gil_scoped_release release;
        return plan_trajectory(head, r, placement ? &*placement : nullptr);
      },
      py::arg("head"), py::arg("target"), py::arg("start") = py::none(), py::arg("robot") = py::none(),
      py::arg("start_joints") = py::none(), py::arg("image_to_robot") = py::none(), py::arg("tool") = py::none(),
      CM_HEURISTIC_ARGS, py::arg("check_collisions") = rd.check_collisions, CM_CASING_ARGS,
      py::arg("max_step") = std::pair(rd.collision.max_step_mm, rd.collision.max_step_deg),
      py::arg("check_links") = rd.collision.check_links, py::arg("objective") = objective_name(rd.objective),
      py::arg("solver") = solver_name(rd.solver), py::arg("relax") = rd.relax, py::arg("two_step") = py::none(),
      "The CLI's `plan trajectory` as one call (planning/plan_trajectory.h): lift-arc-lower trajectory from the start "
      "(a coil pose, or the FK of start_joints of robot, a Robot or a shipped name) to the target; without a robot "
      "every move's casing and handle are checked (InputError naming the first colliding pose), with a robot the "
      "optimal joint path among collision-free paths (casing, handle and links checked at every candidate and along "
      "every joint-interpolated move, max_step = (mm, deg) apart). Returns a TrajectoryPlan.");
}

}  // namespace cm::py_bindings
