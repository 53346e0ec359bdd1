// VTK XML output for ParaView: one .vtu per snapshot and a .pvd series file;
// on several processes, one .vtu piece per process and a .pvtu per snapshot.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace eisph {

// Views of per-particle fields, all of the same length (one entry per particle).
struct SnapshotFields {
  std::span<const double> x, y;       // positions (m)
  std::span<const double> u, v;       // velocity (m/s)
  std::span<const double> p;          // pressure (Pa)
  std::span<const double> volume;     // particle volume (m^2 in 2-D)
  std::span<const int> kind;          // ParticleKind as int (0 fluid, 1 boundary, 2 dummy, ...)
};

// A time series of particle snapshots in `dir`:
//   dir/<basename>_000000.vtu, dir/<basename>_000001.vtu, ... and dir/<basename>.pvd
// Written in `pieces` > 1 parts (one per process, each holding its share of
// the particles), snapshot k is dir/<basename>_<k>_<piece>.vtu from every
// piece and dir/<basename>_<k>.pvtu, which piece 0 writes and the .pvd lists:
// ParaView opens it as one data set, the pieces in order.
class SnapshotSeries {
 public:
  SnapshotSeries(std::filesystem::path dir, std::string basename, int piece = 0, int pieces = 1);
  // Writes this piece of the next snapshot (to a temporary name, then
  // renamed; `fields`: the piece's particles) and, from piece 0, the .pvtu
  // (pieces > 1) and the .pvd (also atomically) so that it lists every
  // snapshot written so far. Returns the path of the .vtu. Throws
  // std::runtime_error on I/O failure.
  std::filesystem::path write(double time, const SnapshotFields& fields);
  std::size_t count() const { return entries_.size(); }

 private:
  struct Entry { double time; std::string file; };
  std::filesystem::path dir_;
  std::string basename_;
  int piece_ = 0, pieces_ = 1;
  std::vector<Entry> entries_;
};

}  // namespace eisph
