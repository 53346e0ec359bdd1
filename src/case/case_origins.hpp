// Where each key of a case was set (internal to the case reader): the checks
// that run after the file and the overrides are read name the place of the
// key they reject.
#pragma once

#include <fmt/format.h>

#include <map>
#include <string>
#include <string_view>

#include "case/case_reader.hpp"

namespace eisph {

struct KeyOrigins {
  std::string file;  // the case file: the place of anything not written in it
  // "geometry.body[2].radius" or a table "geometry.lower" -> "cases/x.toml:14"
  // or "--set geometry.dx=0.01"
  std::map<std::string, std::string, std::less<>> where;

  bool has(std::string_view key) const { return where.find(key) != where.end(); }

  // Where `key` was set; else where its nearest enclosing table starts; else the file.
  std::string of(std::string_view key) const {
    for (;;) {
      if (const auto it = where.find(key); it != where.end()) return it->second;
      const auto dot = key.rfind('.');
      if (dot == std::string_view::npos) return file;
      key = key.substr(0, dot);
    }
  }

  // "cases/x.toml:14: geometry.body[2].radius: <reason>" as a CaseError.
  [[noreturn]] void fail(std::string_view key, std::string_view reason) const {
    throw CaseError(fmt::format("{}: {}: {}", of(key), key, reason));
  }
};

}  // namespace eisph
