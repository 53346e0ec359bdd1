// Bad meshes for [mesh] cases (geometry/gmsh_mesh.hpp,
// geometry/mesh_distribution.hpp): each a one-line GeometryError
// "mesh: <file>: ..." saying what is wrong (and eisph exits with status 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "geometry/channel.hpp"
#include "geometry/mesh_distribution.hpp"
#include "scratch_dir.hpp"

namespace eisph {
namespace {

// The unit square's points, lines and surface; the physical groups are added per test.
constexpr const char* square = R"(
Point(1) = {0, 0, 0, 0.25}; Point(2) = {1, 0, 0, 0.25}; Point(3) = {1, 1, 0, 0.25}; Point(4) = {0, 1, 0, 0.25};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
)";

class MeshErrors : public testing::ScratchDirTest {
 protected:
  // The message of the GeometryError of the mesh `text` (written as `name`)
  // with the [[mesh.boundary]] groups `groups` (walls).
  std::string error_of(const std::string& text, const std::vector<std::string>& groups,
                       const std::string& name = "mesh.geo") const {
    MeshGeometry spec;
    spec.file = write_file(name, text).string();
    for (const auto& g : groups) {
      MeshBoundary b;
      b.group = g;
      spec.boundaries.push_back(b);
    }
    try {
      make_mesh_distribution(spec);
    } catch (const GeometryError& error) {
      return error.what();
    }
    ADD_FAILURE() << "no GeometryError";
    return {};
  }
  void expect_one_line(const std::string& message, const std::string& part, const std::string& name = "mesh.geo") const {
    EXPECT_EQ(message.rfind("mesh: " + (dir_ / name).string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(part), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
};

TEST_F(MeshErrors, MissingFile) {
  MeshGeometry spec;
  spec.file = (dir_ / "none.geo").string();
  try {
    make_mesh_distribution(spec);
    ADD_FAILURE() << "no GeometryError";
  } catch (const GeometryError& error) {
    expect_one_line(error.what(), "no such file", "none.geo");
  }
}

TEST_F(MeshErrors, GmshSyntaxErrorIsOneLine) {
  const std::string message = error_of(std::string(square) + "Physical Curve(\"walls\") = {1, 2, 3, 4;\n", {"walls"});
  expect_one_line(message, "syntax error");
  EXPECT_NE(message.find("line 5"), std::string::npos) << message;
}

TEST_F(MeshErrors, NoPhysicalGroups) {
  expect_one_line(error_of(square, {"walls"}), "no physical curve groups");
}

TEST_F(MeshErrors, UntaggedBoundaryCurveIsNamed) {
  const std::string message = error_of(std::string(square) + "Physical Curve(\"walls\") = {1, 2, 3};\n", {"walls"});
  expect_one_line(message, "untagged boundary: curve 4");
}

TEST_F(MeshErrors, CaseGroupMissingFromTheMeshListsTheMeshGroups) {
  const std::string message = error_of(std::string(square) + "Physical Curve(\"walls\") = {1, 2, 3, 4};\n", {"wals"});
  expect_one_line(message, "[[mesh.boundary]] group \"wals\" is not a physical curve group of the mesh (its groups: walls)");
}

TEST_F(MeshErrors, MeshGroupWithoutAMeshBoundary) {
  const std::string message =
      error_of(std::string(square) + "Physical Curve(\"walls\") = {1, 2, 4};\nPhysical Curve(\"lid\") = {3};\n", {"walls"});
  expect_one_line(message, "the physical curve group \"lid\" has no [[mesh.boundary]]");
}

// A Box size field jumping from 0.01 to 0.25 at x = 0.1: neighbouring nodes'
// spacings differ by a factor of about 4 there.
TEST_F(MeshErrors, SpacingJumpingTooFastIsLocated) {
  const std::string message = error_of(std::string(square) + R"(Physical Curve("walls") = {1, 2, 3, 4};
Field[1] = Box; Field[1].VIn = 0.01; Field[1].VOut = 0.25;
Field[1].XMin = 0; Field[1].XMax = 0.1; Field[1].YMin = 0; Field[1].YMax = 1;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0;
)", {"walls"});
  expect_one_line(message, "the local spacing jumps by a factor");
  EXPECT_NE(message.find("(more than 2)"), std::string::npos) << message;
  EXPECT_NE(message.find(") and ("), std::string::npos) << message;  // between two named points
}

TEST_F(MeshErrors, MeshWithoutTrianglesIsRejected) {
  const std::string message = error_of(R"(Point(1) = {0, 0, 0, 0.25}; Point(2) = {1, 0, 0, 0.25};
Line(1) = {1, 2};
Physical Curve("walls") = {1};
)", {"walls"});
  expect_one_line(message, "no triangles");
}

}  // namespace
}  // namespace eisph
