// Reading and validating case files (TOML).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "case/case_config.hpp"

namespace eisph {

// Any problem with a case file or an override. what() is one line that names
// the file, the line and the key, and says what is allowed, e.g.
//   cases/cavity/re100_n60.toml:7: fluid.nu = -1: must be > 0
//   --set time.courant=1.5: time.courant must be in (0, 1]
//   cases/x.toml:3: unknown key 'fluid.nuu' (known keys in [fluid]: rho, nu)
// The application prints it and exits with status 2.
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads `file`, applies the overrides (each "section.key=value", value in TOML
// syntax: numbers, true/false, "strings" or bare words for strings), then
// validates everything. Throws CaseError; never returns a partly valid case.
CaseConfig read_case(const std::filesystem::path& file,
                     const std::vector<std::string>& overrides = {});

}  // namespace eisph
