// Tests of reading [geometry] cases: every part of the schema, the cavity as
// a channel, the muparser wrapper and overrides of the new keys.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "case/case_reader.hpp"
#include "case/expression.hpp"
#include "geometry/channel.hpp"
#include "case_file_test.hpp"

namespace eisph {
namespace {

using testing::CaseFileTest;

// A duct with a cosine bump, a parabolic inlet and an outlet (cases.md).
constexpr const char* duct_case = R"toml([geometry]
dx = 0.01
x_min = 0.0
x_max = 1.0
dummy_layers = 5
wall_clearance = 0.4

[geometry.lower]
y = "if(abs(x - 0.3) <= 0.1, 0.025*(1 + cos(2*pi*(x - 0.3)/0.2)), 0)"
breaks = [0.2, 0.4]

[geometry.upper]
y = 0.1
velocity = [0.5, 0]

[geometry.left]
type = "inlet"
u = "6*0.3*y*(0.1 - y)/0.1^2"

[geometry.right]
type = "outlet"
pressure = 1.5

[reference]
velocity = 0.3
length = 0.1

[fluid]
body_force = [0.25, -9.81]

[solver]
outlet_pressure = "copy"

[time]
end = 3.0

[output]
profile_times = [0.1, 0.5, 1.0, 3.0]

[[output.line]]
name = "x3D"
from = [0.3, 0.05]
to = [0.3, 0.1]
points = 51

[[output.line]]
name = "inlet-profile_2"
from = [0.0, 0.0]
to = [0.0, 0.1]
)toml";

double bump(double x) {
  return std::abs(x - 0.3) <= 0.1 ? 0.025 * (1 + std::cos(2 * std::numbers::pi * (x - 0.3) / 0.2)) : 0.0;
}

using CaseGeometryRead = CaseFileTest;
using CaseGeometryOverrides = CaseFileTest;
using CaseCavityPreset = CaseFileTest;

TEST_F(CaseGeometryRead, DuctFillsTheChannelGeometry) {
  const CaseConfig config = read_case(write_case(duct_case));
  const ChannelGeometry& g = config.geometry;
  EXPECT_EQ(g.dx, 0.01);
  EXPECT_EQ(g.x_min, 0.0);
  EXPECT_EQ(g.x_max, 1.0);
  EXPECT_EQ(g.dummy_layers, 5);
  EXPECT_EQ(g.wall_clearance, 0.4);

  ASSERT_TRUE(g.lower.shape.y_of_x);
  EXPECT_FALSE(g.lower.shape.is_polyline());
  for (const double x : {0.0, 0.1, 0.2, 0.25, 0.3, 0.33, 0.4, 0.7, 1.0}) {
    EXPECT_NEAR(g.lower.shape.y_of_x(x), bump(x), 1e-15) << "x = " << x;
  }
  EXPECT_EQ(g.lower.shape.breaks, (std::vector<double>{0.2, 0.4}));
  EXPECT_EQ(g.lower.name, "lower");
  EXPECT_EQ(g.lower.u, 0.0);
  ASSERT_TRUE(g.upper.shape.y_of_x);
  EXPECT_EQ(g.upper.shape.y_of_x(0.5), 0.1);
  EXPECT_EQ(g.upper.u, 0.5);
  EXPECT_EQ(g.upper.v, 0.0);

  EXPECT_EQ(g.left.kind, EndKind::inlet);
  ASSERT_TRUE(g.left.inlet_u);
  for (const double y : {0.0, 0.02, 0.05, 0.09}) {
    EXPECT_NEAR(g.left.inlet_u(y), 6 * 0.3 * y * (0.1 - y) / 0.01, 1e-14) << "y = " << y;
  }
  ASSERT_TRUE(g.left.inlet_v);  // v defaults to 0
  EXPECT_EQ(g.left.inlet_v(0.05), 0.0);
  EXPECT_EQ(g.right.kind, EndKind::outlet);
  EXPECT_EQ(g.right.pressure, 1.5);
  EXPECT_TRUE(g.bodies.empty());

  EXPECT_EQ(config.reference.velocity, 0.3);
  EXPECT_EQ(config.reference.length, 0.1);
  EXPECT_EQ(config.fluid.body_force.x().constant(), 0.25);
  EXPECT_EQ(config.fluid.body_force.y().constant(), -9.81);
  EXPECT_EQ(config.solver.outlet_pressure, OutletPressure::copy);
  EXPECT_EQ(config.output.profile_times, (std::vector<double>{0.1, 0.5, 1.0, 3.0}));

  ASSERT_EQ(config.output.lines.size(), 2u);
  EXPECT_EQ(config.output.lines[0].name, "x3D");
  EXPECT_EQ(config.output.lines[0].from, (Point{0.3, 0.05}));
  EXPECT_EQ(config.output.lines[0].to, (Point{0.3, 0.1}));
  EXPECT_EQ(config.output.lines[0].points, 51);
  EXPECT_EQ(config.output.lines[1].name, "inlet-profile_2");
  EXPECT_EQ(config.output.lines[1].points, ProfileLine{}.points);
}

TEST_F(CaseGeometryRead, DefaultsOfTheOptionalKeys) {
  const CaseConfig config = read_case(write_case(
      "[geometry]\ndx = 0.1\n[geometry.lower]\ny = 0\n[geometry.upper]\ny = 1\n"
      "[reference]\nvelocity = 1\nlength = 1\n"));
  const ChannelGeometry& g = config.geometry;
  const ChannelGeometry defaults;
  EXPECT_EQ(g.x_min, defaults.x_min);
  EXPECT_EQ(g.x_max, defaults.x_max);
  EXPECT_EQ(g.dummy_layers, defaults.dummy_layers);
  EXPECT_EQ(g.wall_clearance, defaults.wall_clearance);
  EXPECT_EQ(g.left.kind, EndKind::wall);
  EXPECT_EQ(g.right.kind, EndKind::wall);
  EXPECT_EQ(config.solver.outlet_pressure, OutletPressure::extrapolate);
  EXPECT_EQ(config.fluid.body_force.x().constant(), 0.0);
  EXPECT_TRUE(config.output.lines.empty());
  EXPECT_TRUE(config.output.profile_times.empty());
}

TEST_F(CaseGeometryRead, PolylineWallsAndWallEndVelocity) {
  const CaseConfig config = read_case(write_case(
      "[geometry]\ndx = 0.05\nx_max = 6.0\n"
      "[geometry.lower]\npoints = [[0.0, 0.5], [1.0, 0.5], [1.0, 0.0], [6.0, 0.0]]\n"
      "[geometry.upper]\npoints = [[0, 1], [6, 1]]\n"
      "[geometry.left]\ntype = \"wall\"\nvelocity = [0, 0.25]\n"
      "[reference]\nvelocity = 1\nlength = 0.5\n"));
  const ChannelGeometry& g = config.geometry;
  EXPECT_TRUE(g.lower.shape.is_polyline());
  EXPECT_FALSE(g.lower.shape.y_of_x);
  EXPECT_EQ(g.lower.shape.points,
            (std::vector<Point>{{0.0, 0.5}, {1.0, 0.5}, {1.0, 0.0}, {6.0, 0.0}}));
  EXPECT_EQ(g.upper.shape.points, (std::vector<Point>{{0, 1}, {6, 1}}));
  EXPECT_EQ(g.left.u, 0.0);
  EXPECT_EQ(g.left.v, 0.25);
}

TEST_F(CaseGeometryRead, BodiesWithTheirDefaultNames) {
  const CaseConfig config = read_case(write_case(
      "[geometry]\ndx = 0.01\nx_max = 2.2\n[geometry.lower]\ny = 0\n[geometry.upper]\ny = 0.41\n"
      "[geometry.left]\ntype = \"inlet\"\nu = \"4*1.5*y*(0.41 - y)/0.41^2\"\nv = \"0*y\"\n"
      "[geometry.right]\ntype = \"outlet\"\n"
      "[[geometry.body]]\nname = \"cylinder\"\ncenter = [0.2, 0.2]\nradius = 0.05\n"
      "[[geometry.body]]\ncenter = [1.0, 0.25]\nradius = 0.04\nvelocity = [0.1, -0.2]\n"
      "[reference]\nvelocity = 1.0\nlength = 0.1\n"));
  const auto& bodies = config.geometry.bodies;
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].name, "cylinder");
  EXPECT_EQ(bodies[0].x, 0.2);
  EXPECT_EQ(bodies[0].y, 0.2);
  EXPECT_EQ(bodies[0].radius, 0.05);
  EXPECT_EQ(bodies[0].u, 0.0);
  EXPECT_EQ(bodies[1].name, "body2");
  EXPECT_EQ(bodies[1].u, 0.1);
  EXPECT_EQ(bodies[1].v, -0.2);
  EXPECT_EQ(config.geometry.right.pressure, 0.0);
}

