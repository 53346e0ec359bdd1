// Tests of the cases the reader refuses for their size (case/run_size.hpp):
// a particle spacing the kernel cannot work with, or more particles than the
// machine's memory holds or int indices reach. Each is one CaseError line
// (exit status 2) naming the --set or the line and the key, given before a
// particle is made: the runs they stand for failed with a singular pressure
// matrix (dx = 1e-300), worked for minutes saying nothing (cavity.n = 20000)
// or hung (x_min = -1e308).
#include <gtest/gtest.h>

#include <string>

#include "case/case_reader.hpp"
#include "case_file_test.hpp"

namespace eisph {
namespace {

// The duct of cases/duct/uniform.toml, coarser.
constexpr const char* duct = R"toml([geometry]
dx = 0.01
x_max = 1.0
[geometry.lower]
y = "abs(x - 0.3) <= 0.1 ? 0.025*(1 + cos(2*pi*(x - 0.3)/0.2)) : 0"
[geometry.upper]
y = 0.1
[geometry.left]
type = "inlet"
u = "6*0.3*y*(0.1 - y)/0.1^2"
[geometry.right]
type = "outlet"
[reference]
velocity = 0.3
length = 0.1
)toml";

// The channel of cases/cylinder/uniform.toml with its cylinder.
constexpr const char* cylinder = R"toml([geometry]
dx = 0.01
x_min = 0.0
x_max = 1.0
[geometry.lower]
y = 0.0
[geometry.upper]
y = 0.5
[geometry.left]
type = "inlet"
u = 0.2
[geometry.right]
type = "outlet"
[[geometry.body]]
name = "cylinder"
center = [0.15, 0.25]
radius = 0.05
[reference]
velocity = 0.2
length = 0.1
)toml";

constexpr const char* cavity = R"toml([cavity]
n = 60
)toml";

using testing::replaced;
using CaseRunSize = testing::CaseFileTest;

TEST_F(CaseRunSize, SpacingWhosePowersLeaveTheDoublesIsRefused) {
  // Before: the generator's counts length/dx = 1e300 overflowed (0 fluid
  // particles, 6 boundary particles), W(0) = inf (h^2 underflows), and the
  // pressure matrix had a zero column: "THE MATRIX IS STRUCTURALLY SINGULAR".
  const std::string set = "--set geometry.dx=1e-300: geometry.dx: ";
  const std::string message = error_of_text(duct, {"geometry.dx=1e-300"});
  EXPECT_EQ(message.rfind(set, 0), 0u) << message;
  EXPECT_CONTAINS(message, "outside [1e-60, 1e+60] m");
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  // A cavity's spacing is L/n: its length is at fault.
  expect_error(std::string(cavity) + "length = 1e-70\n", "length = 1e-70", "cavity.length", "dx = L/n = 1.66667e-72 m");
  expect_error(std::string(cavity) + "length = 1e70\n", "length = 1e70", "cavity.length", "outside [1e-60, 1e+60] m");
}

TEST_F(CaseRunSize, CavityTooBigForTheMachineIsRefused) {
  // (20001 + 8)^2 = 4.0e8 particles: about 1e4 GiB.
  const std::string message = error_of_text(cavity, {"cavity.n=20000"});
  EXPECT_EQ(message.rfind("--set cavity.n=20000: cavity.n: 20000 particles per side", 0), 0u) << message;
  EXPECT_CONTAINS(message, "about 4e+08 particles need about 1e+04 GiB of memory, more than this machine's");
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  // In the file: its line.
  expect_error(replaced(cavity, "n = 60", "n = 2147483647"), "n = 2147483647", "cavity.n", "4.61e+18 particles");
}

TEST_F(CaseRunSize, ChannelTooLongIsRefusedNamingTheKeyThatWasSet) {
  // Before: read without complaint, then a hang (the lattice counts overflow).
  const std::string message = error_of_text(cylinder, {"geometry.x_min=-1e308"});
  EXPECT_EQ(message.rfind("--set geometry.x_min=-1e308: geometry.x_min: dx = 0.01 m on the channel from x = -1e+308", 0), 0u)
      << message;
  EXPECT_CONTAINS(message, "about inf particles need about inf GiB of memory");
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  // Before: reading it sampled the walls every dx/8 (8e8 muparser calls).
  EXPECT_CONTAINS(error_of_text(cylinder, {"geometry.x_min=-1e6"}), "about 5.9e+09 particles");
  // Too fine a dx on a sane channel: dx is named.
  expect_error(duct, "", "geometry.dx", "about 9.51e+08 particles", {"geometry.dx=1e-5"});
}

TEST_F(CaseRunSize, ShippedSizesAreAccepted) {
  for (const char* text : {duct, cylinder, cavity}) EXPECT_NO_THROW(read_case(write_case(text)));
  EXPECT_NO_THROW(read_case(write_case(cavity), {"cavity.n=110"}));
}

}  // namespace
}  // namespace eisph
