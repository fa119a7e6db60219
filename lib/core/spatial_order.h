#pragma once
// A spatially coherent order of points: the Z-order (Morton) curve over cubic cells of `cell_mm`,
// ties in input order, so that points close in the order are close in space. Used to hand GPU and CPU
// OpenCL work-groups (and 16-lane vectors) neighbouring points, whose lookups then share cache lines.
// Deterministic; O(n) (radix sort; from 2^15 points on, the box, the codes and the first radix pass
// in two halves on two threads, core/split_in_two.h, with the same result). The cells are coarsened until the box fits
// 1024 per axis. Points with a NaN or infinite coordinate (or all in one cell) keep the input order.
#include <cstdint>
#include <vector>

#include "core/point_matrix.h"

namespace cm {

// Interleaves the low 10 bits of x, y, z: bit i of x at 3i, of y at 3i + 1, of z at 3i + 2.
std::uint32_t morton_code(std::uint32_t x, std::uint32_t y, std::uint32_t z);

// order[k] = the row of `points` that comes k-th (a permutation of 0 .. rows - 1).
std::vector<int> spatial_order(const PointsRef& points, double cell_mm = 1.0);

}  // namespace cm
