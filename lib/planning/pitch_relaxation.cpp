#include "planning/pitch_relaxation.h"

#include <algorithm>
#include <cmath>

namespace cm::planning {

std::vector<double> pitch_candidates(const PitchRelaxation& r, double head_distance_mm) {
  std::vector<double> out = {0.0};
  if (!(r.step_deg > 0)) return out;
  const double f =
      r.full_range_distance_mm > 0 ? std::clamp(head_distance_mm / r.full_range_distance_mm, 0.0, 1.0) : 1.0;
  const double lo = r.min_deg * f, hi = r.max_deg * f, eps = 1e-9;
  const int n = static_cast<int>(std::floor((r.max_deg - r.min_deg) / r.step_deg + eps));
  for (int k = 0; k <= n; ++k) {
    const double a = r.min_deg + k * r.step_deg;
    if (std::abs(a) > eps && a >= lo - eps && a <= hi + eps) out.push_back(a);
  }
  return out;
}

Pose relax_pitch(const Pose& coil_pose, double pitch_deg) {
  Pose R = Pose::Identity();
  R.topLeftCorner<3, 3>() = Eigen::AngleAxisd(pitch_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return coil_pose * R;
}

}  // namespace cm::planning
