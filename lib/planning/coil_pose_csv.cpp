#include "planning/coil_pose_csv.h"

#include "core/csv_table.h"
#include "core/input_error.h"
#include "core/validate.h"

namespace cm::planning {

CoilPoseRows read_coil_pose_csv(const std::string& path) {
  const CsvTable t = read_csv(path);
  static const char* names[12] = {"m00", "m01", "m02", "m03", "m10", "m11", "m12", "m13", "m20", "m21", "m22", "m23"};
  int col[12];
  for (int k = 0; k < 12; ++k) col[k] = t.require(names[k]);
  const int dist_col = t.find("head_distance");
  CoilPoseRows out;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    Pose T = Pose::Identity();
    for (int k = 0; k < 12; ++k) T(k / 4, k % 4) = t.rows[r][size_t(col[k])];
    require_rigid(T, located(path, t.lines[r], "coil pose"), 1e-6);
    out.poses.push_back(T);
    if (dist_col >= 0) out.head_distance_mm.push_back(t.rows[r][size_t(dist_col)]);
  }
  return out;
}

}  // namespace cm::planning
