#include "command_registry.hpp"
#include "progress.hpp"

#include "splitbottom/io/dump_io.hpp"
#include "splitbottom/io/run_info.hpp"
#include "splitbottom/io/run_snapshots.hpp"
#include "splitbottom/io/snapshot_h5.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace sbtool {
namespace {

struct ConvertArgs {
  std::string run;
  std::string out;
  int deflate_level = 4;
  bool quiet = false;
};

namespace fs = std::filesystem;

struct DumpJob {
  std::int64_t step = 0;
  bool contacts = false;
  fs::path path;
};

std::string megabytes(std::uintmax_t bytes)
{
  return fmt::format("{:.1f} MB", bytes / 1e6);
}

// Steps of one kind that the other kind lacks, for a warning.
std::vector<std::int64_t> missing_from(const std::vector<splitbottom::StepFile> &have,
                                       const std::vector<splitbottom::StepFile> &other)
{
  std::set<std::int64_t> steps;
  for (const auto &f : other) steps.insert(f.step);
  std::vector<std::int64_t> out;
  for (const auto &f : have)
    if (!steps.count(f.step)) out.push_back(f.step);
  return out;
}

std::string list(const std::vector<std::int64_t> &steps)
{
  std::string text;
  for (std::size_t k = 0; k < steps.size() && k < 6; ++k) text += fmt::format(" {}", steps[k]);
  if (steps.size() > 6) text += fmt::format(" ... ({} in all)", steps.size());
  return text;
}

CLI::App *add_convert_command(CLI::App &app, ConvertArgs &args)
{
  auto *cmd = app.add_subcommand(
      "convert", "Convert a run folder's text dumps (particles.<step>.dump, contacts.<step>.dump) "
                 "into one HDF5 snapshot file, with the run's parameters as attributes");
  cmd->add_option("--run", args.run,
                  "Run folder of the shear deck (dumps, scene.env, screen.txt or log.lammps)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args.out, "HDF5 file to write (via <out>.part, renamed at the end)")
      ->required();
  cmd->add_option("--deflate", args.deflate_level, "gzip level, 0 (none) to 9")
      ->capture_default_str()
      ->check(CLI::Range(0, 9));
  cmd->add_flag("--quiet", args.quiet, "No progress on standard error");
  return cmd;
}

int run_convert(const ConvertArgs &args)
{
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto run = splitbottom::read_run_info(args.run);
  run.folder =
      fs::absolute(args.run).lexically_normal().string(); // provenance, wherever it is read
  if (run.folder.size() > 1 && run.folder.back() == '/') run.folder.pop_back();
  const auto dumps = splitbottom::find_snapshot_dumps(args.run);
  if (dumps.particles.empty() && dumps.contacts.empty())
    throw std::runtime_error(
        fmt::format("{}: no particles.<step>.dump or contacts.<step>.dump files", args.run));
  for (const auto &[have, lack, other] :
       {std::tuple{&dumps.particles, &dumps.contacts, "contacts"},
        std::tuple{&dumps.contacts, &dumps.particles, "particles"}})
    if (const auto steps = missing_from(*have, *lack); !steps.empty())
      fmt::print(stderr, "sbtool convert: warning: no {} dump at step{}{}\n", other,
                 steps.size() > 1 ? "s" : "", list(steps));

  std::vector<DumpJob> jobs;
  std::uintmax_t text_bytes = 0;
  for (const auto &f : dumps.particles) jobs.push_back({f.step, false, f.path});
  for (const auto &f : dumps.contacts) jobs.push_back({f.step, true, f.path});
  std::stable_sort(jobs.begin(), jobs.end(),
                   [](const DumpJob &a, const DumpJob &b) { return a.step < b.step; });

  splitbottom::SnapshotWriteOptions options;
  options.deflate_level = args.deflate_level;
  splitbottom::SnapshotWriter writer(args.out, run, options);
  std::size_t max_atoms = 0, max_pairs = 0, min_pairs = SIZE_MAX;
  Progress progress("convert", jobs.size(), !args.quiet);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const auto &job = jobs[k];
    text_bytes += fs::file_size(job.path);
    splitbottom::DumpReader reader(job.path);
    bool first = true;
    while (const auto frame = reader.next()) {
      if (first && frame->timestep != job.step)
        throw std::runtime_error(fmt::format(
            "{}:{}: the file name says step {}, its first frame is of timestep {} (renamed?)",
            job.path.string(), frame->line, job.step, frame->timestep));
      first = false;
      if (job.contacts) {
        const auto contacts = splitbottom::to_contact_frame(*frame);
        max_pairs = std::max(max_pairs, contacts.size());
        min_pairs = std::min(min_pairs, contacts.size());
        writer.write(contacts);
      } else {
        const auto particles = splitbottom::to_particle_frame(*frame);
        max_atoms = std::max(max_atoms, particles.size());
        writer.write(particles);
      }
    }
    progress.done(k, fmt::format("step {}", job.step));
  }
  const std::size_t n_particles = writer.particle_frames(), n_contacts = writer.contact_frames();
  writer.commit();

  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const double t0 = static_cast<double>(jobs.front().step) * run.timestep_s;
  const double t1 = static_cast<double>(jobs.back().step) * run.timestep_s;
  fmt::print("wrote {}: {} particle frame{} (up to {} atoms), {} contact frame{}", args.out,
             n_particles, n_particles == 1 ? "" : "s", max_atoms, n_contacts,
             n_contacts == 1 ? "" : "s");
  if (n_contacts > 0) fmt::print(" ({}-{} pairs)", min_pairs, max_pairs);
  fmt::print("\n  steps {}-{} (t = {:.4g}-{:.4g} s), kc = {} N/m, rot = {} rad/s, dt = {} s\n",
             jobs.front().step, jobs.back().step, t0, t1, run.kc_N_per_m,
             run.rotation_rate_rad_per_s, run.timestep_s);
  fmt::print("  {} from {} of text dumps in {:.1f} s\n", megabytes(fs::file_size(args.out)),
             megabytes(text_bytes), seconds);
  return exit_ok;
}

const CommandRegistrar registrar{"convert", add_convert_command, run_convert};

} // namespace

} // namespace sbtool
