#pragma once
// Test helpers: a temporary folder, byte-exact file writing, and one coil pose whose axes are known
// in all three conventions (worked out by hand from the conventions' definitions):
//   SimNIBS:    x_S = (1, 0, 0), y_S = (0, -1, 0) (handle posterior), z_S = (0, 0, -1) (into the head)
//   Localite:   x_L = z_S = (0, 0, -1), y_L = -y_S = (0, 1, 0), z_L = x_S = (1, 0, 0)
//   Brainsight: x_B = -x_S = (-1, 0, 0), y_B = y_S = (0, -1, 0), z_B = -z_S = (0, 0, 1)
#include <Eigen/Dense>
#include <cstdio>
#include <string>

#include "support/temp_files.h"

namespace nav_test {

using cm::test::temp_dir;  // a fresh folder per call
inline std::string write_bytes(const std::string& name, const std::string& bytes) {
  return cm::test::write_temp(name, bytes);  // byte for byte (binary stream)
}

inline Eigen::Matrix4d pose(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z,
                            const Eigen::Vector3d& p) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 0) = x;
  T.block<3, 1>(0, 1) = y;
  T.block<3, 1>(0, 2) = z;
  T.block<3, 1>(0, 3) = p;
  return T;
}

inline Eigen::Matrix4d known_simnibs() { return pose({1, 0, 0}, {0, -1, 0}, {0, 0, -1}, {-35.5, -20.25, 62}); }
inline Eigen::Matrix4d known_localite() { return pose({0, 0, -1}, {0, 1, 0}, {1, 0, 0}, {-35.5, -20.25, 62}); }
inline Eigen::Matrix4d known_brainsight() { return pose({-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {-35.5, -20.25, 62}); }

// A rotated, right-handed pose with general numbers (for round trips).
inline Eigen::Matrix4d general_pose(double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& p) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.topRightCorner<3, 1>() = p;
  return T;
}

inline std::string matrix4d_attributes(const Eigen::Matrix4d& T) {
  std::string s;
  char buf[64];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buf, sizeof buf, " data%d%d=\"%+1.17f\"", r, c, T(r, c));
      s += buf;
    }
  return s;
}

}  // namespace nav_test
