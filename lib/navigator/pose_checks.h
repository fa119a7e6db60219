#pragma once
// Checks shared by the navigator readers.
#include <Eigen/Dense>
#include <string>

namespace cm::navigator {

// Throws InputError "<where>: ..." when the rotation part of T is not orthonormal within tol, is
// left-handed (det < 0: an axis mirrored, e.g. a file written in another axis convention), or the
// bottom row is not 0 0 0 1.
void check_rigid(const Eigen::Matrix4d& T, const std::string& where, double tol);

// "%.17g": the shortest form that reads back to the same double.
std::string exact_number(double v);

}  // namespace cm::navigator
