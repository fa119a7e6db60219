#pragma once
// Horn's closed-form absolute orientation with unit quaternions (B. K. P. Horn, "Closed-form
// solution of absolute orientation using unit quaternions", J. Opt. Soc. Am. A 4(4):629-642, 1987),
// without scale: the rigid T = [R t; 0 1] minimising sum_i |q_i - (R p_i + t)|^2.
// Used by the calibration simulator ([Wang2018], "Simulated data": B~ = horn(marker, B*marker + S))
// and reusable for point-based registration.
#include <Eigen/Dense>

namespace cm {

// source, target: 3 x N point sets (mm) in corresponding order, N >= 3 and not collinear.
// Returns ^target T_source (4x4, rigid, det R = +1). Throws InputError when N < 3, the sizes differ,
// or the points are degenerate (collinear / coincident: the best rotation is not unique).
Eigen::Matrix4d horn_absolute_orientation(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target);

}  // namespace cm
