#pragma once
// Centre of gravity map ([Matthaeus2008] Eq. 4.15, §4.3.5): the response-weighted mean of the coil centres,
//   p_cog = sum_i w_i p_i / sum_i w_i,
// and per vertex the normalised distance (|v - p_cog| - d_min) / (d_max - d_min): the nearest
// vertex maps to 0, the farthest to 1, so the CoG hotspot is the minimum (hotspot_is_maximum).
// Weights: amplitude w_i = y_i (MEPs, must be >= 0). Threshold data (stimulator output for a
// 1 mV MEP, %MSO), Eq. 4.18: the responding sites are those with y_i < no_response_value (sites
// coded at or above it, [Matthaeus2008] 111 %, evoked no MEP even at full output); y_max is the largest
// threshold among the responders and the sums run over the responders only, w_i = y_max - y_i
// (non-responders get no weight, the weakest responder weight 0).
// Inputs in mm (vertices N x 3, coil centres n x 3, same frame); unlike the other statistics CoG
// does not use the field.
#include <vector>

#include <Eigen/Dense>

#include "core/point_matrix.h"
#include "stats/statistic.h"

namespace cm::stats {

struct CentreOfGravity {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // p_cog, mm
  std::vector<double> map;                          // per vertex, [0, 1]
  bool constant_responses = false;                  // all weights equal: map of zeros, warn
  int n_responders = 0;                             // sites with a weight term (threshold: y < no-response)
};

// The no-response code of threshold data ([Matthaeus2008] §4.5.3.2: 111 % of the stimulator output).
constexpr double kDefaultNoResponseValue = 111.0;

// Throws cm::InputError for mismatched sizes, fewer than 3 pulses, non-finite values or negative
// amplitudes (naming the pulse). Threshold data where no site or all responders share one
// threshold give constant_responses (the weights of Eq. 4.18 all vanish).
CentreOfGravity centre_of_gravity(const PointsRef& vertices, const PointsRef& coil_centres,
                                  const std::vector<double>& y, ResponseKind kind = ResponseKind::Amplitude,
                                  double no_response_value = kDefaultNoResponseValue);

}  // namespace cm::stats
