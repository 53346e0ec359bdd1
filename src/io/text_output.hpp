// Small text outputs: CSV line profiles, JSON documents, atomic file writes.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace eisph {

// Writes `content` to `path.tmp` then renames it over `path`, so a crash never
// leaves a half-written file. Creates parent directories. Throws std::runtime_error.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// A field sampled along a line.
struct LineProfile {
  std::vector<double> x, y, u, v, p;
};

// CSV with the header line "x,y,u,v,p" and one row per sample, 10 significant digits.
void write_profile_csv(const std::filesystem::path& path, const LineProfile& profile);

// Pretty-printed JSON (indent 2), written atomically.
void write_json(const std::filesystem::path& path, const nlohmann::json& document);

// Peak resident memory of this process in MiB (VmHWM from /proc/self/status), or -1.
double peak_memory_mib();

}  // namespace eisph
