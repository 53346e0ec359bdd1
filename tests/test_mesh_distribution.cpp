// Tests of the particle distribution from a gmsh mesh
// (geometry/mesh_distribution.hpp): small meshes written by the test, a
// .geo meshed by gmsh and a .msh read as it is.
#include "geometry/mesh_distribution.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "case/case_reader.hpp"
#include "mesh_geo.hpp"
#include "scratch_dir.hpp"

namespace eisph {
namespace {

using std::numbers::pi;

// The unit square, uniform size 0.1: "lid" on y = 1, "walls" the other sides.
constexpr const char* square_geo = R"(
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Curve("walls") = {1, 2, 4}; Physical Curve("lid") = {3};
)";

// A channel [0, 2] x [0, 1] with a cylinder of radius 0.2 at (0.6, 0.5), size 0.05.
const std::string cylinder_geo = testing::cylinder_channel_geo(
    R"(Physical Curve("lower") = {1}; Physical Curve("upper") = {3}; Physical Curve("inlet") = {4};
Physical Curve("outlet") = {2}; Physical Curve("cylinder") = {5, 6};
)");

MeshBoundary wall(const std::string& group, double u = 0, bool body = false) {
  MeshBoundary b;
  b.group = group;
  b.u = u;
  b.body = body;
  return b;
}

class MeshDistributionTest : public testing::ScratchDirTest {
 protected:
  std::string write(const std::string& name, const std::string& text) const { return write_file(name, text).string(); }
  MeshGeometry square_spec() const {
    MeshGeometry spec;
    spec.file = write("square.geo", square_geo);
    spec.boundaries = {wall("lid", 1.0), wall("walls")};
    return spec;
  }
  MeshGeometry cylinder_spec() const {
    MeshGeometry spec;
    spec.file = write("cylinder.geo", cylinder_geo);
    MeshBoundary inlet;
    inlet.group = "inlet";
    inlet.kind = MeshBoundaryKind::inlet;
    inlet.inlet_u = [](double y) { return 4 * y * (1 - y); };
    inlet.inlet_v = [](double) { return 0.0; };
    MeshBoundary outlet;
    outlet.group = "outlet";
    outlet.kind = MeshBoundaryKind::outlet;
    outlet.pressure = 0.5;
    spec.boundaries = {wall("lower"), wall("upper"), inlet, outlet, wall("cylinder", 0, true)};
    return spec;
  }
};

bool in_square(double x, double y) { return x > 0 && x < 1 && y > 0 && y < 1; }

// Counts, normals, ds, volumes and dummies of the unit square. Tolerances:
// the square's boundary polygon is the square itself, so the sums are exact
// up to rounding (1e-12 for sums of a few thousand terms of order 1); the
// normals of nodes inside a side are exact for the same reason.
TEST_F(MeshDistributionTest, SquareFromAGeoHasUnitNormalsPerimeterAreaAndOutsideDummies) {
  const MeshDistribution d = make_mesh_distribution(square_spec());
  const ParticleSet& p = d.particles;
  ASSERT_EQ(p.spacing.size(), p.size());
  const std::size_t fluid = p.count(ParticleKind::fluid), boundary = p.count(ParticleKind::boundary);
  const std::size_t dummy = p.count(ParticleKind::dummy);
  // Size 0.1 on a side of 1: 10 edges a side, 40 boundary nodes; about 1.155/h^2 = 115 nodes inside.
  EXPECT_EQ(boundary, 40u);
  EXPECT_GT(fluid, 80u);
  EXPECT_LT(fluid, 160u);
  EXPECT_EQ(p.count(ParticleKind::inlet) + p.count(ParticleKind::outlet), 0u);
  // 4 layers of 40 nodes, plus the four corners' fills (up to 24 each, less what coincides).
  EXPECT_GE(dummy, 160u);
  EXPECT_LE(dummy, 160u + 4 * 24);
  EXPECT_EQ(fluid + boundary + dummy, p.size());

  double ds_sum = 0, volume_sum = 0, smallest = 1e300;
  for (std::size_t a = 0; a < p.size(); ++a) {
    smallest = std::min(smallest, p.spacing[a]);
    EXPECT_GT(p.spacing[a], 0.05);
    EXPECT_LT(p.spacing[a], 0.2);
    if (p.kind[a] == ParticleKind::fluid) {
      EXPECT_TRUE(in_square(p.x[a], p.y[a]));
      EXPECT_EQ(p.group[a], -1);
      volume_sum += p.volume[a];
    } else if (p.kind[a] == ParticleKind::boundary) {
      const double nx = p.normal_x[a], ny = p.normal_y[a];
      EXPECT_NEAR(std::hypot(nx, ny), 1.0, 1e-12);
      // Into the fluid: a step of a tenth of the spacing along n lands inside.
      EXPECT_TRUE(in_square(p.x[a] + 0.1 * p.spacing[a] * nx, p.y[a] + 0.1 * p.spacing[a] * ny)) << p.x[a] << " " << p.y[a];
      const bool corner = (p.x[a] == 0 || p.x[a] == 1) && (p.y[a] == 0 || p.y[a] == 1);
      if (!corner) {
        const double ex = p.x[a] == 0 ? 1 : p.x[a] == 1 ? -1 : 0, ey = p.y[a] == 0 ? 1 : p.y[a] == 1 ? -1 : 0;
        EXPECT_NEAR(nx, ex, 1e-12);
        EXPECT_NEAR(ny, ey, 1e-12);
      }
      // The lid moves; its corners rest with the side walls (the slower wall owns them).
      const bool lid = p.y[a] == 1 && !corner;
      EXPECT_EQ(p.group_names[static_cast<std::size_t>(p.group[a])], lid ? "lid" : "walls");
      EXPECT_EQ(p.prescribed_u[a], lid ? 1.0 : 0.0);
      ds_sum += p.ds[a];
      volume_sum += p.volume[a];
    } else {
      ASSERT_GE(p.link[a], 0);
      EXPECT_EQ(p.kind[static_cast<std::size_t>(p.link[a])], ParticleKind::boundary);
      EXPECT_FALSE(in_square(p.x[a], p.y[a])) << p.x[a] << " " << p.y[a];
      EXPECT_FALSE(d.domain.in_fluid(p.x[a], p.y[a]));
      EXPECT_EQ(p.spacing[a], p.spacing[static_cast<std::size_t>(p.link[a])]);
      EXPECT_EQ(p.group[a], p.group[static_cast<std::size_t>(p.link[a])]);
    }
  }
  EXPECT_NEAR(ds_sum, 4.0, 1e-12);
  EXPECT_NEAR(volume_sum, 1.0, 1e-12);
  EXPECT_EQ(p.dx, smallest);
  // The domain test: inside, outside, on the boundary.
  EXPECT_TRUE(d.domain.in_fluid(0.5, 0.5));
  EXPECT_FALSE(d.domain.in_fluid(1.2, 0.5));
  EXPECT_TRUE(d.domain.in_fluid(1.0, 0.5, 1e-9));
}

// A channel with an inlet, an outlet and a cylinder flagged as a body. The
// circle is a polygon of about 2 pi 0.2/0.05 = 25 chords: its perimeter is
// short of 2 pi r by about (pi^2/6)/25^2 = 0.26 %, its area by 1.05 %
// ((2 pi^2/3)/n^2); the tolerances are twice these.
TEST_F(MeshDistributionTest, ChannelWithACylinderHasItsInletOutletAndBody) {
  const MeshDistribution d = make_mesh_distribution(cylinder_spec());
  const ParticleSet& p = d.particles;
  const double r = 0.2;
  double ds_sum = 0, volume_sum = 0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] == ParticleKind::dummy) {
      EXPECT_FALSE(d.domain.in_fluid(p.x[a], p.y[a]));
      ASSERT_GE(p.link[a], 0);
      EXPECT_TRUE(on_boundary(p.kind[static_cast<std::size_t>(p.link[a])]));
      continue;
    }
    volume_sum += p.volume[a];
    if (p.kind[a] == ParticleKind::fluid) continue;
    ds_sum += p.ds[a];
    EXPECT_NEAR(std::hypot(p.normal_x[a], p.normal_y[a]), 1.0, 1e-12);
    EXPECT_TRUE(d.domain.in_fluid(p.x[a] + 0.1 * p.spacing[a] * p.normal_x[a], p.y[a] + 0.1 * p.spacing[a] * p.normal_y[a]));
    const std::string& group = p.group_names[static_cast<std::size_t>(p.group[a])];
    if (p.kind[a] == ParticleKind::inlet) {
      EXPECT_EQ(group, "inlet");
      // the parabola scaled to its flux: 20 equal inlet edges, trapezoid low by 1/20^2
      EXPECT_NEAR(p.prescribed_u[a], 4 * p.y[a] * (1 - p.y[a]) / (1 - 1.0 / 400), 1e-9);
      EXPECT_GT(p.y[a], 0);  // the corners are wall particles
      EXPECT_LT(p.y[a], 1);
    } else if (p.kind[a] == ParticleKind::outlet) {
      EXPECT_EQ(group, "outlet");
      EXPECT_EQ(p.prescribed_p[a], 0.5);
      EXPECT_GT(p.y[a], 0);
      EXPECT_LT(p.y[a], 1);
    } else if (group == "cylinder") {
      EXPECT_NEAR(std::hypot(p.x[a] - 0.6, p.y[a] - 0.5), r, 1e-9);
      // The normal points away from the centre, into the fluid.
      EXPECT_NEAR(p.normal_x[a], (p.x[a] - 0.6) / r, 0.02);
      EXPECT_NEAR(p.normal_y[a], (p.y[a] - 0.5) / r, 0.02);
    }
  }
  EXPECT_NEAR(ds_sum, 6.0 + 2 * pi * r, 2 * 0.0026 * 2 * pi * r);
  EXPECT_NEAR(volume_sum, 2.0 - pi * r * r, 2 * 0.0105 * pi * r * r);
  ASSERT_EQ(d.bodies.size(), 1u);
  EXPECT_EQ(d.bodies[0].name, "cylinder");
  EXPECT_NEAR(d.bodies[0].x, 0.6, 1e-3 * r);
  EXPECT_NEAR(d.bodies[0].y, 0.5, 1e-3 * r);
  EXPECT_NEAR(d.bodies[0].radius, r, 1e-9);
  EXPECT_FALSE(d.domain.in_fluid(0.6, 0.5));  // in the body
  EXPECT_TRUE(d.domain.in_fluid(1.5, 0.5));
}

