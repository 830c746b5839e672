#include "splitbottom/io/snapshot_h5.hpp"

#include "io/hdf5_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace splitbottom {

using namespace detail; // the HDF5 plumbing of io/hdf5_file.hpp

namespace {

namespace fs = std::filesystem;

constexpr const char *kFormat = "splitbottom-snapshots";

// ---- frames ------------------------------------------------------------------------------------

void check_extra_names(const std::vector<DumpColumn> &extra, const std::string &frame)
{
  for (const auto &column : extra)
    if (column.name.empty() || column.name == "." || column.name.find('/') != std::string::npos)
      throw std::invalid_argument(
          fmt::format("{}: column name '{}' cannot name an HDF5 dataset", frame, column.name));
}

void check_length(std::size_t n, std::size_t got, const std::string &frame, const char *name)
{
  if (got != n)
    throw std::invalid_argument(
        fmt::format("{}: '{}' has {} values, the frame has {} rows", frame, name, got, n));
}

void write_frame_attributes(const Context &ctx, hid_t group, const std::string &object,
                            std::int64_t timestep, double timestep_s, const std::string &source,
                            const DumpBox &box)
{
  write_attribute(ctx, group, object, "timestep", timestep);
  write_attribute(ctx, group, object, "time_s", static_cast<double>(timestep) * timestep_s);
  write_attribute(ctx, group, object, "units", std::string("si"));
  write_attribute(ctx, group, object, "source", source);
  write_attribute(ctx, group, object, "boundary", box.boundary);
  write_attribute(ctx, group, object, "box_lo_m", box.lo);
  write_attribute(ctx, group, object, "box_hi_m", box.hi);
}

void write_extra(const Context &ctx, hid_t group, const std::string &object,
                 const std::vector<DumpColumn> &extra, int deflate_level)
{
  if (extra.empty()) return;
  const auto sub = create_group(ctx, group, object, "extra", true);
  for (const auto &column : extra)
    write_dataset(ctx, sub.get(), join_path(object, "extra"), column.name, column.values,
                  deflate_level);
}

std::vector<DumpColumn> read_extra(const Context &ctx, hid_t group, const std::string &object)
{
  std::vector<DumpColumn> extra;
  if (!link_exists(group, "extra")) return extra;
  const auto path = join_path(object, "extra");
  const auto sub = open_group(ctx, group, path, "extra");
  for (auto &name : link_names(ctx, sub.get(), path, true))
    extra.push_back({name, read_dataset<double>(ctx, sub.get(), path, name)});
  return extra;
}

struct FrameHeader {
  std::string source;
  DumpBox box;
};

FrameHeader read_frame_attributes(const Context &ctx, hid_t group, const std::string &object,
                                  std::int64_t timestep)
{
  const auto stored = read_number_attribute<std::int64_t>(ctx, group, object, "timestep");
  if (stored != timestep)
    ctx.fail(object, fmt::format("attribute timestep = {} differs from the group name", stored));
  FrameHeader h;
  h.source = read_string_attribute(ctx, group, object, "source");
  h.box.boundary = read_string_attribute(ctx, group, object, "boundary");
  h.box.lo = read_vector_attribute(ctx, group, object, "box_lo_m");
  h.box.hi = read_vector_attribute(ctx, group, object, "box_hi_m");
  return h;
}

void check_read_length(const Context &ctx, const std::string &object, std::size_t n,
                       std::size_t got, const char *name, const char *reference)
{
  if (got != n)
    ctx.fail(object,
             fmt::format("dataset '{}' has {} values, '{}' has {}", name, got, reference, n));
}

// The particle datasets: name, member, units.
struct ParticleColumn {
  const char *name;
  std::vector<double> ParticleFrame::*member;
  const char *units;
};
const ParticleColumn kParticleColumns[] = {
    {"radius", &ParticleFrame::radius_m, "m"},
    {"mass", &ParticleFrame::mass_kg, "kg"},
    {"x", &ParticleFrame::x_m, "m"},
    {"y", &ParticleFrame::y_m, "m"},
    {"z", &ParticleFrame::z_m, "m"},
    {"vx", &ParticleFrame::vx_m_per_s, "m/s"},
    {"vy", &ParticleFrame::vy_m_per_s, "m/s"},
    {"vz", &ParticleFrame::vz_m_per_s, "m/s"},
    {"omegax", &ParticleFrame::omegax_rad_per_s, "rad/s"},
    {"omegay", &ParticleFrame::omegay_rad_per_s, "rad/s"},
    {"omegaz", &ParticleFrame::omegaz_rad_per_s, "rad/s"},
};

struct ContactColumn {
  const char *name;
  std::vector<double> ContactFrame::*member;
  const char *units;
  const char *description;
};
const ContactColumn kContactColumns[] = {
    {"distance", &ContactFrame::distance_m, "m", "centre distance (pair/local dist)"},
    {"dx", &ContactFrame::dx_m, "m", "x(id1) - x(id2)"},
    {"dy", &ContactFrame::dy_m, "m", "y(id1) - y(id2)"},
    {"dz", &ContactFrame::dz_m, "m", "z(id1) - z(id2)"},
    {"fnx", &ContactFrame::fnx_N, "N", "normal force on id1, x (pair/local fx)"},
    {"fny", &ContactFrame::fny_N, "N", "normal force on id1, y (pair/local fy)"},
    {"fnz", &ContactFrame::fnz_N, "N", "normal force on id1, z (pair/local fz)"},
    {"ftx", &ContactFrame::ftx_N, "N", "tangential force on id1, x (pair/local p1)"},
    {"fty", &ContactFrame::fty_N, "N", "tangential force on id1, y (pair/local p2)"},
    {"ftz", &ContactFrame::ftz_N, "N", "tangential force on id1, z (pair/local p3)"},
    {"max_overlap", &ContactFrame::max_overlap_m, "m",
     "largest overlap of the contact, dm (pair/local p14)"},
    {"pulloff_force", &ContactFrame::pulloff_force_N, "N",
     "pull-off force at dm, <= 0 (pair/local p15)"},
};

std::string step_name(std::int64_t step)
{
  return std::to_string(step);
}

std::vector<std::int64_t> steps_of(const Context &ctx, hid_t file, const char *kind)
{
  const std::string object = fmt::format("/{}", kind);
  if (!link_exists(file, kind)) ctx.fail(object, "missing group (not a snapshot file?)");
  const auto group = open_group(ctx, file, object, kind);
  std::vector<std::int64_t> steps;
  for (const auto &name : link_names(ctx, group.get(), object, false)) {
    std::int64_t step = 0;
    const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), step);
    if (ec != std::errc() || end != name.data() + name.size())
      ctx.fail(join_path(object, name), "group name is not a timestep");
    steps.push_back(step);
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

std::string list_steps(const std::vector<std::int64_t> &steps)
{
  if (steps.empty()) return "none";
  if (steps.size() <= 8) return fmt::format("{}", fmt::join(steps, " "));
  return fmt::format("{} {} {} ... {} ({} in all)", steps[0], steps[1], steps[2], steps.back(),
                     steps.size());
}

// scene.env entries as key=value lines, and back.
std::string join_env(const std::vector<std::pair<std::string, std::string>> &entries)
{
  std::string text;
  for (const auto &[key, value] : entries) text += key + "=" + value + "\n";
  return text;
}

std::vector<std::pair<std::string, std::string>> split_env(const Context &ctx,
                                                           const std::string &text)
{
  std::vector<std::pair<std::string, std::string>> entries;
  std::size_t pos = 0;
  while (pos < text.size()) {
    auto end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    const auto eq = line.find('=');
    if (eq == std::string::npos) ctx.fail("/", "malformed attribute 'scene_env'");
    entries.emplace_back(line.substr(0, eq), line.substr(eq + 1));
    pos = end + 1;
  }
  return entries;
}

void check_env_entries(const std::vector<std::pair<std::string, std::string>> &entries)
{
  for (const auto &[key, value] : entries)
    if (key.empty() || key.find_first_of("=\n") != std::string::npos ||
        value.find('\n') != std::string::npos)
      throw std::invalid_argument(
          fmt::format("scene.env entry '{}' cannot be stored (keys need no '=' or newline, "
                      "values no newline)",
                      key));
}

} // namespace

