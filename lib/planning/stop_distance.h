#pragma once
// Speed monitoring of the robot by a tracking system ([Matthaeus2008] Sec. 3.5.2): how far the robot can move
// at up to v_max before a speed above v_crit is detected, for a tracker of frequency f (Hz) and
// jitter s_j / sigma (mm). Speeds in mm/s, distances in mm.
namespace cm::planning {

// Simple monitor, Eq. (3.30): the tracker accuracy needed for a stop distance d_max.
double required_accuracy_mm(double d_max_mm, double v_crit, double v_max);
// Eq. (3.31): the tracking frequency needed for d_max.
double required_frequency_hz(double d_max_mm, double v_max);
// Eq. (3.32): d_max >= max(v_max / f, 10 v_max s_j / v_crit).
double simple_stop_distance_mm(double f_hz, double s_j_mm, double v_crit, double v_max);

// Moving average of n velocities (Sec. 3.5.2.2): n = ceil(3 sqrt(2) f sigma * 10 / v_crit) (at least
// 1) for a velocity error below v_crit / 10 with > 99% probability. ([Matthaeus2008] rounds 1.27 to
// n = 1 in its Polaris example; ceil gives 2 there.)
int moving_average_length(double f_hz, double sigma_mm, double v_crit);
// Eq. (3.34): d_max <= (n v_crit + 2 v_max) / f for n > 1; v_max / f for n = 1.
double moving_average_stop_distance_mm(int n, double f_hz, double v_crit, double v_max);
// Eq. (3.34), right-hand bound: 30 sqrt(2) sigma + 2 v_max / f.
double moving_average_stop_bound_mm(double f_hz, double sigma_mm, double v_max);
// Eq. (3.35): the balanced product sigma * f = v_max / (15 sqrt(2)), in mm/s.
double balanced_sigma_times_frequency(double v_max);

}  // namespace cm::planning