TEST_F(CaseGeometryRead, PeriodicEndsAndMovingWalls) {
  const CaseConfig config = read_case(write_case(
      "[geometry]\ndx = 0.05\nx_max = 0.5\n[geometry.lower]\ny = 0\n"
      "[geometry.upper]\ny = 1\nvelocity = [1.0, 0.0]\n"
      "[geometry.left]\ntype = \"periodic\"\n[geometry.right]\ntype = \"periodic\"\n"
      "[reference]\nvelocity = 1\nlength = 1\n"));
  EXPECT_EQ(config.geometry.left.kind, EndKind::periodic);
  EXPECT_EQ(config.geometry.right.kind, EndKind::periodic);
  EXPECT_EQ(config.geometry.upper.u, 1.0);
}

TEST(CaseExpression, OperatorsFunctionsPiAndIf) {
  EXPECT_NEAR(parse_function("sin(pi*x/2)", "x")(1.0), 1.0, 1e-15);
  EXPECT_EQ(parse_function("if(x > 1, 2, 3)", "x")(1.5), 2.0);
  EXPECT_EQ(parse_function("if(x > 1, 2, 3)", "x")(0.5), 3.0);
  EXPECT_EQ(parse_function("y < 0.5 ? -y : y^2", "y")(2.0), 4.0);
  EXPECT_EQ(parse_function("min(abs(y), sqrt(y*y + 9))", "y")(-2.0), 2.0);
  EXPECT_EQ(parse_function("0.1", "x")(7.0), 0.1);
}