// ---- SnapshotWriter ----------------------------------------------------------------------------

struct SnapshotWriter::State {
  fs::path out;
  fs::path part;
  Context ctx;
  SnapshotWriteOptions options;
  double timestep_s = 0.0;
  Handle file;
  Handle particles;
  Handle contacts;
  std::set<std::int64_t> particle_steps;
  std::set<std::int64_t> contact_steps;
  bool committed = false;
  bool failed = false;

  State(fs::path out_path, fs::path part_path)
      : out(std::move(out_path)), part(std::move(part_path)), ctx(part.string())
  {
  }
  ~State()
  {
    const QuietHdf5 quiet;
    particles.reset();
    contacts.reset();
    file.reset();
    if (!committed) {
      std::error_code ignored;
      fs::remove(part, ignored);
    }
  }

  // Runs an HDF5 write; an HDF5 error leaves the file unusable.
  template <class F> void guarded(F &&write)
  {
    if (committed) throw std::logic_error(fmt::format("{}: already committed", out.string()));
    if (failed)
      throw std::runtime_error(
          fmt::format("{}: an earlier write failed; the file is abandoned", part.string()));
    const QuietHdf5 quiet;
    try {
      write();
    } catch (const std::invalid_argument &) {
      throw; // checked before anything was written
    } catch (...) {
      failed = true;
      throw;
    }
  }
};

