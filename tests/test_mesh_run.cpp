// run_case on a [mesh] case: the domain for profile lines and probes comes
// from the mesh (a line point inside a body is blanked, a line leaving the
// domain is an error before any output), and a body = true group gets its
// Cd, Cl and surface-pressure file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/run_case.hpp"
#include "case/case_reader.hpp"
#include "geometry/channel.hpp"
#include "mesh_geo.hpp"
#include "scratch_dir.hpp"

namespace eisph {
namespace {

// A channel [0, 2] x [0, 1] with a cylinder of radius 0.2 at (0.6, 0.5).
const std::string channel_geo = testing::cylinder_channel_geo(R"(Physical Curve("walls") = {1, 3}; Physical Curve("inlet") = {4};
Physical Curve("outlet") = {2}; Physical Curve("cylinder") = {5, 6};
Mesh.Algorithm = 6;
)");

constexpr const char* channel_case = R"toml([mesh]
file = "channel.geo"
[[mesh.boundary]]
group = "walls"
[[mesh.boundary]]
group = "inlet"
type = "inlet"
u = 0.1
[[mesh.boundary]]
group = "outlet"
type = "outlet"
[[mesh.boundary]]
group = "cylinder"
body = true
[reference]
velocity = 0.1
length = 0.4
[fluid]
nu = 0.1
[time]
end = 0.05
[[output.line]]
name = "through"
from = [0.6, 0.0]
to = [0.6, 1.0]
points = 21
)toml";

class MeshRun : public testing::ScratchDirTest {
 protected:
  std::filesystem::path write_case(const std::string& text) const {
    write_file("channel.geo", channel_geo);
    return write_file("case.toml", text);
  }
};

TEST_F(MeshRun, BodyGetsItsSurfaceFileAndTheLineIsBlankedInsideIt) {
  const CaseConfig config = read_case(write_case(channel_case));
  const auto out = dir_ / "out";
  ASSERT_EQ(run_case(config, out, {}), 0);
  EXPECT_TRUE(std::filesystem::exists(out / "profiles" / "cylinder_surface.csv"));
  std::ifstream in(out / "profiles" / "through.csv");
  std::string line;
  std::getline(in, line);
  int blanked = 0, rows = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 6u) << line;
    const double y = std::stod(cells[1]);
    // Clear of the surface (the points at |y - 0.5| = 0.2 are on it: either answer).
    const double gap = std::abs(y - 0.5) - 0.2;
    if (gap < -0.01) {
      EXPECT_EQ(cells[5], "0") << line;
      EXPECT_EQ(cells[2], "nan") << line;
      ++blanked;
    } else if (gap > 0.01) {
      EXPECT_EQ(cells[5], "1") << line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 21);
  EXPECT_EQ(blanked, 7);  // y = 0.35, ..., 0.65
  const std::string summary = testing::read_file(out / "summary.json");
  EXPECT_NE(summary.find("\"cylinder\""), std::string::npos);
  EXPECT_NE(summary.find("\"Cd\""), std::string::npos);
}

TEST_F(MeshRun, LineLeavingTheDomainIsAnErrorBeforeAnyOutput) {
  std::string text = channel_case;
  text.replace(text.find("from = [0.6, 0.0]"), 17, "from = [0.6, -0.5]");
  const CaseConfig config = read_case(write_case(text));
  const auto out = dir_ / "out";
  try {
    run_case(config, out, {});
    ADD_FAILURE() << "no GeometryError";
  } catch (const GeometryError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("output.line[1].from: the point (0.6, -0.5) is outside the domain of the mesh channel.geo"),
              std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace eisph