TEST(CaseExpression, CopiesOwnTheParserAndOutliveTheOriginal) {
  ScalarFunction copy;
  {
    ScalarFunction original = parse_function("3*x + 1", "x");
    copy = original;
    EXPECT_EQ(original(1.0), 4.0);
  }
  ScalarFunction copy_of_copy = copy;
  EXPECT_EQ(copy(2.0), 7.0);
  EXPECT_EQ(copy_of_copy(-1.0), -2.0);
  EXPECT_EQ(copy(0.0), 1.0);
  ScalarFunction moved = std::move(copy_of_copy);
  EXPECT_EQ(moved(10.0), 31.0);
}

TEST(CaseExpression, SyntaxErrorsAndOtherVariablesThrow) {
  EXPECT_THROW(parse_function("x +", "x"), ExpressionError);
  EXPECT_THROW(parse_function("sin(x", "x"), ExpressionError);
  EXPECT_THROW(parse_function("y", "x"), ExpressionError);
  EXPECT_THROW(parse_function("", "x"), ExpressionError);
  EXPECT_NO_THROW(parse_function("y", "y"));
  EXPECT_TRUE(std::isnan(parse_function("sqrt(x)", "x")(-1.0)));
}

TEST_F(CaseCavityPreset, FillsTheGeometryReferenceAndCentrelines) {
  const CaseConfig config = read_case(write_case(
      "[cavity]\nlength = 2.0\nn = 40\nlid_velocity = -0.5\ndummy_layers = 3\n"
      "[output]\nprofile_points = 151\n"));
  const ChannelGeometry& g = config.geometry;
  EXPECT_DOUBLE_EQ(g.dx, 0.05);
  EXPECT_EQ(g.x_min, 0.0);
  EXPECT_EQ(g.x_max, 2.0);
  EXPECT_EQ(g.dummy_layers, 3);
  ASSERT_TRUE(g.lower.shape.y_of_x);
  ASSERT_TRUE(g.upper.shape.y_of_x);
  EXPECT_EQ(g.lower.shape.y_of_x(1.0), 0.0);
  EXPECT_EQ(g.upper.shape.y_of_x(1.0), 2.0);
  EXPECT_EQ(g.lower.u, 0.0);
  EXPECT_EQ(g.upper.u, -0.5);
  EXPECT_EQ(g.upper.v, 0.0);
  EXPECT_EQ(g.left.kind, EndKind::wall);
  EXPECT_EQ(g.right.kind, EndKind::wall);
  EXPECT_TRUE(g.ends_own_corners);
  EXPECT_TRUE(g.bodies.empty());
  EXPECT_EQ(config.reference.velocity, 0.5);
  EXPECT_EQ(config.reference.length, 2.0);

  ASSERT_EQ(config.output.lines.size(), 2u);
  EXPECT_EQ(config.output.lines[0].name, "vertical_centerline");
  EXPECT_EQ(config.output.lines[0].from, (Point{1.0, 0.0}));
  EXPECT_EQ(config.output.lines[0].to, (Point{1.0, 2.0}));
  EXPECT_EQ(config.output.lines[0].points, 151);
  EXPECT_EQ(config.output.lines[1].name, "horizontal_centerline");
  EXPECT_EQ(config.output.lines[1].from, (Point{0.0, 1.0}));
  EXPECT_EQ(config.output.lines[1].to, (Point{2.0, 1.0}));
  EXPECT_EQ(config.output.lines[1].points, 151);
}