SnapshotWriter::SnapshotWriter(const fs::path &out, const RunInfo &run,
                               const SnapshotWriteOptions &options)
{
  if (options.deflate_level < 0 || options.deflate_level > 9)
    throw std::invalid_argument(
        fmt::format("deflate level {} is not in 0-9", options.deflate_level));
  check_env_entries(run.scene_env);
  fs::path part = out;
  part += ".part";
  state_ = std::make_unique<State>(out, part);
  auto &s = *state_;
  s.options = options;
  s.timestep_s = run.timestep_s;
  const QuietHdf5 quiet;
  const auto &ctx = s.ctx;
  if (options.deflate_level > 0 && H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0)
    ctx.fail("", "this HDF5 library has no deflate filter: use deflate level 0");
  const auto fapl =
      ctx.check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "", "create a file access property list");
  ctx.check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), "", "set the close degree");
  s.file = ctx.check(H5Fcreate(part.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, "",
                     "create the HDF5 file");
  const hid_t root = s.file.get();
  write_attribute(ctx, root, "/", "format", std::string(kFormat));
  write_attribute(ctx, root, "/", "format_version", std::int64_t{kSnapshotFormatVersion});
  write_attribute(ctx, root, "/", "units", std::string("si"));
  write_attribute(ctx, root, "/", "source_folder", run.folder);
  write_attribute(ctx, root, "/", "scene", run.scene);
  write_attribute(ctx, root, "/", "kc_N_per_m", run.kc_N_per_m);
  write_attribute(ctx, root, "/", "scale", run.scale);
  write_attribute(ctx, root, "/", "speedup", run.speedup);
  write_attribute(ctx, root, "/", "rotation_rate_rad_per_s", run.rotation_rate_rad_per_s);
  write_attribute(ctx, root, "/", "timestep_s", run.timestep_s);
  write_attribute(ctx, root, "/", "steps", run.steps);
  write_attribute(ctx, root, "/", "angle_rad", run.angle_rad);
  write_attribute(ctx, root, "/", "inner_radius_m", run.cell.inner_radius_m);
  write_attribute(ctx, root, "/", "split_radius_m", run.cell.split_radius_m);
  write_attribute(ctx, root, "/", "outer_radius_m", run.cell.outer_radius_m);
  write_attribute(ctx, root, "/", "nominal_filling_height_m", run.cell.nominal_filling_height_m);
  write_attribute(ctx, root, "/", "shear_line", run.shear_line);
  write_attribute(ctx, root, "/", "scene_env", join_env(run.scene_env));
  // the run's parameter set (parameters.txt), when it has one
  if (run.parameters)
    write_attribute(ctx, root, "/", "parameters", join_env(run.parameters->entries));
  s.particles = create_group(ctx, root, "/", "particles");
  s.contacts = create_group(ctx, root, "/", "contacts");
}

SnapshotWriter::SnapshotWriter(SnapshotWriter &&) noexcept = default;
SnapshotWriter &SnapshotWriter::operator=(SnapshotWriter &&) noexcept = default;
SnapshotWriter::~SnapshotWriter() = default;

