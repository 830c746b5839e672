#pragma once

// The project's snapshot file: a run's particle and contact snapshots in one HDF5 file, made by
// `sbtool convert` from the deck's text dumps. Layout (format "splitbottom-snapshots", version 1):
//
//   /                     attributes: format, format_version, units ("si"), source_folder,
//                         scene, kc_N_per_m, scale, speedup, rotation_rate_rad_per_s, timestep_s,
//                         steps, angle_rad, inner_radius_m, split_radius_m, outer_radius_m,
//                         nominal_filling_height_m, shear_line, scene_env (its key=value lines)
//   /particles/<step>     one group per snapshot, <step> the timestep in decimal; attributes
//                         timestep (int64), time_s (timestep * timestep_s: the deck starts the
//                         shear at step 0), units ("si"), source (the dump file), boundary,
//                         box_lo_m, box_hi_m (double[3]); datasets id, type (int64), radius,
//                         mass, x, y, z, vx, vy, vz, omegax, omegay, omegaz (double), each with
//                         a `units` attribute; extra/<name> for further dump columns (in order)
//   /contacts/<step>      the same attributes; datasets id1, id2 (int64), distance, dx, dy, dz
//                         (x(id1) - x(id2)), fnx, fny, fnz, ftx, fty, ftz (forces on id1),
//                         branch (int8, 0-4), max_overlap, pulloff_force (double), with `units`
//                         and `description` attributes; extra/<name> as for particles
//
// Doubles are stored as IEEE 64-bit values, so a frame read back equals the one written. HDF5
// stays out of this header; its automatic error printing is switched off while the library calls
// HDF5 (the setting is process-wide: do not use HDF5 from other threads meanwhile), and every
// HDF5 error becomes a std::runtime_error naming the file and the object.

#include "splitbottom/io/dump_io.hpp"
#include "splitbottom/io/run_info.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace splitbottom {

inline constexpr int kSnapshotFormatVersion = 1;

struct SnapshotWriteOptions {
  int deflate_level = 4; // 0: no compression; 1-9: gzip (with the shuffle filter), lossless
};

// Writes <out>.part and renames it to <out> on commit(), so <out> is never half-written: a writer
// destroyed without commit() (an exception, a failed write) removes <out>.part and leaves any
// existing <out> alone. Frames may come in any order; a timestep may appear once per kind.
class SnapshotWriter {
 public:
  // Throws std::runtime_error when <out>.part cannot be created, std::invalid_argument for a
  // deflate level outside 0-9.
  SnapshotWriter(const std::filesystem::path &out, const RunInfo &run,
                 const SnapshotWriteOptions &options = {});
  SnapshotWriter(SnapshotWriter &&) noexcept;
  SnapshotWriter &operator=(SnapshotWriter &&) noexcept;
  ~SnapshotWriter();

  // Throw std::invalid_argument for a frame whose vectors differ in length, a timestep written
  // before, or an extra column whose name HDF5 cannot hold ('/', '.', empty); std::runtime_error
  // for HDF5 errors. After a failed write the writer only accepts destruction.
  void write(const ParticleFrame &frame);
  void write(const ContactFrame &frame);
  // Closes the file and renames <out>.part to <out> (replacing it). Throws std::runtime_error if
  // that fails or an earlier write failed; <out>.part is then removed.
  void commit();

  const std::filesystem::path &path() const;      // <out>
  const std::filesystem::path &part_path() const; // <out>.part
  std::size_t particle_frames() const;
  std::size_t contact_frames() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// All frames at once.
void write_snapshot_file(const std::filesystem::path &out, const RunInfo &run,
                         const std::vector<ParticleFrame> &particles,
                         const std::vector<ContactFrame> &contacts,
                         const SnapshotWriteOptions &options = {});

// A snapshot file opened for reading. Throws std::runtime_error naming the file (and object) for
// a missing file, a file that is not HDF5 or not a snapshot file (no `format` attribute), a newer
// format version, missing or malformed attributes and datasets, datasets of different lengths
// within a frame, and a timestep that is not in the file.
class SnapshotFile {
 public:
  explicit SnapshotFile(const std::filesystem::path &path);
  SnapshotFile(SnapshotFile &&) noexcept;
  SnapshotFile &operator=(SnapshotFile &&) noexcept;
  ~SnapshotFile();

  const std::filesystem::path &path() const;
  int format_version() const;
  const RunInfo &run_info() const;
  std::vector<std::int64_t> particle_steps() const; // ascending
  std::vector<std::int64_t> contact_steps() const;  // ascending
  ParticleFrame particles(std::int64_t timestep) const;
  ContactFrame contacts(std::int64_t timestep) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace splitbottom
