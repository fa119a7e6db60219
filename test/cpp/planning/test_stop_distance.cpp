// Stop-distance bounds of Sec. 3.5.2 against [Matthaeus2008]'s worked examples.
#include <gtest/gtest.h>

#include <cmath>

#include "planning/stop_distance.h"

using namespace cm::planning;

TEST(StopDistance, SimpleMonitorExample) {
  // d_max = 20 mm, v_crit = 400 mm/s, v_max = 8000 mm/s -> s_j = 0.1 mm, f = 400 Hz
  EXPECT_NEAR(required_accuracy_mm(20, 400, 8000), 0.1, 1e-12);
  EXPECT_NEAR(required_frequency_hz(20, 8000), 400, 1e-12);
  // 4000 Hz, 0.1 mm: still 20 mm (accuracy-bound)
  EXPECT_NEAR(simple_stop_distance_mm(4000, 0.1, 400, 8000), 20, 1e-12);
  EXPECT_NEAR(simple_stop_distance_mm(100, 0.01, 400, 8000), 80, 1e-12);  // frequency-bound
}

TEST(StopDistance, MovingAverageExamples) {
  // accuTrack one LED: 4000 Hz, 0.1 mm -> n = 43, d < 9 mm
  EXPECT_EQ(moving_average_length(4000, 0.1, 400), 43);
  EXPECT_LT(moving_average_stop_distance_mm(43, 4000, 400, 8000), 9);
  EXPECT_NEAR(moving_average_stop_bound_mm(4000, 0.1, 8000), 30 * std::sqrt(2.0) * 0.1 + 4, 1e-12);
  // four LEDs: 1000 Hz -> n = 11, d < 21 mm
  EXPECT_EQ(moving_average_length(1000, 0.1, 400), 11);
  EXPECT_LT(moving_average_stop_distance_mm(11, 1000, 400, 8000), 21);
  // Polaris 60 Hz, 0.2 mm: n = 1 in [Matthaeus2008] (3 sqrt 2 * 60 * 0.2 * 10 / 400 = 1.27, ceil 2); n = 1 -> 133 mm
  EXPECT_EQ(moving_average_length(60, 0.2, 400), 2);
  EXPECT_NEAR(moving_average_stop_distance_mm(1, 60, 400, 8000), 8000.0 / 60, 1e-9);
  EXPECT_LT(moving_average_stop_distance_mm(1, 60, 400, 8000), 134);
  // Eq. (3.35)
  EXPECT_NEAR(balanced_sigma_times_frequency(8000), 8000 / (15 * std::sqrt(2.0)), 1e-12);
}
