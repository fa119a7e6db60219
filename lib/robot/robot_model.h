#pragma once
// A 6R industrial arm with an ortho-parallel base and a spherical wrist in the OPW
// parameterisation (Brandstoetter, Angerer, Hofbaur 2014, "An analytical solution of the inverse
// kinematics problem of industrial serial manipulators with an ortho-parallel basis and a
// spherical wrist"): link lengths a1, a2, b, c1..c4 (mm), joint offsets (deg) and sign corrections
// that map the controller's joint values q onto the model angles theta = sign * q - offset.
// Joint limits in the controller's degrees; a joint whose range exceeds 360 deg can reach one
// pose angle at q and q +- 360 deg ([Matthaeus2008] Sec. 3.2.3, the k * 360 deg rule).
#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "core/describe.h"

namespace cm::robot {

using Joints = Eigen::Matrix<double, 6, 1>;  // controller joint values, degrees

struct OpwParameters {
  double a1 = 0, a2 = 0, b = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;
  std::array<double, 6> offsets_deg{};
  std::array<int, 6> signs{1, 1, 1, 1, 1, 1};
};
CM_DESCRIBE(OpwParameters, "OPW link lengths (mm) and joint offsets", (a1), (a2), (b), (c1), (c2), (c3), (c4),
            (offsets_deg, "theta = sign * q - offset"), (signs, "+1 or -1"))

struct Robot {
  std::string name;
  std::string source;
  OpwParameters opw;
  Joints lower_deg = Joints::Constant(-180);
  Joints upper_deg = Joints::Constant(180);
  // Capsule radii of the 5 links of link_segments (robot/link_geometry.h), mm; empty: links are not
  // modelled (JSON "link_radii_mm"). Joint speed and acceleration limits at 100 % (deg/s, deg/s^2;
  // JSON "max_joint_speed_deg_s", "max_joint_acceleration_deg_s2"; zero: unknown).
  std::vector<double> link_radii_mm;
  Joints max_speed_deg_s = Joints::Zero();
  Joints max_acceleration_deg_s2 = Joints::Zero();

  // A shipped robot by name (robots/<name>.json) or a JSON file path; throws InputError naming the
  // file and field when the definition is malformed, or listing the shipped names when unknown.
  static Robot load(const std::string& name_or_path);
};
CM_DESCRIBE(Robot, "an OPW arm", (name), (source, "where the parameters come from (shipped JSON names it)"),
            (lower_deg, "joint limits"), (upper_deg, "joint limits"), (opw, "OpwParameters"))

// Parses a robot definition (format of robots/*.json; path is used in messages).
Robot parse_robot_json(const std::string& text, const std::string& path);

// The folder of shipped robot definitions: robots/ in the data directory (core/data_dir.h).
std::string robots_directory();

// Names of the shipped robots (file stems in robots_directory()), sorted.
std::vector<std::string> shipped_robot_names();

// True when every joint lies within its limits (tolerance in degrees).
bool within_limits(const Robot& robot, const Joints& q_deg, double tolerance_deg = 1e-9);

// Model angles theta (radians) of controller joints q (degrees), and back.
Eigen::Matrix<double, 6, 1> model_angles(const OpwParameters& p, const Joints& q_deg);
Joints controller_joints(const OpwParameters& p, const Eigen::Matrix<double, 6, 1>& theta_rad);

}  // namespace cm::robot