TEST_F(CaseCavityPreset, DefaultCaseIsTheUnitCavity) {
  const CaseConfig config = read_case(write_case(""));
  EXPECT_DOUBLE_EQ(config.geometry.dx, 1.0 / 60);
  EXPECT_EQ(config.geometry.upper.u, 1.0);
  EXPECT_EQ(config.reference.velocity, 1.0);
  EXPECT_EQ(config.reference.length, 1.0);
  EXPECT_EQ(config.output.lines.size(), 2u);
}

TEST_F(CaseCavityPreset, LidCornersReferenceLinesAndBodyForceOfTheFile) {
  const CaseConfig config = read_case(write_case(
      "[cavity]\nlid_corners = \"lid\"\n[reference]\nvelocity = 2.0\n[fluid]\nbody_force = [0, -1]\n"
      "[time]\nend = 10\n[output]\nprofile_times = [1, 10]\n"
      "[[output.line]]\nname = \"diagonal\"\nfrom = [0, 0]\nto = [1, 1]\npoints = 11\n"));
  EXPECT_FALSE(config.geometry.ends_own_corners);
  EXPECT_EQ(config.reference.velocity, 2.0);
  EXPECT_EQ(config.reference.length, 1.0);
  EXPECT_EQ(config.fluid.body_force.y().constant(), -1.0);
  EXPECT_EQ(config.output.profile_times, (std::vector<double>{1, 10}));
  ASSERT_EQ(config.output.lines.size(), 1u);
  EXPECT_EQ(config.output.lines[0].name, "diagonal");
}

// lid_corners = "half": the corner particles (0, L) and (L, L) stay the side
// walls' (group and dummies) and move at half the lid's velocity; every other
// lid particle at the lid's, every other side-wall particle at rest.
TEST_F(CaseCavityPreset, HalfLidCornersMoveAtHalfTheLidVelocity) {
  const CaseConfig config = read_case(write_case("[cavity]\nn = 10\nlid_velocity = 2.0\nlid_corners = \"half\"\n"));
  EXPECT_TRUE(config.geometry.ends_own_corners);
  EXPECT_TRUE(config.geometry.mean_corner_velocity);
  const ParticleSet p = make_channel(config.geometry);
  int corners = 0, lid = 0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] != ParticleKind::boundary) continue;
    const bool top = std::abs(p.y[a] - 1.0) < 1e-12, side = std::abs(p.x[a]) < 1e-12 || std::abs(p.x[a] - 1.0) < 1e-12;
    if (top && side) {
      ++corners;
      EXPECT_DOUBLE_EQ(p.prescribed_u[a], 1.0) << "corner at x = " << p.x[a];
      EXPECT_NE(p.group_names[static_cast<std::size_t>(p.group[a])], "upper");
    } else if (top) {
      ++lid;
      EXPECT_DOUBLE_EQ(p.prescribed_u[a], 2.0);
    } else {
      EXPECT_DOUBLE_EQ(p.prescribed_u[a], 0.0) << "at (" << p.x[a] << ", " << p.y[a] << ")";
    }
  }
  EXPECT_EQ(corners, 2);
  EXPECT_EQ(lid, 9);
}

TEST_F(CaseCavityPreset, OverridesOfTheCavityReachTheGeometry) {
  const CaseConfig config =
      read_case(write_case("[cavity]\nn = 60\n"), {"cavity.n=20", "cavity.length=0.5", "reference.length=3"});
  EXPECT_DOUBLE_EQ(config.geometry.dx, 0.025);
  EXPECT_EQ(config.output.lines[0].to, (Point{0.25, 0.5}));
  EXPECT_EQ(config.reference.length, 3.0);
}

