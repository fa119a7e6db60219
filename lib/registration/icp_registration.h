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

#include "core/describe.h"
#include "core/option_table.h"
#include "core/point_matrix.h"
#include "registration/surface_closest_point.h"

namespace cm::registration {

struct LandmarkTransform {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  Eigen::VectorXd residuals;
  double fre_rms = 0;
  std::vector<std::string> names;
};
CM_DESCRIBE(LandmarkTransform, "^I T_H from landmark pairs, minimising sum |image_i - T head_i|^2 (Horn)", (T),
            (residuals, "|image_i - T head_i| per landmark, mm"),
            (fre_rms, "RMS of the residuals (fiducial registration error), mm"),
            (names, "of the landmarks, for reports (empty: '1', '2', ...)"))

// Throws InputError for fewer than 3 landmarks, different counts, collinear landmarks, or names
// (optional, for reports) that are not one per landmark.
LandmarkTransform landmark_transform(const PointsRef& head, const PointsRef& image,
                                     const std::vector<std::string>& names = {});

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
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  std::vector<char> inlier;
  Eigen::VectorXd distance;
  int iterations = 0;
  int rounds = 0;
  int outliers = 0;
  double rms = 0, mean = 0, max = 0;
};
CM_DESCRIBE(IcpResult, "point-to-point ICP with 3 x RMS outlier deletion", (T, "^I T_H"),
            (inlier, numbers(&IcpResult::inlier), "(N,) bool: True when kept, False when deleted as an outlier"),
            (distance, "(N,) distance of T p to the surface after the last run, mm"),
            (iterations, "ICP iterations over all runs"), (rounds, "ICP runs"), (outliers, "deleted points"),
            (rms, "of the distances of the kept points, mm"), (mean, "mm"), (max, "mm"))

// ICP from `start`; points (N x 3, head frame) must be at least 3 and finite, start rigid, the
// options' factor and tolerance > 0 and their counts >= 1 (else InputError).
IcpResult icp(const SurfaceClosestPoint& surface, const PointsRef& points, const Eigen::Matrix4d& start,
              const IcpOptions& options = {});

struct HeadRegistration {
  LandmarkTransform landmarks;
  IcpResult icp;
};
CM_DESCRIBE(HeadRegistration, "CLI `register`: landmark transform, then ICP", (landmarks, "the LandmarkTransform"),
            (icp, "the IcpResult"))

// landmark_transform(head_landmarks, image_landmarks, landmark_names), then icp from it.
HeadRegistration register_head(const SurfaceClosestPoint& surface, const PointsRef& points,
                               const PointsRef& head_landmarks, const PointsRef& image_landmarks,
                               const IcpOptions& options = {}, const std::vector<std::string>& landmark_names = {});

// |T head_i - image_i| per target (mm): the target registration error when both are true positions.
// Throws InputError when T is not rigid or the counts differ.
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
