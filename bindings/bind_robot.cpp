// corticomap.robot: OPW arms (lib/robot). Joints in degrees, poses 4x4 in mm (^R T_E, the flange in
// the robot base frame), Jacobian per radian (see robot/jacobian.h).
#include "convert.h"
#include "robot/forward_kinematics.h"
#include "robot/inverse_kinematics.h"
#include "robot/jacobian.h"

namespace cm::py_bindings {

void bind_robot(py::module_& m) {
  using robot::Joints;
  using robot::OpwParameters;
  using robot::Robot;
  auto r = m.def_submodule("robot", "6R arms with ortho-parallel base and spherical wrist (OPW)");
  bind_result<OpwParameters>(r);
  bind_result<Robot>(r)
      .def_static("load", &Robot::load, "name_or_path"_a,
                  "A shipped robot by name (robots/*.json) or a robot JSON file.")
      .def("forward", &robot::forward_kinematics, "q"_a, "Flange pose ^R T_E (4x4, mm) of joints q (degrees).")
      .def(
          "inverse",
          [](const Robot& x, const Pose& T) {
            return collect(robot::inverse_kinematics(x, T), [](const robot::IkSolution& s) { return s.q_deg; });
          },
          "T"_a,
          "All joint solutions within the limits, array (k, 6) in degrees; joints with range > 360 deg "
          "give one row per in-range value q + k*360.")
      .def(
          "inverse_configurations",
          [](const Robot& x, const Pose& T) {
            return collect(robot::inverse_kinematics(x, T), [](const robot::IkSolution& s) { return s.configuration; });
          },
          "T"_a, "Configuration index (bit 0 arm back, bit 1 elbow, bit 2 hand flip) of each inverse() row.")
      .def("unreachable_reason", &robot::unreachable_reason, "T"_a,
           "'' when reachable, else 'workspace: ...' or 'joint limit: ...'.")
      .def("jacobian", &robot::geometric_jacobian, "q"_a,
           "Geometric Jacobian (6, 6): rows v (mm/rad), omega (rad/rad) in the base frame.")
      .def("configuration", &robot::configuration_of, "q"_a)
      .def(
          "within_limits", [](const Robot& x, const Joints& q) { return robot::within_limits(x, q); }, "q"_a)
      .def("__repr__", [](const Robot& x) { return "<corticomap.robot.Robot " + x.name + ">"; });
  r.def("shipped_robots", &robot::shipped_robot_names, "Names of the robots in robots/.");
}

}  // namespace cm::py_bindings
