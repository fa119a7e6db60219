#include "stats/centre_of_gravity.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "stats/prepared_responses.h"

namespace cm::stats {

CentreOfGravity centre_of_gravity(const PointsRef& vertices, const PointsRef& coil_centres,
                                  const std::vector<double>& y, ResponseKind kind, double no_response_value) {
  const Eigen::Index n = coil_centres.rows();
  if (static_cast<size_t>(n) != y.size())
    throw InputError("centre_of_gravity: " + std::to_string(n) + " coil centres but " + std::to_string(y.size()) +
                     " responses");
  const PreparedResponses r = prepare_responses(y);  // n >= 3, finite
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!coil_centres.row(i).allFinite())
      throw InputError("centre_of_gravity: coil centre of pulse " + std::to_string(i) + " is not finite");
    if (kind == ResponseKind::Amplitude && y[i] < 0)
      throw InputError("centre_of_gravity: pulse " + std::to_string(i) + " has a negative amplitude (" +
                       std::to_string(y[i]) + "); MEP amplitudes are >= 0");
  }
  CentreOfGravity c;
  c.map.assign(static_cast<size_t>(vertices.rows()), 0.0);
  if (r.constant) {
    c.constant_responses = true;
    return c;
  }
  // Eq. 4.18: y_max over the responding sites only; non-responders (>= no_response_value) carry
  // no weight.
  const bool threshold = kind == ResponseKind::Threshold;
  double y_max = -INFINITY;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!threshold || y[i] < no_response_value) {
      y_max = std::max(y_max, y[i]);
      ++c.n_responders;
    }
  double wsum = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (threshold && !(y[i] < no_response_value)) continue;
    const double w = threshold ? y_max - y[i] : y[i];
    c.point += w * coil_centres.row(i).transpose();
    wsum += w;
  }
  if (!(wsum > 0)) {  // threshold data: no responder, or all responders at one threshold
    c.point.setZero();
    c.constant_responses = true;
    return c;
  }
  c.point /= wsum;
  double dmin = INFINITY, dmax = -INFINITY;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    const double d = (vertices.row(v).transpose() - c.point).norm();
    c.map[v] = d;
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  }
  for (double& d : c.map) d = dmax > dmin ? (d - dmin) / (dmax - dmin) : 0.0;
  return c;
}

}  // namespace cm::stats
