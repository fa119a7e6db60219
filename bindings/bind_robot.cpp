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
  py::class_<OpwParameters>(r, "OpwParameters", "OPW link lengths (mm), joint offsets (deg) and signs")
      .def_readonly("a1", &OpwParameters::a1)
      .def_readonly("a2", &OpwParameters::a2)
      .def_readonly("b", &OpwParameters::b)
      .def_readonly("c1", &OpwParameters::c1)
      .def_readonly("c2", &OpwParameters::c2)
      .def_readonly("c3", &OpwParameters::c3)
      .def_readonly("c4", &OpwParameters::c4)
      .def_readonly("offsets_deg", &OpwParameters::offsets_deg, "theta = sign * q - offset")
      .def_readonly("signs", &OpwParameters::signs);
  py::class_<Robot>(r, "Robot")
      .def_static("load", &Robot::load, py::arg("name_or_path"),
                  "A shipped robot by name (robots/*.json) or a robot JSON file.")
      .def_readonly("name", &Robot::name)
      .def_readonly("source", &Robot::source)
      .def_readonly("lower_deg", &Robot::lower_deg)
      .def_readonly("upper_deg", &Robot::upper_deg)
      .def_readonly("opw", &Robot::opw)
      .def("forward", &robot::forward_kinematics, py::arg("q"), "Flange pose ^R T_E (4x4, mm) of joints q (degrees).")
      .def(
          "inverse",
          [](const Robot& x, const Pose& T) {
            std::vector<Joints> q;
            for (const auto& s : robot::inverse_kinematics(x, T)) q.push_back(s.q_deg);
            return q;
          },
          py::arg("T"),
          "All joint solutions within the limits, array (k, 6) in degrees; joints with range > 360 deg "
          "give one row per in-range value q + k*360.")
      .def(
          "inverse_configurations",
          [](const Robot& x, const Pose& T) {
            std::vector<int> c;
            for (const auto& s : robot::inverse_kinematics(x, T)) c.push_back(s.configuration);
            return c;
          },
          py::arg("T"), "Configuration index (bit 0 arm back, bit 1 elbow, bit 2 hand flip) of each inverse() row.")
      .def("unreachable_reason", &robot::unreachable_reason, py::arg("T"),
           "'' when reachable, else 'workspace: ...' or 'joint limit: ...'.")
      .def(
          "jacobian", [](const Robot& x, const Joints& q) { return Eigen::MatrixXd(robot::geometric_jacobian(x, q)); },
          py::arg("q"), "Geometric Jacobian (6, 6): rows v (mm/rad), omega (rad/rad) in the base frame.")
      .def("configuration", &robot::configuration_of, py::arg("q"))
      .def("within_limits", [](const Robot& x, const Joints& q) { return robot::within_limits(x, q); }, py::arg("q"))
      .def("__repr__", [](const Robot& x) { return "<corticomap.robot.Robot " + x.name + ">"; });
  r.def("shipped_robots", &robot::shipped_robot_names, "Names of the robots in robots/.");
}

}  // namespace cm::py_bindings
