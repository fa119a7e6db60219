#include "planning/pose_average.h"

#include <stdexcept>

#include "core/input_error.h"
#include "core/validate.h"

namespace cm::planning {

Eigen::Matrix3d average_rotation(const std::vector<Eigen::Matrix3d>& rotations) {
  if (rotations.empty()) throw InputError("average_rotation: no rotations to average");
  for (size_t i = 0; i < rotations.size(); ++i) require_finite(rotations[i], "rotations[" + std::to_string(i) + "]");
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (const auto& R : rotations) {
    const Eigen::Quaterniond q(R);
    const Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
    M += v * v.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(M);
  const Eigen::Vector4d v = es.eigenvectors().col(3);  // eigenvalues ascending
  return Eigen::Quaterniond(v[0], v[1], v[2], v[3]).normalized().toRotationMatrix();
}

Pose average_pose(const std::vector<Pose>& poses, const std::string& what) {
  if (poses.empty()) throw InputError(what + ": no poses to average (expected at least one 4x4 pose)");
  PoseAverage a(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    require_rigid(poses[i], what + "[" + std::to_string(i) + "]");
    a.add(poses[i]);
  }
  return a.mean();
}

PoseAverage::PoseAverage(size_t window) : buffer_(window) {
  if (window == 0) throw std::invalid_argument("PoseAverage: window must be at least 1");
}

void PoseAverage::add(const Pose& pose) {
  buffer_[next_] = pose;
  next_ = (next_ + 1) % buffer_.size();
  if (count_ < buffer_.size()) ++count_;
}

Pose PoseAverage::mean() const {
  Pose out = Pose::Identity();
  if (count_ == 0) return out;
  std::vector<Eigen::Matrix3d> rs;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < count_; ++i) {
    t += buffer_[i].topRightCorner<3, 1>();
    rs.push_back(buffer_[i].topLeftCorner<3, 3>());
  }
  out.topLeftCorner<3, 3>() = average_rotation(rs);
  out.topRightCorner<3, 1>() = t / static_cast<double>(count_);
  return out;
}

}  // namespace cm::planning