TEST_F(CaseGeometryOverrides, EveryNewScalarKeyCanBeSet) {
  const CaseConfig config = read_case(
      write_case(duct_case),
      {"geometry.dx=0.005", "solver.outlet_pressure=extrapolate", "geometry.right.pressure=1",
       "reference.velocity=0.2", "reference.length=0.2", "geometry.x_max=2", "geometry.dummy_layers=3",
       "geometry.wall_clearance=0.6", "geometry.upper.y=\"0.12 + 0*x\"", "geometry.left.u=0.4",
       "geometry.left.v=\"0.01*y\"", "fluid.body_force=[1, 2]"});
  const ChannelGeometry& g = config.geometry;
  EXPECT_EQ(g.dx, 0.005);
  EXPECT_EQ(g.x_max, 2.0);
  EXPECT_EQ(g.dummy_layers, 3);
  EXPECT_EQ(g.wall_clearance, 0.6);
  EXPECT_EQ(g.right.pressure, 1.0);
  EXPECT_DOUBLE_EQ(g.upper.shape.y_of_x(0.3), 0.12);
  EXPECT_EQ(g.left.inlet_u(0.05), 0.4);
  EXPECT_DOUBLE_EQ(g.left.inlet_v(0.05), 0.0005);
  EXPECT_EQ(config.solver.outlet_pressure, OutletPressure::extrapolate);
  EXPECT_EQ(config.reference.velocity, 0.2);
  EXPECT_EQ(config.reference.length, 0.2);
  EXPECT_EQ(config.fluid.body_force.x().constant(), 1.0);
  EXPECT_EQ(config.fluid.body_force.y().constant(), 2.0);
}

TEST_F(CaseGeometryOverrides, TypesAndWordsOfTheEnds) {
  const CaseConfig config = read_case(write_case(duct_case), {"geometry.left.type=outlet", "geometry.right.type=wall",
                                                              "geometry.right.pressure=0"});
  EXPECT_EQ(config.geometry.left.kind, EndKind::outlet);
  EXPECT_EQ(config.geometry.right.kind, EndKind::wall);
}

TEST_F(CaseGeometryOverrides, TheGeometryIsCheckedAfterTheOverrides) {
  // The file alone is invalid (dx too large); the override makes it valid.
  const std::string text = testing::replaced(duct_case, "dx = 0.01", "dx = 0.5");
  EXPECT_CONTAINS(error_of_text(text), "geometry.dx");
  EXPECT_EQ(read_case(write_case(text), {"geometry.dx=0.01"}).geometry.dx, 0.01);
  // And an override can make a valid file invalid.
  EXPECT_CONTAINS(error_of_text(duct_case, {"geometry.dx=0.5"}),
                  "--set geometry.dx=0.5: geometry.dx: (x_max - x_min)/dx = 2 must be >= 4");
}

TEST_F(CaseGeometryOverrides, ErrorsNameTheOverride) {
  EXPECT_EQ(error_of_text(duct_case, {"solver.outlet_pressure=zero"}),
            "--set solver.outlet_pressure=zero: solver.outlet_pressure must be one of \"extrapolate\", \"copy\"");
  EXPECT_EQ(error_of_text(duct_case, {"geometry.dx=0"}), "--set geometry.dx=0: geometry.dx must be > 0");
  EXPECT_CONTAINS(error_of_text(duct_case, {"geometry.left.u=\"z\""}),
                  "--set geometry.left.u=\"z\": geometry.left.u must be a valid expression in y: ");
  EXPECT_CONTAINS(error_of_text(duct_case, {"geometry.body.radius=1"}),
                  "--set geometry.body.radius=1: geometry.body.radius is a key of [[geometry.body]] tables");
  EXPECT_CONTAINS(error_of_text(duct_case, {"geometry.lower.yy=1"}), "did you mean 'y'?");
}

TEST_F(CaseGeometryOverrides, GeometryKeysDoNotApplyToACavityAndCavityKeysNotToAGeometry) {
  EXPECT_CONTAINS(error_of_text("[cavity]\nn = 60\n", {"geometry.dx=0.01"}),
                  "--set geometry.dx=0.01: geometry.dx applies to cases with [geometry]");
  EXPECT_CONTAINS(error_of_text(duct_case, {"cavity.n=10"}),
                  "--set cavity.n=10: cavity.n applies to [cavity] cases");
}

}  // namespace
}  // namespace eisph
