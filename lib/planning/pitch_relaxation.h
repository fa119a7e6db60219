#pragma once
// Trajectory relaxation by pitch, [Matthaeus2008] Eq. (3.26): Gamma^{i,alpha} = Gamma^i Rot_y(alpha) with
// [Matthaeus2008]'s y axis, which footnote 10 defines as "perpendicular to the handle direction and the coil's
// surface": in the package coil frame (+y = handle) that is the coil's +x axis, so here
// Gamma^{i,alpha} = Gamma^i Rot_x(alpha). Sign as in [Matthaeus2008] (Sec. 3.4.3.6): alpha > 0 brings the
// handle end closer to the head (+y tips towards +z, into the head), alpha < 0 the front rim. And the
// range restriction of Sec. 3.4.3.6: alpha = 0 at the head surface, the full range [min, max] from
// full_range_distance_mm on, linear in between. Angles in degrees, distances in mm.
#include <vector>

#include "core/option_table.h"
#include "core/rigid_transform.h"

namespace cm::planning {

struct PitchRelaxation {
  double min_deg = -60, max_deg = 30, step_deg = 10;  // [Matthaeus2008] example: -60..30 in 10 deg steps (A = 10)
  double full_range_distance_mm = 50;                 // distance from the head at which the whole range is allowed
};
inline auto options(const PitchRelaxation*) {
  using R = PitchRelaxation;
  return option_table<R>("PitchRelaxation", option("pitch_min", &R::min_deg, "least relaxation pitch (deg)"),
                         option("pitch_max", &R::max_deg, "largest relaxation pitch (deg)"),
                         option("pitch_step", &R::step_deg, "relaxation pitch step (deg)"),
                         option("full_range_distance", &R::full_range_distance_mm,
                                "head distance (mm) from which the whole pitch range is allowed"));
}

// Candidate pitch angles for a pose whose coil centre is head_distance_mm from the head surface:
// the grid min, min + step, ..., max restricted to [min, max] * clamp(distance / full, 0, 1); always
// contains 0, listed first.
std::vector<double> pitch_candidates(const PitchRelaxation& r, double head_distance_mm);

// Eq. (3.26): the coil pose rotated about its own x axis (across the handle) by pitch_deg; > 0 lowers
// the handle end towards the head and raises the front rim.
Pose relax_pitch(const Pose& coil_pose, double pitch_deg);

}  // namespace cm::planning