const fs::path &SnapshotWriter::path() const
{
  return state_->out;
}
const fs::path &SnapshotWriter::part_path() const
{
  return state_->part;
}
std::size_t SnapshotWriter::particle_frames() const
{
  return state_->particle_steps.size();
}
std::size_t SnapshotWriter::contact_frames() const
{
  return state_->contact_steps.size();
}

void SnapshotWriter::write(const ParticleFrame &frame)
{
  auto &s = *state_;
  s.guarded([&] {
    const std::string object = fmt::format("/particles/{}", frame.timestep);
    const std::string what = fmt::format("{} (from {})", object, frame.source);
    const std::size_t n = frame.id.size();
    check_length(n, frame.type.size(), what, "type");
    for (const auto &c : kParticleColumns) check_length(n, (frame.*c.member).size(), what, c.name);
    for (const auto &c : frame.extra) check_length(n, c.values.size(), what, c.name.c_str());
    check_extra_names(frame.extra, what);
    if (s.particle_steps.count(frame.timestep))
      throw std::invalid_argument(fmt::format("{}: timestep written twice", what));

    const auto &ctx = s.ctx;
    const int level = s.options.deflate_level;
    const auto group =
        create_group(ctx, s.particles.get(), "/particles", step_name(frame.timestep));
    write_frame_attributes(ctx, group.get(), object, frame.timestep, s.timestep_s, frame.source,
                           frame.box);
    write_dataset(ctx, group.get(), object, "id", frame.id, level);
    write_dataset(ctx, group.get(), object, "type", frame.type, level);
    for (const auto &c : kParticleColumns)
      write_dataset(ctx, group.get(), object, c.name, frame.*c.member, level, {c.units, nullptr});
    write_extra(ctx, group.get(), object, frame.extra, level);
    s.particle_steps.insert(frame.timestep);
  });
}

void SnapshotWriter::write(const ContactFrame &frame)
{
  auto &s = *state_;
  s.guarded([&] {
    const std::string object = fmt::format("/contacts/{}", frame.timestep);
    const std::string what = fmt::format("{} (from {})", object, frame.source);
    const std::size_t n = frame.id1.size();
    check_length(n, frame.id2.size(), what, "id2");
    check_length(n, frame.branch.size(), what, "branch");
    for (const auto &c : kContactColumns) check_length(n, (frame.*c.member).size(), what, c.name);
    for (const auto &c : frame.extra) check_length(n, c.values.size(), what, c.name.c_str());
    check_extra_names(frame.extra, what);
    if (s.contact_steps.count(frame.timestep))
      throw std::invalid_argument(fmt::format("{}: timestep written twice", what));

    const auto &ctx = s.ctx;
    const int level = s.options.deflate_level;
    const auto group = create_group(ctx, s.contacts.get(), "/contacts", step_name(frame.timestep));
    write_frame_attributes(ctx, group.get(), object, frame.timestep, s.timestep_s, frame.source,
                           frame.box);
    write_dataset(ctx, group.get(), object, "id1", frame.id1, level,
                  {nullptr, "atom id of the first grain (property/local patom1)"});
    write_dataset(ctx, group.get(), object, "id2", frame.id2, level,
                  {nullptr, "atom id of the second grain (property/local patom2)"});
    for (const auto &c : kContactColumns)
      write_dataset(ctx, group.get(), object, c.name, frame.*c.member, level,
                    {c.units, c.description});
    std::vector<std::int8_t> branch(n);
    for (std::size_t k = 0; k < n; ++k) branch[k] = static_cast<std::int8_t>(frame.branch[k]);
    write_dataset(ctx, group.get(), object, "branch", branch, level,
                  {nullptr, "luding branch (pair/local p13): 0 none (not touching), 1 loading, "
                            "2 unloading, 3 limit, 4 adhesive"});
    write_extra(ctx, group.get(), object, frame.extra, level);
    s.contact_steps.insert(frame.timestep);
  });
}

