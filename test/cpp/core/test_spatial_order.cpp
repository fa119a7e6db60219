// spatial_order (core/spatial_order.h) against a brute-force reference: the Morton code by a bit loop
// and a stable comparison sort.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/spatial_order.h"

using namespace cm;

namespace {

std::uint32_t morton_by_bits(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  std::uint32_t code = 0;
  for (int b = 0; b < 10; ++b)
    code |= ((x >> b) & 1u) << (3 * b) | ((y >> b) & 1u) << (3 * b + 1) | ((z >> b) & 1u) << (3 * b + 2);
  return code;
}

}  // namespace

TEST(SpatialOrder, MortonCodeInterleavesBits) {
  std::mt19937 rng(1);
  for (int i = 0; i < 10000; ++i) {
    const std::uint32_t x = rng() % 1024, y = rng() % 1024, z = rng() % 1024;
    ASSERT_EQ(morton_code(x, y, z), morton_by_bits(x, y, z));
  }
  EXPECT_EQ(morton_code(1023, 1023, 1023), (1u << 30) - 1);
}

// Boxes of ±8, ±80 and ±400 mm in 2 mm cells: codes of 8, 20 and 26 bits, sorted in 1, 2 and 3 passes;
// 2 mm cells are scaled by their exact reciprocal, 1.3 mm cells divided: points at lo + 1.3 m for these
// m would floor one cell low with the rounded reciprocal.
TEST(SpatialOrder, IsTheStableSortByCellCode) {
  std::mt19937_64 rng(2);
  for (double cell_mm : {2.0, 1.3})
    for (double half : {8.0, 80.0, 400.0})
      for (int n : {0, 1, 2, 7, 5000}) {
        std::uniform_real_distribution<double> U(-half, half);
        PointMatrix p(n, 3);
        for (int i = 0; i < n; ++i) p.row(i) << U(rng), U(rng), 0.25 * U(rng);
        if (n > 10) p.row(3) = p.row(9);  // a tie: input order kept
        if (n > 100) {  // points exactly on cell boundaries, where a rounded reciprocal would floor one cell low
          const double lo = -half - 1;  // the box's corner, an integer
          p.row(0).setConstant(lo);
          const int m[] = {15, 25, 30, 45, 50, 55, 60};
          for (int i = 20; i < 60; ++i) p.row(i).setConstant(lo + cell_mm * m[i % 7]);
        }
        const std::vector<int> order = spatial_order(p, cell_mm);
        ASSERT_EQ(order.size(), static_cast<size_t>(n));
        if (n < 2) continue;
        const Eigen::RowVector3d lo = p.colwise().minCoeff();
        const double cell = std::max(cell_mm, (p.colwise().maxCoeff() - lo).maxCoeff() / 1023.0);
        std::vector<std::uint32_t> code(n);
        for (int i = 0; i < n; ++i) {
          std::uint32_t q[3];
          for (int k = 0; k < 3; ++k) q[k] = static_cast<std::uint32_t>(std::floor((p(i, k) - lo[k]) / cell));
          code[i] = morton_by_bits(q[0], q[1], q[2]);
        }
        std::vector<int> expected(n);
        std::iota(expected.begin(), expected.end(), 0);
        std::stable_sort(expected.begin(), expected.end(), [&](int a, int b) { return code[a] < code[b]; });
        EXPECT_EQ(order, expected) << n << " points, box " << half << " mm, cells " << cell_mm << " mm";
      }
}

TEST(SpatialOrder, CoarsensCellsForLargeBoxesAndKeepsDegenerateInput) {
  PointMatrix p(3, 3);
  p << 0, 0, 0, 1e6, 0, 0, 5e5, 0, 0;  // 1 mm cells would need 2^20 per axis
  EXPECT_EQ(spatial_order(p), (std::vector<int>{0, 2, 1}));
  PointMatrix same = PointMatrix::Constant(4, 3, 2.5);
  EXPECT_EQ(spatial_order(same), (std::vector<int>{0, 1, 2, 3}));
}

namespace {

// The stable sort of the rows by the Morton code of floor((p - lo) / cell), cell as spatial_order's.
std::vector<int> brute_force_order(const PointMatrix& p, double cell_mm) {
  const Eigen::RowVector3d lo = p.colwise().minCoeff();
  const double cell = std::max(cell_mm, (p.colwise().maxCoeff() - lo).maxCoeff() / 1023.0);
  std::vector<std::uint32_t> code(p.rows());
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    std::uint32_t q[3];
    for (int k = 0; k < 3; ++k)
      q[k] = std::min(1023u, static_cast<std::uint32_t>(std::floor((p(i, k) - lo[k]) / cell)));
    code[i] = morton_by_bits(q[0], q[1], q[2]);
  }
  std::vector<int> order(p.rows());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return code[a] < code[b]; });
  return order;
}

}  // namespace

// The radix widths come from the box's far corner before the codes are computed: boxes long in each
// axis in turn (the code's top bit from x, y or z), boxes coarsened past 1023 cells, and points
// spread over less than one cell (every code 0).
TEST(SpatialOrder, IsTheStableSortWhicheverAxisIsLongest) {
  std::mt19937_64 rng(3);
  for (int axis = 0; axis < 3; ++axis)
    for (double half : {0.3, 3.0, 60.0, 3000.0}) {
      std::uniform_real_distribution<double> U(-1.0, 1.0);
      PointMatrix p(3000, 3);
      for (Eigen::Index i = 0; i < p.rows(); ++i)
        for (int k = 0; k < 3; ++k) p(i, k) = U(rng) * (k == axis ? half : 0.3 * half);
      p.row(11) = p.row(5);
      EXPECT_EQ(spatial_order(p), brute_force_order(p, 1.0)) << "axis " << axis << ", half " << half << " mm";
    }
}

TEST(SpatialOrder, KeepsTheInputOrderWhenACoordinateIsNotFinite) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> U(-50.0, 50.0);
  PointMatrix p(500, 3);
  for (Eigen::Index i = 0; i < p.rows(); ++i) p.row(i) << U(rng), U(rng), U(rng);
  std::vector<int> input(p.rows());
  std::iota(input.begin(), input.end(), 0);
  ASSERT_NE(spatial_order(p), input);  // finite: sorted
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL})
    for (int k = 0; k < 3; ++k)
      for (Eigen::Index row : {Eigen::Index(0), Eigen::Index(250), p.rows() - 1}) {
        PointMatrix q = p;
        q(row, k) = bad;
        EXPECT_EQ(spatial_order(q), input) << bad << " at row " << row << ", column " << k;
      }
}
