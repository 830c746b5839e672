#include "splitbottom/io/run_snapshots.hpp"

#include "io/text_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <system_error>

namespace splitbottom {
namespace {

namespace fs = std::filesystem;

// "<kind>.<digits>.dump" -> digits.
std::optional<std::int64_t> step_of(const std::string &name, const std::string &kind)
{
  const std::string prefix = kind + ".", suffix = ".dump";
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  const std::string digits =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return detail::parse_integer(digits);
}

std::vector<std::int64_t> steps(const std::vector<StepFile> &files)
{
  std::vector<std::int64_t> out;
  for (const auto &f : files) out.push_back(f.step);
  return out;
}

// The frame of `step` in the dump listed for it.
template <class Frame, class Convert>
Frame frame_of(const std::vector<StepFile> &files, std::int64_t step, const fs::path &folder,
               const char *kind, Convert convert)
{
  const auto it =
      std::find_if(files.begin(), files.end(), [&](const StepFile &f) { return f.step == step; });
  if (it == files.end())
    throw std::runtime_error(fmt::format("{}: no {}.{}.dump", folder.string(), kind, step));
  DumpReader reader(it->path);
  while (const auto frame = reader.next())
    if (frame->timestep == step) return convert(*frame);
  throw std::runtime_error(
      fmt::format("{}: no frame of timestep {} in the file", it->path.string(), step));
}

} // namespace

SnapshotDumps find_snapshot_dumps(const fs::path &run_folder)
{
  SnapshotDumps dumps;
  std::error_code ec;
  fs::directory_iterator it(run_folder, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("{}: cannot list the folder: {}", run_folder.string(), ec.message()));
  for (const auto &entry : it) {
    const std::string name = entry.path().filename().string();
    if (const auto step = step_of(name, "particles"))
      dumps.particles.push_back({*step, entry.path()});
    else if (const auto cstep = step_of(name, "contacts"))
      dumps.contacts.push_back({*cstep, entry.path()});
  }
  auto by_step = [](const StepFile &a, const StepFile &b) { return a.step < b.step; };
  std::sort(dumps.particles.begin(), dumps.particles.end(), by_step);
  std::sort(dumps.contacts.begin(), dumps.contacts.end(), by_step);
  return dumps;
}

RunSnapshots::RunSnapshots(const fs::path &path) : path_(path)
{
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    dumps_ = find_snapshot_dumps(path);
    // a folder whose dumps were deleted after `sbtool convert`: its one snapshot file
    if (dumps_->particles.empty() && dumps_->contacts.empty()) {
      std::vector<fs::path> h5;
      for (const auto &e : fs::directory_iterator(path))
        if (e.is_regular_file() && e.path().extension() == ".h5") h5.push_back(e.path());
      if (h5.size() > 1)
        throw std::runtime_error(fmt::format("{}: no dumps and {} snapshot files (*.h5): which "
                                             "one? give it as --run",
                                             path.string(), h5.size()));
      if (h5.size() == 1) {
        file_ = std::make_unique<SnapshotFile>(h5.front());
        dumps_.reset();
      }
    }
  } else if (fs::is_regular_file(path, ec))
    file_ = std::make_unique<SnapshotFile>(path);
  else
    throw std::runtime_error(
        fmt::format("{}: neither a run folder nor a snapshot file", path.string()));
}

RunSnapshots::RunSnapshots(RunSnapshots &&) noexcept = default;
RunSnapshots &RunSnapshots::operator=(RunSnapshots &&) noexcept = default;
RunSnapshots::~RunSnapshots() = default;

const fs::path &RunSnapshots::path() const
{
  return path_;
}
bool RunSnapshots::is_hdf5() const
{
  return file_ != nullptr;
}

std::vector<std::int64_t> RunSnapshots::particle_steps() const
{
  return file_ ? file_->particle_steps() : steps(dumps_->particles);
}

std::vector<std::int64_t> RunSnapshots::contact_steps() const
{
  return file_ ? file_->contact_steps() : steps(dumps_->contacts);
}

ParticleFrame RunSnapshots::particles(std::int64_t step) const
{
  if (file_) return file_->particles(step);
  return frame_of<ParticleFrame>(dumps_->particles, step, path_, "particles",
                                 [](const DumpFrame &f) { return to_particle_frame(f); });
}

ContactFrame RunSnapshots::contacts(std::int64_t step) const
{
  if (file_) return file_->contacts(step);
  return frame_of<ContactFrame>(dumps_->contacts, step, path_, "contacts",
                                [](const DumpFrame &f) { return to_contact_frame(f); });
}

} // namespace splitbottom
