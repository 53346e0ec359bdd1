#include "io/text_output.hpp"

#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fmt/core.h>

namespace eisph {

namespace fs = std::filesystem;

void write_file_atomically(const fs::path& path, std::string_view content) {
  std::error_code ec;
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw std::runtime_error(fmt::format("cannot create directory '{}'", path.parent_path().string()));
  }
  const fs::path tmp = fs::path(path) += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      fs::remove(tmp, ec);
      throw std::runtime_error(fmt::format("cannot write '{}'", tmp.string()));
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(fmt::format("cannot rename '{}' to '{}'", tmp.string(), path.string()));
  }
}

void write_profile_csv(const fs::path& path, const LineProfile& profile) {
  const std::size_t n = profile.x.size();
  if (profile.y.size() != n || profile.u.size() != n || profile.v.size() != n || profile.p.size() != n)
    throw std::invalid_argument("write_profile_csv: columns of different lengths");
  std::string csv = "x,y,u,v,p\n";
  for (std::size_t i = 0; i < n; ++i)
    csv += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", profile.x[i], profile.y[i],
                       profile.u[i], profile.v[i], profile.p[i]);
  write_file_atomically(path, csv);
}

void write_json(const fs::path& path, const nlohmann::json& document) {
  write_file_atomically(path, document.dump(2) + "\n");
}

double peak_memory_mib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      if (status >> kib) return kib / 1024.0;
      return -1;
    }
    status.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return -1;
}

}  // namespace eisph
