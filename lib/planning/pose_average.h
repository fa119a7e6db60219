#pragma once
// Running average of tracked poses in a ring buffer ([Matthaeus2008] Sec. 3.4.4.3): mean translation, and the
// rotation average of Markley et al. 2007 ("Averaging quaternions", J. Guid. Control Dyn. 30(4)):
// the unit eigenvector of the largest eigenvalue of sum_i q_i q_i^T, which minimises the sum of
// squared Frobenius distances to the rotations and is insensitive to the quaternion signs.
#include <string>
#include <vector>

#include "core/rigid_transform.h"

namespace cm::planning {

// Markley's average of rotations (all weights 1). Throws InputError when there are none or one is
// not finite.
Eigen::Matrix3d average_rotation(const std::vector<Eigen::Matrix3d>& rotations);

// Mean translation and Markley rotation of the poses (each rigid, see require_rigid). Throws
// InputError naming `what` when there are none or one is not a rigid transform.
Pose average_pose(const std::vector<Pose>& poses, const std::string& what = "poses");

class PoseAverage {
 public:
  explicit PoseAverage(size_t window);  // window >= 1 readings
  void add(const Pose& pose);
  size_t size() const { return count_; }
  bool full() const { return count_ == buffer_.size(); }
  Pose mean() const;  // of the last min(size, window) readings; identity when empty
  void clear() {
    count_ = 0;
    next_ = 0;
  }

 private:
  std::vector<Pose> buffer_;
  size_t count_ = 0, next_ = 0;
};

}  // namespace cm::planning
