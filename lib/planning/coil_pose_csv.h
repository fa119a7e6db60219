#pragma once
// Coil poses for path planning from a CSV file (`corticomap plan path --poses`): columns m00..m03,
// m10..m13, m20..m23 (the top three rows of ^R T_C, row-major, mm), optional head_distance (mm);
// other columns are ignored. Throws InputError naming the file and line for a missing column, a
// bad number or a pose that is not rigid (core/validate.h's require_rigid, tolerance 1e-6).
#include <string>
#include <vector>

#include "core/rigid_transform.h"

namespace cm::planning {

struct CoilPoseRows {
  std::vector<Pose> poses;
  std::vector<double> head_distance_mm;  // empty without the column
};

CoilPoseRows read_coil_pose_csv(const std::string& path);

}  // namespace cm::planning
