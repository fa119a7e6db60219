#include "calibration/convergence.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"

namespace cm::calibration {
namespace {

double value(const ConvergenceRow& r, const std::string& which) {
  if (which == "e_t") return r.errors.e_t;
  if (which == "theta_t") return r.errors.theta_t;
  throw InputError("convergence: unknown error '" + which + "' (expected e_t or theta_t)");
}

}  // namespace

std::vector<ConvergenceRow> convergence_run(const CalibrationData& data, const std::string& method, size_t n_min,
                                            size_t n_max, RowRange test, bool use_raw) {
  if (n_min < 3 || n_max < n_min)
    throw InputError("convergence: need 3 <= n_min <= n_max, got " + std::to_string(n_min) + ".." +
                     std::to_string(n_max));
  if (n_max >= test.first)
    throw InputError("convergence: training rows 1.." + std::to_string(n_max) + " overlap the test rows " +
                     std::to_string(test.first) + ":" + std::to_string(test.last));
  if (test.last > data.size() || test.first < 1)
    throw_input_error(data.path, 0,
                      "test rows " + std::to_string(test.first) + ":" + std::to_string(test.last) +
                          " but the data has " + std::to_string(data.size()) + " rows");
  const CalibrationData testing = select_rows(data, test);
  std::vector<ConvergenceRow> rows;
  for (size_t n = n_min; n <= n_max; ++n) {
    ConvergenceRow row;
    row.n = n;
    row.errors = evaluate(calibrate(select_rows(data, {1, n}), method), testing, use_raw);
    rows.push_back(row);
  }
  return rows;
}

std::vector<ConvergenceStat> convergence_statistics(const std::vector<ConvergenceRow>& rows, const std::string& which) {
  if (rows.empty()) return {};
  std::vector<size_t> order(rows.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return value(rows[a], which) < value(rows[b], which); });
  const char* labels[] = {"min", "25th", "median", "75th", "max"};
  const double p[] = {0, 0.25, 0.5, 0.75, 1};
  std::vector<ConvergenceStat> out;
  for (int k = 0; k < 5; ++k) {
    const size_t idx = static_cast<size_t>(std::lround(p[k] * static_cast<double>(rows.size() - 1)));
    out.push_back({labels[k], rows[order[idx]]});
  }
  return out;
}

ConvergenceThreshold convergence_threshold(const std::vector<ConvergenceRow>& rows, const std::string& which,
                                           double threshold) {
  ConvergenceThreshold t;
  t.threshold = threshold;
  for (const auto& r : rows)
    if (value(r, which) < threshold) {
      t.first_n = static_cast<long>(r.n);
      break;
    }
  for (size_t i = rows.size(); i-- > 0;) {
    if (value(rows[i], which) >= threshold) break;
    t.stays_n = static_cast<long>(rows[i].n);
  }
  return t;
}

}  // namespace cm::calibration
