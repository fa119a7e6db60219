#pragma once
// Collision of the coil casing and its handle with the head (issue 7, issue 12; [Matthaeus2008] Sec. 3.4.3.6
// keeps the coil off the head by restricting the pitch, this checks the result). Coil frame
// (SimNIBS: +z into the head, +y towards the handle, windings at z <= 0):
//  - casing: a box x in [x_min, x_max], y in [y_min, y_max], z in [z_min, z_max], by default a
//    figure-of-eight's wings +-80 x +-45 mm and 20 mm thick behind the head-facing surface (z in
//    [-20, 0]);
//  - handle: a box x in [handle_x_min, handle_x_max], y in [y_max, y_max + handle_length_mm],
//    z in [handle_z_min, handle_z_max], by default 40 mm wide, 160 mm long, z in [-35, -5] (a
//    MagStim/MagVenture-like handle leaving the casing backwards; handle_length_mm = 0: none).
// The boxes' surfaces are sampled on a lattice of at most sample_spacing_mm (faces, edges, corners)
// and every sample's signed distance to the head is taken (HeadSurface::signed_distance). A pose
// collides when a sample is deeper inside the head than contact_tolerance_mm (default 1 mm: a coil
// placed at d_C = 0 touches the scalp at its origin); the penetration depth is the deepest sample's
// depth. A convex head surface of radius >= R can poke between samples by at most spacing^2 / (4 R)
// undetected (0.125 mm for 5 mm, 50 mm). Units mm; poses ^I T_C in the head mesh's frame.
#include <string>
#include <vector>

#include "core/describe.h"
#include "core/rigid_transform.h"
#include "headsurface/head_surface.h"

namespace cm::planning {

struct CoilCasing {
  double x_min = -80, x_max = 80, y_min = -45, y_max = 45, z_min = -20, z_max = 0;
  double sample_spacing_mm = 5;
  double contact_tolerance_mm = 1;
  double handle_length_mm = 160;
  double handle_x_min = -20, handle_x_max = 20, handle_z_min = -35, handle_z_max = -5;
};

// The casing's and handle's surface samples in the coil frame (rows, mm); part[i] = 0 casing, 1 handle.
struct CasingSamples {
  PointMatrix points;
  std::vector<int> part;
};
CasingSamples casing_part_samples(const CoilCasing& casing);
// All samples (casing first, then handle).
PointMatrix casing_samples(const CoilCasing& casing);
const char* casing_part_name(int part);  // "casing", "handle"

struct PoseClearance {
  double clearance_mm = 0;                  // smallest signed distance of a sample (negative: inside the head)
  Eigen::Vector3d closest_sample{0, 0, 0};  // image coordinates
  bool collides = false;
  double penetration_mm = 0;  // max(0, -clearance)
  std::string part;           // of the closest sample: "casing" or "handle"
};

PoseClearance casing_clearance(const headsurface::HeadSurface& head, const Pose& coil_pose, const CoilCasing& casing);

struct PathCollision {
  int first_colliding_pose = -1;
  double penetration_mm = 0;
  std::string part;  // of the first colliding pose
  std::vector<double> clearance_mm;
};
CM_DESCRIBE(PathCollision, "casing check along coil poses",
            (first_colliding_pose, "index into the poses, -1: none collides"),
            (penetration_mm, "of the first colliding pose"),
            (clearance_mm, "per pose, the smallest sample signed distance (mm)"))

// Checks every pose in order; pose indices in messages count from 0 as given.
PathCollision check_path_collision(const headsurface::HeadSurface& head, const std::vector<Pose>& coil_poses,
                                   const CoilCasing& casing = {});

}  // namespace cm::planning
