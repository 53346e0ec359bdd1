// Test support: gmsh .geo texts shared by the [mesh] suites.
#pragma once

#include <string>
#include <string_view>

namespace eisph::testing {

// The channel [0, 2] x [0, 1] with a cylinder of radius 0.2 at (0.6, 0.5), size 0.05: its points,
// curves and surface. Curves 1 and 3 are the lower and upper walls, 4 the left end (x = 0), 2 the
// right end (x = 2), 5 and 6 the cylinder; the physical groups (and options) are the test's `rest`.
inline std::string cylinder_channel_geo(std::string_view rest) {
  return std::string(R"(
lc = 0.05;
Point(1) = {0, 0, 0, lc}; Point(2) = {2, 0, 0, lc}; Point(3) = {2, 1, 0, lc}; Point(4) = {0, 1, 0, lc};
Point(5) = {0.6, 0.5, 0, lc}; Point(6) = {0.4, 0.5, 0, lc}; Point(7) = {0.8, 0.5, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6}; Plane Surface(1) = {1, 2};
)") + std::string(rest);
}

}  // namespace eisph::testing
