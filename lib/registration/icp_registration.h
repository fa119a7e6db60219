#pragma once
// Two-step head registration, [Matthaeus2008] §3.3.3: a landmark transform (Horn's closed form, [Horn1987]) as
// start value for point-to-point ICP ([BeslMcKay1992]) of digitised scalp points to the virtual head surface;
// then every point farther than 3 x the RMS distance of the remaining points is deleted and ICP is
// re-run, until no outlier is left.
// Frames: points and head landmarks in head-marker coordinates H, surface and image landmarks in
// image coordinates I; every returned transform is ^I T_H (mm).
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/option_table.h"
#include "core/point_matrix.h"
#include "registration/surface_closest_point.h"

namespace cm::registration {

// ^I T_H minimising sum |image_i - T head_i|^2 (Horn) and its fiducial registration error.
struct LandmarkTransform {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  Eigen::VectorXd residuals;       // |image_i - T head_i| per landmark, mm
  double fre_rms = 0;              // RMS of the residuals (FRE), mm
  std::vector<std::string> names;  // of the landmarks, for reports (empty: "1", "2", ...)
};

// Throws InputError for fewer than 3 landmarks, different counts, or collinear landmarks.
LandmarkTransform landmark_transform(const PointsRef& head, const PointsRef& image);

struct IcpOptions {
  int max_iterations = 500;     // per ICP run
  double tolerance = 1e-4;      // mm: a run stops when an update moves no point by more than this
  bool reject_outliers = true;  // the 3 x RMS deletion loop
  double outlier_factor = 3.0;  // [Matthaeus2008]: three times the RMS distance
  int max_rounds = 100;         // ICP runs at most (1 + deletion rounds)
};
inline auto options(const IcpOptions*) {
  using O = IcpOptions;
  return option_table<O>("IcpOptions",
                         option("reject_outliers", &O::reject_outliers,
                                "delete outliers beyond outlier-factor x RMS and rerun ICP until none is left")
                             .cli("no-outlier-deletion"),
                         option("outlier_factor", &O::outlier_factor, "delete points farther than this x RMS"),
                         option("tolerance", &O::tolerance, "ICP stops when no point moves more (mm)"),
                         option("max_iterations", &O::max_iterations, "ICP iterations per run"),
                         option("max_rounds", &O::max_rounds, "ICP runs at most (1 + deletion rounds)").cli(""));
}

struct IcpResult {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();  // ^I T_H
  std::vector<char> inlier;                         // per input point: 1 when kept, 0 when deleted as an outlier
  Eigen::VectorXd distance;           // per input point: distance of T p to the surface after the last run, mm
  int iterations = 0;                 // ICP iterations over all runs
  int rounds = 0;                     // ICP runs
  int outliers = 0;                   // deleted points
  double rms = 0, mean = 0, max = 0;  // distances of the kept points, mm
};

// ICP from `start`; points (N x 3, head frame) must be non-empty (else InputError).
IcpResult icp(const SurfaceClosestPoint& surface, const PointsRef& points, const Eigen::Matrix4d& start,
              const IcpOptions& options = {});

struct HeadRegistration {
  LandmarkTransform landmarks;
  IcpResult icp;
};

// landmark_transform(head_landmarks, image_landmarks), then icp from it.
HeadRegistration register_head(const SurfaceClosestPoint& surface, const PointsRef& points,
                               const PointsRef& head_landmarks, const PointsRef& image_landmarks,
                               const IcpOptions& options = {});

// |T head_i - image_i| per target (mm): the target registration error when both are true positions.
Eigen::VectorXd target_errors(const Eigen::Matrix4d& T, const PointsRef& head, const PointsRef& image);

// The one JSON form of each result (CLI `register`, Python to_dict()); mm.
//   IcpResult: T_image_from_head, points, inliers, outliers, outlier_indices (0-based),
//              inlier_rms_mm, inlier_mean_mm, inlier_max_mm, distance_mm (per point), iterations, rounds
//   LandmarkTransform: landmark_transform, landmark_fre_rms_mm, landmark_residuals_mm {name: mm}
//   HeadRegistration: both of the above in one object.
void to_json(nlohmann::json& j, const IcpResult& r);
void to_json(nlohmann::json& j, const LandmarkTransform& r);
void to_json(nlohmann::json& j, const HeadRegistration& r);

}  // namespace cm::registration
