#include "navigator/coil_axes.h"

namespace cm::navigator {
namespace {

Eigen::Matrix4d localite_flip() {
  Eigen::Matrix4d F = Eigen::Matrix4d::Zero();
  F(0, 2) = 1;
  F(1, 1) = -1;
  F(2, 0) = 1;
  F(3, 3) = 1;
  return F;
}

Eigen::Matrix4d brainsight_flip() { return Eigen::Vector4d(-1, 1, -1, 1).asDiagonal(); }

}  // namespace

Eigen::Matrix4d localite_to_simnibs(const Eigen::Matrix4d& localite_pose) { return localite_pose * localite_flip(); }
Eigen::Matrix4d simnibs_to_localite(const Eigen::Matrix4d& simnibs_pose) { return simnibs_pose * localite_flip(); }
Eigen::Matrix4d brainsight_to_simnibs(const Eigen::Matrix4d& brainsight_pose) {
  return brainsight_pose * brainsight_flip();
}
Eigen::Matrix4d simnibs_to_brainsight(const Eigen::Matrix4d& simnibs_pose) { return simnibs_pose * brainsight_flip(); }
Eigen::Matrix4d lps_ras_flip(const Eigen::Matrix4d& pose) {
  return Eigen::Matrix4d(Eigen::Vector4d(-1, -1, 1, 1).asDiagonal()) * pose;
}

}  // namespace cm::navigator