// A .msh is read as it is: the unit square cut into four triangles about its
// centre. Exact values: the centre's dual area is 4 (1/4)/3 = 1/3, each
// corner's 2 (1/4)/3 = 1/6; the centre's spacing is the half-diagonal
// sqrt(2)/2, a corner's (1 + 1 + sqrt(2)/2)/3.
TEST_F(MeshDistributionTest, MshIsReadAsItIsWithExactDualAreasAndSpacings) {
  MeshGeometry spec;
  spec.file = write("four.msh", R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
2
1 1 "walls"
1 2 "lid"
$EndPhysicalNames
$Nodes
5
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
5 0.5 0.5 0
$EndNodes
$Elements
8
1 1 2 1 1 1 2
2 1 2 1 2 2 3
3 1 2 2 3 3 4
4 1 2 1 4 4 1
5 2 2 3 1 1 2 5
6 2 2 3 1 2 3 5
7 2 2 3 1 3 4 5
8 2 2 3 1 4 1 5
$EndElements
)");
  spec.boundaries = {wall("walls"), wall("lid", 1.0)};
  const ParticleSet p = make_mesh_distribution(spec).particles;
  ASSERT_EQ(p.count(ParticleKind::fluid), 1u);
  ASSERT_EQ(p.count(ParticleKind::boundary), 4u);
  EXPECT_DOUBLE_EQ(p.volume[0], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(p.spacing[0], std::sqrt(0.5));
  for (std::size_t a = 1; a <= 4; ++a) {
    EXPECT_DOUBLE_EQ(p.volume[a], 1.0 / 6.0);
    EXPECT_DOUBLE_EQ(p.spacing[a], (2.0 + std::sqrt(0.5)) / 3.0);
    EXPECT_DOUBLE_EQ(p.ds[a], 1.0);
    // Corners: the normal is the diagonal into the square.
    EXPECT_NEAR(p.normal_x[a], p.x[a] == 0 ? std::sqrt(0.5) : -std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(p.normal_y[a], p.y[a] == 0 ? std::sqrt(0.5) : -std::sqrt(0.5), 1e-15);
  }
  EXPECT_DOUBLE_EQ(p.dx, std::sqrt(0.5));
}

// Corner nodes of two walls: the slower owns them, whichever is listed first.
TEST_F(MeshDistributionTest, WallsMeetingAtACornerGiveItToTheSlowerOne) {
  MeshGeometry spec = square_spec();
  std::swap(spec.boundaries[0], spec.boundaries[1]);
  const ParticleSet p = make_mesh_distribution(spec).particles;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] == ParticleKind::boundary && p.y[a] == 1 && (p.x[a] == 0 || p.x[a] == 1)) {
      EXPECT_EQ(p.prescribed_u[a], 0.0);
    }
  }
}

