#pragma once
// [Wang2018]'s convergence study (Results, Tables 1 and 3): calibrate on poses 1..n for
// n = n_min..n_max and average the errors (Eqs 8-13) over fixed test poses.
//   Table 1: min, 25th percentile, median, 75th percentile and max of e_t and theta_t over n, each
//            with the n where it occurs and the component errors at that n. Percentiles are order
//            statistics (the value at sorted index round(p (N - 1))), so each has its own n.
//   Table 3: for a threshold, the first n with error below it, and the n from which it stays below.
#include <string>
#include <vector>

#include "calibration/calibrate.h"
#include "core/describe.h"

namespace cm::calibration {

struct ConvergenceRow {
  size_t n = 0;
  CalibrationErrors errors;
};
CM_DESCRIBE(ConvergenceRow, "the errors after training on rows 1..n", (n), (errors, "CalibrationErrors"))

// The paper's protocol: n = 5..250, test rows 251..500 of the 500 simulated poses (the CLI's and
// Python's defaults).
struct ConvergenceDefaults {
  size_t n_min = 5, n_max = 250;
  RowRange test{251, 500};
};

// Throws InputError when the training rows 1..n_max overlap the test rows or leave the data.
std::vector<ConvergenceRow> convergence_run(const CalibrationData& data, const std::string& method, size_t n_min,
                                            size_t n_max, RowRange test, bool use_raw = true);

struct ConvergenceStat {
  std::string label;   // "min", "25th", "median", "75th", "max"
  ConvergenceRow row;  // the n where the statistic occurs and all errors there
};

// which: "e_t" or "theta_t".
std::vector<ConvergenceStat> convergence_statistics(const std::vector<ConvergenceRow>& rows, const std::string& which);

struct ConvergenceThreshold {
  double threshold = 0;
  long first_n = -1;  // -1: never below
  long stays_n = -1;  // -1: not below at the largest n
};
ConvergenceThreshold convergence_threshold(const std::vector<ConvergenceRow>& rows, const std::string& which,
                                           double threshold);

}  // namespace cm::calibration
