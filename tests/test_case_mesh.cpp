// Tests of the [mesh] section of case files (case/mesh_check.hpp and the
// reader's table of keys): what is read, and each schema error as one line
// naming the file, the line and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "case/case_reader.hpp"
#include "case_file_test.hpp"

namespace eisph {
namespace {

using testing::replaced;

constexpr const char* duct = R"toml([mesh]
file = "duct.geo"
dummy_layers = 5

[[mesh.boundary]]
group = "walls"
type = "wall"

[[mesh.boundary]]
group = "lid"
type = "wall"
u = 1.5
v = -0.5

[[mesh.boundary]]
group = "in"
type = "inlet"
u = "6*y*(1 - y)"

[[mesh.boundary]]
group = "out"
type = "outlet"
pressure = 2.0

[[mesh.boundary]]
group = "cylinder"
body = true

[reference]
velocity = 1.0
length = 1.0
)toml";

class CaseMesh : public testing::CaseFileTest {
 protected:
  void SetUp() override {
    CaseFileTest::SetUp();
    write_file("duct.geo", "// the reader only checks that it exists\n");
  }
};

TEST_F(CaseMesh, EveryKeyIsReadAndThePathIsTakenFromTheCaseFile) {
  const CaseConfig c = read_case(write_case(duct));
  ASSERT_TRUE(c.mesh.given());
  EXPECT_EQ(c.mesh.file, "duct.geo");
  EXPECT_EQ(std::filesystem::path(c.mesh.resolved), dir_ / "duct.geo");
  EXPECT_EQ(c.mesh.dummy_layers, 5);
  ASSERT_EQ(c.mesh.boundaries.size(), 5u);
  const auto& b = c.mesh.boundaries;
  EXPECT_EQ(b[0].group, "walls");
  EXPECT_EQ(b[0].kind, MeshBoundaryKind::wall);
  EXPECT_EQ(b[0].u, 0.0);
  EXPECT_EQ(b[1].u, 1.5);
  EXPECT_EQ(b[1].v, -0.5);
  EXPECT_FALSE(b[1].inlet_u);  // a wall's u is a number, not a profile
  EXPECT_EQ(b[2].kind, MeshBoundaryKind::inlet);
  EXPECT_DOUBLE_EQ(b[2].inlet_u(0.5), 1.5);
  ASSERT_TRUE(b[2].inlet_v);
  EXPECT_EQ(b[2].inlet_v(0.3), 0.0);
  EXPECT_EQ(b[3].kind, MeshBoundaryKind::outlet);
  EXPECT_EQ(b[3].pressure, 2.0);
  EXPECT_TRUE(b[4].body);
  EXPECT_FALSE(c.geometry.lower.shape.y_of_x);  // not a channel
}

TEST_F(CaseMesh, UnknownKeyIsNamedWithASuggestion) {
  expect_error(replaced(duct, "dummy_layers = 5", "dumy_layers = 5"), "dumy_layers", "unknown key 'mesh.dumy_layers'",
               "did you mean 'dummy_layers'?");
  expect_error(replaced(duct, "pressure = 2.0", "presure = 2.0"), "presure", "unknown key 'mesh.boundary[4].presure'",
               "known keys in [[mesh.boundary]]: group, type, u, v, flux, pressure, body");
}

TEST_F(CaseMesh, FileIsRequiredExistingAndAGeoOrMsh) {
  expect_error(replaced(duct, "file = \"duct.geo\"\n", ""), "[mesh]", "mesh.file", "is required with [mesh]");
  expect_error(replaced(duct, "duct.geo", "nothere.geo"), "nothere", "mesh.file", "no such file '");
  expect_error(replaced(duct, "duct.geo", "duct.stl"), "duct.stl", "mesh.file", "must be a gmsh .geo (meshed in 2-D) or .msh file");
}

TEST_F(CaseMesh, ValuesOutOfRangeOrOfTheWrongType) {
  expect_error(replaced(duct, "dummy_layers = 5", "dummy_layers = 2"), "dummy_layers", "mesh.dummy_layers = 2", "in [3, 10]");
  expect_error(replaced(duct, "type = \"outlet\"", "type = \"exit\""), "\"exit\"", "mesh.boundary[4].type",
               "one of \"wall\", \"inlet\", \"outlet\"");
  expect_error(replaced(duct, "body = true", "body = 1"), "body = 1", "mesh.boundary[5].body", "must be true or false");
  expect_error(replaced(duct, "u = 1.5", "u = \"1 + y\""), "u = \"1 + y\"", "mesh.boundary[2].u",
               "a wall's velocity must be a number");
}

TEST_F(CaseMesh, BoundaryKeysMustFitTheirType) {
  expect_error(replaced(duct, "group = \"in\"\ntype = \"inlet\"\nu = \"6*y*(1 - y)\"\n", "group = \"in\"\ntype = \"inlet\"\n"),
               "v = -0.5\n\n[[mesh.boundary]]", "mesh.boundary[3].u", "is required for an inlet");
  expect_error(replaced(duct, "v = -0.5", "pressure = 1"), "pressure = 1", "mesh.boundary[2].pressure",
               "applies to a boundary of type \"outlet\"");
  expect_error(replaced(duct, "pressure = 2.0", "pressure = 2.0\nbody = true"), "pressure = 2.0\nbody = true",
               "mesh.boundary[4].body", "applies to a boundary of type \"wall\"");
  expect_error(replaced(duct, "group = \"cylinder\"", "group = \"walls\""), "pressure = 2.0\n\n[[mesh.boundary]]\ngroup = \"walls\"",
               "mesh.boundary[5].group", "\"walls\" is also the group of mesh.boundary[1]");
  expect_error(replaced(duct, "[[mesh.boundary]]\ngroup = \"walls\"\ntype = \"wall\"\n", "[[mesh.boundary]]\ntype = \"wall\"\n"),
               "", "mesh.boundary[1].group", "is required for each [[mesh.boundary]]");
}

TEST_F(CaseMesh, OneDomainAndTheReferenceAreRequired) {
  expect_error(std::string(duct) + "\n[cavity]\nn = 10\n", "[mesh]", "[mesh]", "a case has one of [cavity], [geometry] or [mesh]");
  expect_error(replaced(duct, "velocity = 1.0\n", ""), "[reference]", "reference.velocity", "is required with [mesh]");
  expect_error("[mesh]\nfile = \"duct.geo\"\n[reference]\nvelocity = 1\nlength = 1\n", "[mesh]", "[mesh]",
               "at least one [[mesh.boundary]] is required");
  expect_error(replaced(duct, "type = \"outlet\"\npressure = 2.0", "type = \"wall\""), "[mesh]", "[mesh]",
               "an inlet needs an outlet");
}

TEST_F(CaseMesh, OverridesOfOtherDomainsAreRejected) {
  expect_error(duct, "", "--set cavity.n=20", "applies to [cavity] cases; this case has [mesh]", {"cavity.n=20"});
  expect_error(duct, "", "--set geometry.dx=0.1", "applies to cases with [geometry]; this case has [mesh]", {"geometry.dx=0.1"});
  EXPECT_EQ(read_case(write_case(duct), {"mesh.dummy_layers=6"}).mesh.dummy_layers, 6);
  const std::string cavity = "[cavity]\nn = 10\n";
  expect_error(cavity, "", "--set mesh.dummy_layers=6", "applies to [mesh] cases; this case has [cavity]", {"mesh.dummy_layers=6"});
}

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

TEST_F(CaseMesh, PressureStabilisationDefaultsToTheMeshValueUnlessSet) {
  // 0.5 on meshes (below it the stabilised projection blew up on every mesh
  // tried), the tuned 0.02 on lattices; an explicit value always wins.
  EXPECT_EQ(read_case(write_case(duct)).solver.pressure_stabilisation, mesh_default_pressure_stabilisation);
  EXPECT_EQ(read_case(write_case(std::string(duct) + "\n[solver]\npressure_stabilisation = 0.1\n")).solver.pressure_stabilisation,
            0.1);
  EXPECT_EQ(read_case(write_case("[cavity]\nn = 10\n")).solver.pressure_stabilisation,
            lattice_default_pressure_stabilisation);
}

TEST_F(CaseMesh, LagrangianMethodsRefuseAMeshWithAnInletOrOutlet) {
  expect_error(std::string(duct) + "\n[solver]\nmethod = \"lisph\"\n", "", "solver.method",
               "mesh group \"in\" is an inlet or outlet");
}

}  // namespace
}  // namespace eisph