// The shipped mesh cases: they read, and their distributions are what their
// comments say. Cavities: about 5,500 and 13,800 particles (cases.md), within
// 5 % (gmsh versions mesh a little differently). Duct: mean spacing dx = 0.005
// past the contraction (x > 0.5) and about dx/2 in the throat; cylinder: about
// 0.005 within 0.5 D of the surface and 0.01 beyond 1 D. Spacings within 15 %:
// a triangle mesh's mean edge length scatters by about that about the size field.
double mean_spacing(const ParticleSet& p, const auto& where) {
  double sum = 0;
  int n = 0;
  for (std::size_t a = 0; a < p.size(); ++a)
    if (p.kind[a] == ParticleKind::fluid && where(p.x[a], p.y[a])) {
      sum += p.spacing[a];
      ++n;
    }
  return n > 0 ? sum / n : 0.0;
}

TEST(ShippedMeshCases, HaveTheParticleCountsAndSpacingsTheirCommentsGive) {
  const std::filesystem::path cases = std::filesystem::path(EISPH_SOURCE_DIR) / "cases";
  for (const auto& [file, target] : {std::pair{"cavity/re1000_nonuniform_coarse.toml", 5500.0},
                                      std::pair{"cavity/re1000_nonuniform_fine.toml", 13800.0}}) {
    const ParticleSet p = make_mesh_distribution(read_case(cases / file).mesh).particles;
    EXPECT_NEAR(static_cast<double>(p.size()), target, 0.05 * target) << file;
  }
  const ParticleSet duct = make_mesh_distribution(read_case(cases / "duct/nonuniform.toml").mesh).particles;
  EXPECT_NEAR(mean_spacing(duct, [](double x, double) { return x > 0.5; }), 0.005, 0.15 * 0.005);
  EXPECT_NEAR(mean_spacing(duct, [](double x, double) { return std::abs(x - 0.3) < 0.01; }), 0.0025, 0.15 * 0.0025);
  const CaseConfig cylinder_case = read_case(cases / "cylinder/nonuniform.toml");
  const MeshDistribution cylinder = make_mesh_distribution(cylinder_case.mesh);
  const auto d = [](double x, double y) { return std::hypot(x - 0.15, y - 0.25) - 0.05; };
  EXPECT_NEAR(mean_spacing(cylinder.particles, [&](double x, double y) { return d(x, y) < 0.04; }), 0.005, 0.15 * 0.005);
  EXPECT_NEAR(mean_spacing(cylinder.particles, [&](double x, double y) { return d(x, y) > 0.12; }), 0.01, 0.15 * 0.01);
  ASSERT_EQ(cylinder.bodies.size(), 1u);
  EXPECT_EQ(cylinder.bodies[0].name, "cylinder");
  EXPECT_NEAR(cylinder.bodies[0].radius, 0.05, 1e-4);
}

}  // namespace
}  // namespace eisph
