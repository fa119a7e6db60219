#pragma once
// Everything the planner may command, checked against the head (issue 12; [Matthaeus2008] Sec. 3.4.3.6,
// Sec. 6.4.1.2 on tool-joint collisions): the coil casing and its handle (coil_collision.h) at a
// coil pose, the robot's links as capsules (robot/link_geometry.h, radii Robot::link_radii_mm) at a
// joint vector, and the robot's joint-interpolated move between two joint vectors
// q(s) = q_a + s (q_b - q_a), s in [0, 1] (how [Matthaeus2008]'s robots move between interpolation poses,
// Sec. 3.4.3.1), sampled through forward kinematics so that between consecutive samples the coil
// centre, every casing/handle point (bounded by the rotation angle times the largest sample radius)
// and every link end moves at most max_step_mm, and the coil turns at most max_step_deg.
// The head is in image coordinates; image_from_robot = (^R T_I)^-1 maps the robot base to it;
// flange_to_coil = ^E T_C. Collision: a casing/handle sample deeper than casing.contact_tolerance_mm,
// or a capsule surface less than link_clearance_mm outside the head (the axis sampled every
// link_sample_mm; the capsule is covered by balls of radius sqrt(r^2 + (s/2)^2) around the samples).
// Fast and exact for the sample set: samples are grouped into 20 mm cells split into 10 mm sub-cells;
// a cell's centre signed distance minus its radius bounds every member (the signed distance is
// 1-Lipschitz), so only (sub-)cells that may reach the tolerance are opened. Motion samples are
// visited in bisection order (s = 0, 1, 1/2, 1/4, 3/4, ...) so that a collision is found early, and a
// sample whose points are all d mm clear of a collision clears its floor(d / max_step_mm) neighbours
// (each point moves <= max_step_mm per sample), so a move far from the head costs a few FK samples.
// Units mm, degrees.
#include <string>

#include "core/option_table.h"
#include "core/rigid_transform.h"
#include "headsurface/head_surface.h"
#include "planning/coil_collision.h"
#include "robot/robot_model.h"

namespace cm::planning {

struct CollisionModel {
  CoilCasing casing;                         // casing + handle
  bool check_links = true;                   // robot links as capsules (needs Robot::link_radii_mm)
  double link_clearance_mm = 0;              // capsule surface must stay at least this far outside
  double link_sample_mm = 10;                // sampling along each link axis
  double max_step_mm = 1, max_step_deg = 1;  // motion sampling
  void validate() const;  // InputError for steps or sampling <= 0, a non-finite clearance, a bad casing
};
inline auto options(const CollisionModel*) {
  using M = CollisionModel;
  return option_table<M>(
      "CollisionModel", nest(&M::casing),
      option("max_step", "with a robot: motion sampling, most mm,deg any coil point moves between checked samples",
             &M::max_step_mm, &M::max_step_deg),
      option("check_links", &M::check_links,
             "check the robot links (capsules of robots/*.json link_radii_mm; with a robot)")
          .cli("no-link-check"));
}

struct Contact {
  bool collides = false;
  std::string part;                // "casing", "handle", "link 1" ... "link 5"
  double depth_mm = 0;             // how far inside the head (casing: beyond the surface; link: capsule surface)
  Eigen::Vector3d point{0, 0, 0};  // image coordinates
  double s = -1;                   // motion parameter of the colliding sample (motion checks)
  std::string describe() const;    // "handle 3.2 mm inside the head" / "clear"
};

class CollisionChecker {
 public:
  CollisionChecker(const headsurface::HeadSurface& head, const CollisionModel& model,
                   const robot::Robot* robot = nullptr, const Pose& image_from_robot = Pose::Identity(),
                   const Pose& flange_to_coil = Pose::Identity());

  // Casing and handle at a coil pose in image coordinates.
  Contact coil_pose(const Pose& image_coil) const;
  // Casing, handle and (when modelled) links at joints q (the coil via FK and flange_to_coil).
  Contact joints(const robot::Joints& q_deg, bool include_coil = true) const;
  // The joint-interpolated move from a to b (end points included); samples: how many were checked.
  Contact motion(const robot::Joints& a_deg, const robot::Joints& b_deg, int* samples = nullptr) const;
  // The s values of the sampling of `motion` (0 ... 1).
  std::vector<double> motion_samples(const robot::Joints& a_deg, const robot::Joints& b_deg) const;

  const CollisionModel& model() const { return model_; }
  const Pose& image_from_robot() const { return image_from_robot_; }
  void set_image_from_robot(const Pose& image_from_robot) { image_from_robot_ = image_from_robot; }

 private:
  struct Cell {  // a 20 mm cell of samples, split into 10 mm sub-cells
    Eigen::Vector3d centre;
    double radius;
    std::vector<Cell> sub;
    std::vector<int> members;  // leaf cells only
  };
  // slack: a lower bound of how far (mm) every checked point is from a collision (negative: none known)
  void check_cell(const Cell& c, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double& deepest, Contact& out,
                  double& slack) const;
  Contact coil_pose(const Pose& image_coil, double& slack) const;
  Contact joints(const robot::Joints& q_deg, bool include_coil, double& slack) const;
  const headsurface::HeadSurface& head_;
  CollisionModel model_;
  const robot::Robot* robot_;
  Pose image_from_robot_, flange_to_coil_;
  CasingSamples samples_;
  std::vector<Cell> cells_;
  double max_radius_ = 0;  // largest sample distance from the coil origin
  bool links_ = false;
};

}  // namespace cm::planning
