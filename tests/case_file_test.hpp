// Test support for the case-reader suites: case files in a scratch
// directory, the message of the CaseError a file gives, and "file:line" of
// the line of a case text that holds a given piece.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "case/case_reader.hpp"
#include "scratch_dir.hpp"

namespace eisph::testing {

class CaseFileTest : public ScratchDirTest {
 protected:
  std::filesystem::path write_case(std::string_view text, const std::string& file_name = "case.toml") const {
    std::filesystem::create_directories(dir_);
    const std::filesystem::path file = dir_ / file_name;
    std::ofstream(file) << text;
    return file;
  }

  // The message of the CaseError that reading `file` with `overrides` throws.
  static std::string error_of(const std::filesystem::path& file, const std::vector<std::string>& overrides = {}) {
    try {
      read_case(file, overrides);
    } catch (const CaseError& error) {
      return error.what();
    }
    ADD_FAILURE() << "no CaseError for " << file;
    return {};
  }

  // The message of reading `text` as case.toml.
  std::string error_of_text(std::string_view text, const std::vector<std::string>& overrides = {}) const {
    return error_of(write_case(text), overrides);
  }

  // "<dir>/case.toml:N" where line N of `text` is the line on which the first `piece` ends.
  std::string place_of(std::string_view text, std::string_view piece) const {
    const auto at = text.find(piece);
    EXPECT_NE(at, std::string_view::npos) << piece;
    int line = 1;
    const std::size_t end = at + (piece.empty() ? 0 : piece.size() - 1);
    for (std::size_t i = 0; i < end && i < text.size(); ++i) line += text[i] == '\n' ? 1 : 0;
    return (dir_ / "case.toml").string() + ":" + std::to_string(line);
  }
};

// `text` with its first `from` replaced by `to` (a test failure if absent).
inline std::string replaced(std::string text, std::string_view from, std::string_view to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace eisph::testing

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "in: " << (text)
