#pragma once

// A run's snapshots, read the same way from either of their two forms: the text dumps the shear
// deck writes in its run folder (particles.<step>.dump, contacts.<step>.dump), or the HDF5 file
// `sbtool convert` makes of them (snapshot_h5.hpp).

#include "splitbottom/io/dump_io.hpp"
#include "splitbottom/io/snapshot_h5.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace splitbottom {

struct StepFile {
  std::int64_t step = 0; // from the file name
  std::filesystem::path path;
};

// The dumps of a run folder, each kind in ascending step order. Only names of the form
// <kind>.<digits>.dump count. Throws std::runtime_error for a folder that cannot be listed.
struct SnapshotDumps {
  std::vector<StepFile> particles;
  std::vector<StepFile> contacts;
};
SnapshotDumps find_snapshot_dumps(const std::filesystem::path &run_folder);

class RunSnapshots {
 public:
  // A folder: its dumps (one frame per file, as the deck writes them), or, when it has none, its
  // one snapshot file (*.h5); a file: a snapshot file. Throws std::runtime_error for a path that
  // is neither, a folder without dumps but with several *.h5 files, or as SnapshotFile does.
  explicit RunSnapshots(const std::filesystem::path &path);
  RunSnapshots(RunSnapshots &&) noexcept;
  RunSnapshots &operator=(RunSnapshots &&) noexcept;
  ~RunSnapshots();

  const std::filesystem::path &path() const;
  bool is_hdf5() const;
  std::vector<std::int64_t> particle_steps() const; // ascending
  std::vector<std::int64_t> contact_steps() const;
  // The frame of that timestep. Throws std::runtime_error when there is none, or as the readers.
  ParticleFrame particles(std::int64_t step) const;
  ContactFrame contacts(std::int64_t step) const;

 private:
  std::filesystem::path path_;
  std::optional<SnapshotDumps> dumps_;
  std::unique_ptr<SnapshotFile> file_;
};

} // namespace splitbottom
