// PointGrid (neighbours/point_grid.hpp): for_each_near must visit every point
// closer than the cell size, with and without a periodic x, and each point at
// most once; checked against a brute-force scan of random points.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "neighbours/point_grid.hpp"
#include "particles/particle_set.hpp"

namespace eisph {
namespace {

void check_against_brute_force(double period) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, period > 0 ? period : 1.0), uy(-0.3, 0.7);
  const double cell = 0.13;
  const double x_origin = 0.0;
  ParticleSet images;  // for separation_x
  images.period_x = period;
  images.x_origin = x_origin;
  std::vector<double> x(400), y(400);
  PointGrid grid(cell, period, x_origin);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng), y[i] = uy(rng);
    grid.insert(i, x[i], y[i]);
  }
  for (int q = 0; q < 200; ++q) {
    // Queries also outside the points' box and, when periodic, outside the period.
    const double qx = period > 0 ? -period + 3 * period * (q / 200.0) : -0.2 + 1.4 * (q / 200.0);
    const double qy = uy(rng);
    std::multiset<std::size_t> visited;
    grid.for_each_near(qx, qy, [&](std::size_t i) { visited.insert(i); });
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_LE(visited.count(i), 1u) << "point " << i << " visited twice";
      const double r = std::hypot(images.separation_x(qx, x[i]), qy - y[i]);
      if (r < cell) {
        EXPECT_EQ(visited.count(i), 1u) << "point " << i << " at r = " << r << " missed";
      }
    }
    const bool any = grid.any_near(qx, qy, [&](std::size_t i) {
      return std::hypot(images.separation_x(qx, x[i]), qy - y[i]) < 0.5 * cell;
    });
    bool expected = false;
    for (std::size_t i = 0; i < x.size(); ++i)
      expected = expected || std::hypot(images.separation_x(qx, x[i]), qy - y[i]) < 0.5 * cell;
    EXPECT_EQ(any, expected);
  }
}

TEST(PointGrid, VisitsEveryPointWithinACellOnce) { check_against_brute_force(0.0); }
TEST(PointGrid, VisitsEveryPointWithinACellOnceAcrossAPeriodicSeam) { check_against_brute_force(1.0); }
// A period shorter than three cells: three columns, all visited.
TEST(PointGrid, ShortPeriodStillVisitsEveryNearPoint) { check_against_brute_force(0.3); }

}  // namespace
}  // namespace eisph