void SnapshotWriter::commit()
{
  auto &s = *state_;
  if (s.committed) return;
  if (s.failed)
    throw std::runtime_error(fmt::format("{}: an earlier write failed; nothing was written to {}",
                                         s.part.string(), s.out.string()));
  {
    const QuietHdf5 quiet;
    s.particles.reset();
    s.contacts.reset();
    if (s.file.close() < 0) {
      s.failed = true;
      s.ctx.hdf5_failed("", "close the file");
    }
  }
  std::error_code ec;
  fs::rename(s.part, s.out, ec);
  if (ec) {
    s.failed = true;
    throw std::runtime_error(
        fmt::format("{}: cannot rename to {}: {}", s.part.string(), s.out.string(), ec.message()));
  }
  s.committed = true;
}

void write_snapshot_file(const fs::path &out, const RunInfo &run,
                         const std::vector<ParticleFrame> &particles,
                         const std::vector<ContactFrame> &contacts,
                         const SnapshotWriteOptions &options)
{
  SnapshotWriter writer(out, run, options);
  for (const auto &frame : particles) writer.write(frame);
  for (const auto &frame : contacts) writer.write(frame);
  writer.commit();
}

// ---- SnapshotFile ------------------------------------------------------------------------------

struct SnapshotFile::State {
  fs::path path;
  Context ctx;
  Handle file;
  int version = 0;
  RunInfo run;

  explicit State(fs::path p) : path(std::move(p)), ctx(path.string()) {}
  ~State()
  {
    const QuietHdf5 quiet;
    file.reset();
  }
};

SnapshotFile::SnapshotFile(const fs::path &path) : state_(std::make_unique<State>(path))
{
  auto &s = *state_;
  const auto &ctx = s.ctx;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) ctx.fail("", "cannot open: no such file");
  const QuietHdf5 quiet;
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 == 0) ctx.fail("", "not an HDF5 file");
  if (is_hdf5 < 0) ctx.hdf5_failed("", "open the file");
  const auto fapl =
      ctx.check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "", "create a file access property list");
  ctx.check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), "", "set the close degree");
  s.file = ctx.check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose, "",
                     "open the HDF5 file");
  const hid_t root = s.file.get();
  if (H5Aexists(root, "format") <= 0 ||
      read_string_attribute(ctx, root, "/", "format") != std::string(kFormat))
    ctx.fail("", fmt::format("not a snapshot file (no root attribute format = \"{}\")", kFormat));
  s.version =
      static_cast<int>(read_number_attribute<std::int64_t>(ctx, root, "/", "format_version"));
  if (s.version < 1 || s.version > kSnapshotFormatVersion)
    ctx.fail("", fmt::format("snapshot format version {} (this reader knows 1-{})", s.version,
                             kSnapshotFormatVersion));
  RunInfo &run = s.run;
  run.folder = read_string_attribute(ctx, root, "/", "source_folder");
  run.scene = read_string_attribute(ctx, root, "/", "scene");
  run.kc_N_per_m = read_number_attribute<double>(ctx, root, "/", "kc_N_per_m");
  run.scale = read_number_attribute<double>(ctx, root, "/", "scale");
  run.speedup = read_number_attribute<double>(ctx, root, "/", "speedup");
  run.rotation_rate_rad_per_s =
      read_number_attribute<double>(ctx, root, "/", "rotation_rate_rad_per_s");
  run.timestep_s = read_number_attribute<double>(ctx, root, "/", "timestep_s");
  run.steps = read_number_attribute<std::int64_t>(ctx, root, "/", "steps");
  run.angle_rad = read_number_attribute<double>(ctx, root, "/", "angle_rad");
  run.cell.inner_radius_m = read_number_attribute<double>(ctx, root, "/", "inner_radius_m");
  run.cell.split_radius_m = read_number_attribute<double>(ctx, root, "/", "split_radius_m");
  run.cell.outer_radius_m = read_number_attribute<double>(ctx, root, "/", "outer_radius_m");
  run.cell.nominal_filling_height_m =
      read_number_attribute<double>(ctx, root, "/", "nominal_filling_height_m");
  run.shear_line = read_string_attribute(ctx, root, "/", "shear_line");
  run.scene_env = split_env(ctx, read_string_attribute(ctx, root, "/", "scene_env"));
  if (H5Aexists(root, "parameters") > 0) {
    std::istringstream text(read_string_attribute(ctx, root, "/", "parameters"));
    run.parameters = parse_run_parameters(text, path.string() + ":/parameters");
    run.cell.sectors = run.parameters->cell.sectors;
  }
}

