#pragma once
// Tangential coil target poses, [Matthaeus2008] Sec. 3.4.1. Input: a marked point (on the head or inside it,
// image coordinates = the head mesh's frame, mm), the coil distance d_C (mm), the yaw gamma (deg)
// and shifts along the coil's x and y axes (mm). Output: ^I T_C, the coil frame in image
// coordinates (SimNIBS coil frame: origin at the centre of the head-facing surface, +z into the
// head, +y towards the handle).
//  - p: the head-surface point closest to the marked point;
//  - n: the outward surface normal from p's neighbourhood (HeadSurface::normal, radius r);
//  - coil +z = -n (anti-parallel to the normal);
//  - N: the coronal-plane normal (the anterior direction, default +y of RAS image coordinates);
//    N_par = N - (N.n) n normalised (its projection onto the tangent plane T_pS);
//  - gamma = 0: coil +y (the handle axis) along -N_par, i.e. the handle points backwards ([Matthaeus2008]
//    Sec. 3.4.1: "a rotation angle of 0 deg normally means that the coil handle points backwards";
//    [Matthaeus2008]'s front axis C_x = -y aligns with N_par). Coil +x = y x z. Positive gamma turns the
//    coil about its +z (into the head) by the right-hand rule: seen from outside the head, looking
//    at the back of the coil, the handle turns clockwise. R = [x0 y0 z] Rot_z(gamma). For the left
//    M1 (C3) "handle 45 deg to the midline, backwards and laterally" is gamma = +45; for the right
//    M1 (C4) it is gamma = -45 (docs/planning.md, "Conventions");
//  - origin = p + d_C n + shift_x x + shift_y y (d_C outside the scalp, shifts after the yaw).
// Where N is (within 1e-3) parallel to n (forehead, occiput) N_par is undefined and the superior
// direction S (default +z) is projected instead, signed to continue N_par from the neighbourhood:
// N_par = -S_par on the forehead (n.N > 0: the handle points up), +S_par on the occiput (handle down).
#include <Eigen/Core>

#include "core/describe.h"
#include "core/option_table.h"
#include "core/rigid_transform.h"
#include "headsurface/head_surface.h"

namespace cm::planning {

struct TargetSpec {
  Eigen::Vector3d point{0, 0, 0};  // marked point, image coordinates (mm)
  double distance_mm = 0;          // d_C
  double yaw_deg = 0;              // gamma
  double shift_x_mm = 0, shift_y_mm = 0;
};
// Its options but the point (the CLI's --point / --target-point).
inline auto options(const TargetSpec*) {
  using S = TargetSpec;
  return option_table<S>(
      "TargetSpec", option("distance", &S::distance_mm, "coil distance d_C from the scalp (mm)"),
      option("yaw", &S::yaw_deg, "yaw gamma (deg; 0: handle along the projected anterior direction)"),
      option("shift_x", &S::shift_x_mm, "shift along the coil x axis (mm)"),
      option("shift_y", &S::shift_y_mm, "shift along the coil y axis (mm)"));
}

struct TargetFrame {
  Eigen::Vector3d anterior{0, 1, 0};  // N, the coronal-plane normal in image coordinates
  Eigen::Vector3d superior{0, 0, 1};  // used where N is normal to the surface
  double normal_radius_mm = 10;       // neighbourhood for the surface normal
};
inline auto options(const TargetFrame*) {
  using F = TargetFrame;
  return option_table<F>(
      "TargetFrame",
      option("anterior", &F::anterior,
             "coronal-plane normal N in image coordinates; gamma = 0 puts the coil's +y (handle) along N projected "
             "onto the tangent plane, positive gamma turns about the coil's +z (into the head)"),
      option("superior", &F::superior, "projected instead where N is normal to the surface"),
      option("normal_radius", &F::normal_radius_mm, "neighbourhood radius of the surface normal (mm)"));
}

struct CoilTarget {
  Pose pose = Pose::Identity();
  Eigen::Vector3d surface_point{0, 0, 0};
  Eigen::Vector3d normal{0, 0, 0};
  Eigen::Vector3d yaw_reference{0, 0, 0};
};
CM_DESCRIBE(CoilTarget, "a tangential coil pose on the head ([Matthaeus2008] Sec. 3.4.1)", (pose, "^I T_C (4, 4)"),
            (surface_point, "p (mm)"), (normal, "n, outward"),
            (yaw_reference, "N_par: the coil front at gamma = 0 (the handle is -N_par)"))

// The tangential pose at surface point p with outward normal n (p need not be the closest point).
CoilTarget tangential_pose(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const TargetSpec& spec,
                           const TargetFrame& frame = {});

// Sec. 3.4.1 in full: the closest head point to spec.point, its neighbourhood normal, then tangential_pose.
// Throws InputError for a non-finite point, a normal radius <= 0, or a zero or non-finite anterior or
// superior direction.
CoilTarget coil_target(const headsurface::HeadSurface& head, const TargetSpec& spec, const TargetFrame& frame = {});

// The yaw (deg, in (-180, 180]) of a coil pose whose +z is anti-parallel to n, measured as above.
double yaw_of(const Pose& coil_pose, const Eigen::Vector3d& n, const TargetFrame& frame = {});

}  // namespace cm::planning