SnapshotFile::SnapshotFile(SnapshotFile &&) noexcept = default;
SnapshotFile &SnapshotFile::operator=(SnapshotFile &&) noexcept = default;
SnapshotFile::~SnapshotFile() = default;

const fs::path &SnapshotFile::path() const
{
  return state_->path;
}
int SnapshotFile::format_version() const
{
  return state_->version;
}
const RunInfo &SnapshotFile::run_info() const
{
  return state_->run;
}

std::vector<std::int64_t> SnapshotFile::particle_steps() const
{
  const QuietHdf5 quiet;
  return steps_of(state_->ctx, state_->file.get(), "particles");
}

std::vector<std::int64_t> SnapshotFile::contact_steps() const
{
  const QuietHdf5 quiet;
  return steps_of(state_->ctx, state_->file.get(), "contacts");
}

namespace {

Handle open_frame(const Context &ctx, hid_t file, const char *kind, std::int64_t step,
                  const std::vector<std::int64_t> &steps)
{
  const std::string name = fmt::format("{}/{}", kind, step);
  if (std::find(steps.begin(), steps.end(), step) == steps.end())
    ctx.fail("",
             fmt::format("no {} at timestep {} (the file has: {})", kind, step, list_steps(steps)));
  return open_group(ctx, file, "/" + name, name);
}

} // namespace

ParticleFrame SnapshotFile::particles(std::int64_t timestep) const
{
  const auto &ctx = state_->ctx;
  const QuietHdf5 quiet;
  const auto group = open_frame(ctx, state_->file.get(), "particles", timestep,
                                steps_of(ctx, state_->file.get(), "particles"));
  const std::string object = fmt::format("/particles/{}", timestep);
  const auto header = read_frame_attributes(ctx, group.get(), object, timestep);
  ParticleFrame p;
  p.source = header.source;
  p.timestep = timestep;
  p.box = header.box;
  p.id = read_dataset<std::int64_t>(ctx, group.get(), object, "id");
  p.type = read_dataset<std::int64_t>(ctx, group.get(), object, "type");
  const std::size_t n = p.id.size();
  check_read_length(ctx, object, n, p.type.size(), "type", "id");
  for (const auto &c : kParticleColumns) {
    p.*c.member = read_dataset<double>(ctx, group.get(), object, c.name);
    check_read_length(ctx, object, n, (p.*c.member).size(), c.name, "id");
  }
  p.extra = read_extra(ctx, group.get(), object);
  for (const auto &c : p.extra)
    check_read_length(ctx, object, n, c.values.size(), c.name.c_str(), "id");
  return p;
}

ContactFrame SnapshotFile::contacts(std::int64_t timestep) const
{
  const auto &ctx = state_->ctx;
  const QuietHdf5 quiet;
  const auto group = open_frame(ctx, state_->file.get(), "contacts", timestep,
                                steps_of(ctx, state_->file.get(), "contacts"));
  const std::string object = fmt::format("/contacts/{}", timestep);
  const auto header = read_frame_attributes(ctx, group.get(), object, timestep);
  ContactFrame c;
  c.source = header.source;
  c.timestep = timestep;
  c.box = header.box;
  c.id1 = read_dataset<std::int64_t>(ctx, group.get(), object, "id1");
  c.id2 = read_dataset<std::int64_t>(ctx, group.get(), object, "id2");
  const std::size_t n = c.id1.size();
  check_read_length(ctx, object, n, c.id2.size(), "id2", "id1");
  for (const auto &col : kContactColumns) {
    c.*col.member = read_dataset<double>(ctx, group.get(), object, col.name);
    check_read_length(ctx, object, n, (c.*col.member).size(), col.name, "id1");
  }
  const auto branch = read_dataset<std::int8_t>(ctx, group.get(), object, "branch");
  check_read_length(ctx, object, n, branch.size(), "branch", "id1");
  c.branch.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (branch[k] < 0 || branch[k] > 4)
      ctx.fail(object + "/branch", fmt::format("value {} at row {} is not 0-4", branch[k], k));
    c.branch[k] = static_cast<ContactBranch>(branch[k]);
  }
  c.extra = read_extra(ctx, group.get(), object);
  for (const auto &e : c.extra)
    check_read_length(ctx, object, n, e.values.size(), e.name.c_str(), "id1");
  return c;
}

} // namespace splitbottom
