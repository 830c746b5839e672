#include "splitbottom/dump_io.hpp"

#include "text_input.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <istream>
#include <stdexcept>
#include <utility>

namespace splitbottom {
namespace {

using detail::excerpt;
using detail::fail;
using detail::LineReader;
using detail::parse_integer;
using detail::parse_number;
using detail::parse_real;
using detail::split_words;

constexpr std::string_view kItem = "ITEM:";

bool is_item(std::string_view line)
{
  const auto first = line.find_first_not_of(" \t");
  return first != std::string_view::npos && line.substr(first, kItem.size()) == kItem;
}

// What follows "ITEM:", trimmed.
std::string_view item_of(std::string_view line)
{
  line.remove_prefix(line.find(kItem) + kItem.size());
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = line.find_last_not_of(" \t\r");
  return line.substr(first, last - first + 1);
}

bool starts_with(std::string_view text, std::string_view prefix)
{
  return text.substr(0, prefix.size()) == prefix;
}

// Doubles hold integers exactly up to 2^53.
constexpr double kMaxExactInteger = 9007199254740992.0;

std::optional<std::int64_t> as_integer(double v)
{
  if (!(std::abs(v) <= kMaxExactInteger) || v != std::floor(v)) return std::nullopt;
  return static_cast<std::int64_t>(v);
}

} // namespace

bool operator==(const DumpBox &a, const DumpBox &b)
{
  return a.boundary == b.boundary && a.lo == b.lo && a.hi == b.hi;
}

bool operator==(const DumpColumn &a, const DumpColumn &b)
{
  return a.name == b.name && a.values == b.values;
}

std::vector<double> DumpFrame::column_values(std::size_t column) const
{
  std::vector<double> out(n_rows);
  const std::size_t n_columns = columns.size();
  for (std::size_t r = 0; r < n_rows; ++r) out[r] = values[r * n_columns + column];
  return out;
}

std::optional<std::size_t> DumpFrame::find_column(std::string_view name) const
{
  return detail::find_name(columns, name);
}

std::size_t DumpFrame::column(std::string_view name) const
{
  if (const auto k = find_column(name)) return *k;
  fail(source, line,
       fmt::format("no column '{}' in the frame of timestep {} (it has: {})", name, timestep,
                   fmt::join(columns, " ")));
}

// ---- DumpReader --------------------------------------------------------------------------------

struct DumpReader::State {
  std::unique_ptr<std::ifstream> file; // when the reader opened the file itself
  std::istream *in = nullptr;
  std::string source;
  LineReader lines;
  std::vector<std::string_view> words;
  std::string units;
  std::size_t frames = 0;
  // the previous frame, for messages
  std::int64_t last_timestep = 0;
  std::size_t last_line = 0;
  std::size_t last_rows = 0;
  std::string last_label;

  State(std::istream &stream, std::string name)
      : in(&stream), source(std::move(name)), lines(stream)
  {
  }

  [[noreturn]] void fail_here(const std::string &problem) const
  {
    fail(source, lines.number(), problem);
  }

  // The next line of a frame's header: it must exist and be complete.
  std::string_view header_line(const DumpFrame &frame, std::string_view what)
  {
    if (!lines.next()) {
      if (lines.bad()) fail_here("read error");
      fail(source, frame.line,
           fmt::format("the file ends inside the frame header, before {} (truncated file: the "
                       "run was cut short or is still writing)",
                       what));
    }
    if (!lines.terminated())
      fail_here(fmt::format("the file ends inside the frame header, in {} '{}' (truncated file: "
                            "the run was cut short or is still writing)",
                            what, excerpt(lines.text())));
    return lines.text();
  }

  // An "ITEM: <name>..." header line; returns what follows "ITEM:".
  std::string_view item_line(const DumpFrame &frame, std::string_view expected)
  {
    const auto text = header_line(frame, fmt::format("'ITEM: {}'", expected));
    if (!is_item(text))
      fail_here(fmt::format("expected 'ITEM: {}', found '{}'", expected, excerpt(text)));
    return item_of(text);
  }

  std::optional<DumpFrame> next();
};

std::optional<DumpFrame> DumpReader::State::next()
{
  // Blank lines between frames are harmless.
  do {
    if (!lines.next()) {
      if (lines.bad()) fail_here("read error");
      if (frames == 0) fail(source, 0, "empty file: not a LAMMPS text dump");
      return std::nullopt;
    }
    split_words(lines.text(), words);
  } while (words.empty());

  DumpFrame frame;
  frame.source = source;
  frame.line = lines.number();
  frame.units = units;
  const std::string_view first = lines.text();
  if (!is_item(first)) {
    if (frames == 0)
      fail_here(fmt::format("not a LAMMPS text dump: the first line should be 'ITEM: TIMESTEP', "
                            "found '{}' (binary and gzipped dumps are not read)",
                            excerpt(first)));
    fail_here(fmt::format("expected the next frame's 'ITEM: TIMESTEP', found '{}' (more rows "
                          "than the frame at line {} (timestep {}) announced, {} {}?)",
                          excerpt(first), last_line, last_timestep, last_rows, last_label));
  }
  if (!lines.terminated())
    fail_here(fmt::format("the file ends in the middle of '{}' (truncated file: the run was cut "
                          "short or is still writing)",
                          excerpt(first)));

  // Optional items before TIMESTEP.
  std::string_view item = item_of(first);
  auto not_a_dump = [&](std::string_view found) {
    fail_here(fmt::format("{}expected 'ITEM: TIMESTEP', found 'ITEM: {}'",
                          frames == 0 ? "not a LAMMPS text dump: " : "", excerpt(found)));
  };
  while (item != "TIMESTEP") {
    if (item == "UNITS") {
      const auto text = header_line(frame, "the unit style");
      split_words(text, words);
      if (words.size() != 1)
        fail_here(
            fmt::format("expected one unit style after 'ITEM: UNITS', found '{}'", excerpt(text)));
      units = std::string(words[0]);
      frame.units = units;
    } else if (item == "TIME") {
      const auto text = header_line(frame, "the time");
      split_words(text, words);
      const auto t = words.size() == 1 ? parse_real(words[0]) : std::nullopt;
      if (!t)
        fail_here(fmt::format("expected a time after 'ITEM: TIME', found '{}'", excerpt(text)));
      frame.time = *t;
    } else {
      not_a_dump(item);
    }
    const auto text = header_line(frame, "'ITEM: TIMESTEP'");
    if (!is_item(text))
      fail_here(fmt::format("expected 'ITEM: TIMESTEP', found '{}'", excerpt(text)));
    item = item_of(text);
  }

  {
    const auto text = header_line(frame, "the timestep");
    split_words(text, words);
    const auto step = words.size() == 1 ? parse_integer(words[0]) : std::nullopt;
    if (!step)
      fail_here(fmt::format("expected an integer timestep after 'ITEM: TIMESTEP', found '{}'",
                            excerpt(text)));
    frame.timestep = *step;
    if (frames > 0 && frame.timestep <= last_timestep)
      fail_here(fmt::format("timestep {} does not follow the previous frame's {} (frames must be "
                            "in time order; was the file appended to by another run?)",
                            frame.timestep, last_timestep));
  }

  std::size_t n_rows = 0;
  {
    const auto number_of = item_line(frame, "NUMBER OF ATOMS' or 'ITEM: NUMBER OF ENTRIES");
    if (!starts_with(number_of, "NUMBER OF "))
      fail_here(fmt::format("expected 'ITEM: NUMBER OF ATOMS' or 'ITEM: NUMBER OF ENTRIES', "
                            "found 'ITEM: {}'",
                            excerpt(number_of)));
    split_words(number_of.substr(10), words);
    if (words.size() != 1)
      fail_here(fmt::format("malformed 'ITEM: {}': expected one label after NUMBER OF",
                            excerpt(number_of)));
    frame.label = std::string(words[0]);
    const auto text = header_line(frame, "the number of rows");
    split_words(text, words);
    const auto n = words.size() == 1 ? parse_integer(words[0]) : std::nullopt;
    if (!n || *n < 0)
      fail_here(
          fmt::format("expected a number of {} >= 0, found '{}'", frame.label, excerpt(text)));
    n_rows = static_cast<std::size_t>(*n);
  }

  {
    const auto bounds = item_line(frame, "BOX BOUNDS");
    if (!starts_with(bounds, "BOX BOUNDS"))
      fail_here(fmt::format("expected 'ITEM: BOX BOUNDS', found 'ITEM: {}'", excerpt(bounds)));
    split_words(bounds.substr(10), words);
    if (!words.empty() && (words[0] == "xy" || words[0] == "abc"))
      fail_here("triclinic box: only orthogonal boxes are supported");
    if (words.size() != 3)
      fail_here(fmt::format("expected three boundary flags after BOX BOUNDS (e.g. 'ff ff fm'), "
                            "found '{}'",
                            excerpt(bounds.substr(10))));
    frame.box.boundary = fmt::format("{} {} {}", words[0], words[1], words[2]);
    const char *axis = "xyz";
    for (int d = 0; d < 3; ++d) {
      const auto text = header_line(frame, fmt::format("the {} bounds", axis[d]));
      split_words(text, words);
      const auto lo = words.size() == 2 ? parse_real(words[0]) : std::nullopt;
      const auto hi = words.size() == 2 ? parse_real(words[1]) : std::nullopt;
      if (!lo || !hi)
        fail_here(
            fmt::format("expected the box's {0}lo {0}hi, found '{1}'", axis[d], excerpt(text)));
      frame.box.lo[d] = *lo;
      frame.box.hi[d] = *hi;
    }
  }

  {
    const auto columns = item_line(frame, frame.label + " <columns>");
    split_words(columns, words);
    if (words.empty() || words[0] != frame.label)
      fail_here(fmt::format("expected 'ITEM: {} <columns>' (the label of NUMBER OF), found "
                            "'ITEM: {}'",
                            frame.label, excerpt(columns)));
    if (words.size() < 2) fail_here(fmt::format("'ITEM: {}' names no columns", frame.label));
    for (std::size_t k = 1; k < words.size(); ++k) frame.columns.emplace_back(words[k]);
  }

  const std::size_t n_columns = frame.columns.size();
  frame.first_row_line = lines.number() + 1;
  // A corrupt count must not make us reserve terabytes: grow beyond a few million rows as read.
  frame.values.reserve(std::min<std::size_t>(n_rows, std::size_t{1} << 22) * n_columns);
  const std::string what = frame.label == "ATOMS" ? "atoms" : frame.label;
  auto truncated = [&](std::size_t rows) {
    return fmt::format("the frame at line {} (timestep {}) announced {} {}, the file ends after "
                       "{} (truncated file: the run was cut short or is still writing)",
                       frame.line, frame.timestep, n_rows, what, rows);
  };
  for (std::size_t row = 0; row < n_rows; ++row) {
    if (!lines.next()) {
      if (lines.bad()) fail_here("read error");
      fail(source, frame.line, truncated(row));
    }
    const std::string_view text = lines.text();
    if (!lines.terminated())
      fail_here(fmt::format("line cut off: {} (the last line has no newline)", truncated(row)));
    split_words(text, words);
    if (words.size() != n_columns) {
      if (is_item(text))
        fail_here(fmt::format("the frame at line {} (timestep {}) announced {} {}, but a new "
                              "frame starts after {} rows",
                              frame.line, frame.timestep, n_rows, what, row));
      fail_here(fmt::format("expected {} fields ({}), found {}", n_columns,
                            fmt::join(frame.columns, " "), words.size()));
    }
    for (std::size_t c = 0; c < n_columns; ++c) {
      const auto v = parse_number(words[c]);
      if (!v)
        fail_here(fmt::format("non-numeric or out-of-range value '{}' in column '{}'",
                              excerpt(words[c]), frame.columns[c]));
      if (!std::isfinite(*v))
        fail_here(fmt::format("non-finite value '{}' in column '{}' (did the run blow up?)",
                              excerpt(words[c]), frame.columns[c]));
      frame.values.push_back(*v);
    }
  }
  frame.n_rows = n_rows;

  ++frames;
  last_timestep = frame.timestep;
  last_line = frame.line;
  last_rows = n_rows;
  last_label = what;
  return frame;
}

DumpReader::DumpReader(const std::filesystem::path &path)
{
  auto file = std::make_unique<std::ifstream>(path);
  if (!*file) throw std::runtime_error(fmt::format("{}: cannot open dump file", path.string()));
  state_ = std::make_unique<State>(*file, path.string());
  state_->file = std::move(file);
}

DumpReader::DumpReader(std::istream &in, std::string source_name)
    : state_(std::make_unique<State>(in, std::move(source_name)))
{
}

DumpReader::DumpReader(DumpReader &&) noexcept = default;
DumpReader &DumpReader::operator=(DumpReader &&) noexcept = default;
DumpReader::~DumpReader() = default;

std::optional<DumpFrame> DumpReader::next()
{
  return state_->next();
}
const std::string &DumpReader::source() const
{
  return state_->source;
}

std::vector<DumpFrame> read_dump_file(const std::filesystem::path &path)
{
  DumpReader reader(path);
  std::vector<DumpFrame> frames;
  while (auto frame = reader.next()) frames.push_back(std::move(*frame));
  return frames;
}

std::vector<DumpFrame> parse_dump(std::istream &in, const std::string &source_name)
{
  DumpReader reader(in, source_name);
  std::vector<DumpFrame> frames;
  while (auto frame = reader.next()) frames.push_back(std::move(*frame));
  return frames;
}

// ---- typed frames ------------------------------------------------------------------------------

namespace {

// The ids of a column, checked: positive integers.
std::vector<std::int64_t> id_column(const DumpFrame &frame, std::size_t column,
                                    std::string_view what, std::int64_t minimum)
{
  std::vector<std::int64_t> out(frame.n_rows);
  for (std::size_t r = 0; r < frame.n_rows; ++r) {
    const double v = frame.value(r, column);
    const auto i = as_integer(v);
    if (!i || *i < minimum)
      fail(frame.source, frame.first_row_line + r,
           fmt::format("{} (column '{}') = {} is not an integer >= {}", what, frame.columns[column],
                       v, minimum));
    out[r] = *i;
  }
  return out;
}

void check_unique_ids(const DumpFrame &frame, const std::vector<std::int64_t> &id)
{
  if (std::adjacent_find(id.begin(), id.end(), std::greater_equal<>()) == id.end())
    return; // strictly increasing, as `dump_modify sort id` writes them
  std::vector<std::pair<std::int64_t, std::size_t>> sorted; // id, row
  sorted.reserve(id.size());
  for (std::size_t r = 0; r < id.size(); ++r) sorted.emplace_back(id[r], r);
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 1; k < sorted.size(); ++k)
    if (sorted[k].first == sorted[k - 1].first)
      fail(frame.source, frame.first_row_line + sorted[k].second,
           fmt::format("atom id {} appears twice in the frame (also on line {})", sorted[k].first,
                       frame.first_row_line + sorted[k - 1].second));
}

bool equal_columns(const std::vector<DumpColumn> &a, const std::vector<DumpColumn> &b)
{
  return a == b;
}

// "c_<id>[<k>]" -> id, k.
std::optional<std::pair<std::string_view, int>> compute_reference(std::string_view name)
{
  if (!starts_with(name, "c_") || name.size() < 6 || name.back() != ']') return std::nullopt;
  const auto open = name.find('[');
  if (open == std::string_view::npos || open <= 2) return std::nullopt;
  const auto index = parse_integer(name.substr(open + 1, name.size() - open - 2));
  if (!index || *index < 1) return std::nullopt;
  return std::pair{name.substr(2, open - 2), static_cast<int>(*index)};
}

} // namespace

const std::vector<std::string> &particle_dump_columns()
{
  static const std::vector<std::string> names = {"id",     "type",   "radius", "mass", "x",
                                                 "y",      "z",      "vx",     "vy",   "vz",
                                                 "omegax", "omegay", "omegaz"};
  return names;
}

const std::vector<std::string> &contact_dump_columns()
{
  static const std::vector<std::string> names = {"patom1", "patom2", "dist", "dx",  "dy",
                                                 "dz",     "fx",     "fy",   "fz",  "p1",
                                                 "p2",     "p3",     "p13",  "p14", "p15"};
  return names;
}

bool operator==(const ParticleFrame &a, const ParticleFrame &b)
{
  return a.source == b.source && a.timestep == b.timestep && a.box == b.box && a.id == b.id &&
         a.type == b.type && a.radius_m == b.radius_m && a.mass_kg == b.mass_kg && a.x_m == b.x_m &&
         a.y_m == b.y_m && a.z_m == b.z_m && a.vx_m_per_s == b.vx_m_per_s &&
         a.vy_m_per_s == b.vy_m_per_s && a.vz_m_per_s == b.vz_m_per_s &&
         a.omegax_rad_per_s == b.omegax_rad_per_s && a.omegay_rad_per_s == b.omegay_rad_per_s &&
         a.omegaz_rad_per_s == b.omegaz_rad_per_s && equal_columns(a.extra, b.extra);
}

bool operator==(const ContactFrame &a, const ContactFrame &b)
{
  return a.source == b.source && a.timestep == b.timestep && a.box == b.box && a.id1 == b.id1 &&
         a.id2 == b.id2 && a.distance_m == b.distance_m && a.dx_m == b.dx_m && a.dy_m == b.dy_m &&
         a.dz_m == b.dz_m && a.fnx_N == b.fnx_N && a.fny_N == b.fny_N && a.fnz_N == b.fnz_N &&
         a.ftx_N == b.ftx_N && a.fty_N == b.fty_N && a.ftz_N == b.ftz_N && a.branch == b.branch &&
         a.max_overlap_m == b.max_overlap_m && a.pulloff_force_N == b.pulloff_force_N &&
         equal_columns(a.extra, b.extra);
}

const char *to_string(ContactBranch branch)
{
  switch (branch) {
  case ContactBranch::none:
    return "none";
  case ContactBranch::loading:
    return "loading";
  case ContactBranch::unloading:
    return "unloading";
  case ContactBranch::limit:
    return "limit";
  case ContactBranch::adhesive:
    return "adhesive";
  }
  return "unknown";
}

std::size_t ContactFrame::n_touching() const
{
  return static_cast<std::size_t>(std::count_if(
      branch.begin(), branch.end(), [](ContactBranch b) { return b != ContactBranch::none; }));
}

ParticleFrame to_particle_frame(const DumpFrame &frame)
{
  if (frame.is_local())
    fail(frame.source, frame.line,
         fmt::format("a dump local (ITEM: {} {}), not a particle dump (dump custom with ITEM: "
                     "ATOMS)",
                     frame.label, fmt::join(frame.columns, " ")));
  const auto &required = particle_dump_columns();
  std::vector<std::string> missing;
  std::vector<std::size_t> index;
  for (const auto &name : required) {
    const auto k = frame.find_column(name);
    if (!k) missing.push_back(name);
    index.push_back(k.value_or(0));
  }
  if (!missing.empty())
    fail(frame.source, frame.line,
         fmt::format("particle dump without the column{} {} (it has: {}; needed: {})",
                     missing.size() > 1 ? "s" : "", fmt::join(missing, " "),
                     fmt::join(frame.columns, " "), fmt::join(required, " ")));

  ParticleFrame p;
  p.source = frame.source;
  p.timestep = frame.timestep;
  p.box = frame.box;
  p.id = id_column(frame, index[0], "atom id", 1);
  check_unique_ids(frame, p.id);
  p.type = id_column(frame, index[1], "atom type", 1);
  std::vector<double> *columns[] = {&p.radius_m,
                                    &p.mass_kg,
                                    &p.x_m,
                                    &p.y_m,
                                    &p.z_m,
                                    &p.vx_m_per_s,
                                    &p.vy_m_per_s,
                                    &p.vz_m_per_s,
                                    &p.omegax_rad_per_s,
                                    &p.omegay_rad_per_s,
                                    &p.omegaz_rad_per_s};
  for (std::size_t k = 0; k < std::size(columns); ++k)
    *columns[k] = frame.column_values(index[k + 2]);
  for (std::size_t c = 0; c < frame.columns.size(); ++c)
    if (std::find(index.begin(), index.end(), c) == index.end())
      p.extra.push_back({frame.columns[c], frame.column_values(c)});
  return p;
}

ContactFrame to_contact_frame(const DumpFrame &frame)
{
  const auto &plain = contact_dump_columns();
  const std::string layout = fmt::format("{}", fmt::join(plain, " "));
  if (!frame.is_local())
    fail(frame.source, frame.line,
         fmt::format("a dump of atoms (ITEM: ATOMS), not a contact dump (dump local with the "
                     "columns {})",
                     layout));
  if (frame.columns.size() < plain.size())
    fail(frame.source, frame.line,
         fmt::format("contact dump with {} columns ({}), expected {}: {}", frame.columns.size(),
                     fmt::join(frame.columns, " "), plain.size(), layout));
  // Position k: its plain name, id1/id2 for the pair ids, or c_<ID>[index] of the compute that
  // makes it (property/local for k < 2, pair/local after), one compute ID for each group.
  std::string_view compute_ids[2];
  for (std::size_t k = 0; k < plain.size(); ++k) {
    const std::string_view name = frame.columns[k];
    const int group = k < 2 ? 0 : 1;
    const int expected_index = k < 2 ? static_cast<int>(k + 1) : static_cast<int>(k - 1);
    bool ok = name == plain[k] || (k == 0 && name == "id1") || (k == 1 && name == "id2");
    if (!ok) {
      if (const auto ref = compute_reference(name); ref && ref->second == expected_index) {
        ok = compute_ids[group].empty() || compute_ids[group] == ref->first;
        if (compute_ids[group].empty()) compute_ids[group] = ref->first;
      }
    }
    if (!ok)
      fail(frame.source, frame.line,
           fmt::format("contact dump column {} is '{}', expected '{}' or c_{}[{}] (the "
                       "layout: {})",
                       k + 1, name, plain[k], k < 2 ? "<property/local>" : "<pair/local>",
                       expected_index, layout));
  }

  ContactFrame c;
  c.source = frame.source;
  c.timestep = frame.timestep;
  c.box = frame.box;
  c.id1 = id_column(frame, 0, "patom1", 1);
  c.id2 = id_column(frame, 1, "patom2", 1);
  std::vector<double> *columns[] = {
      &c.distance_m, &c.dx_m,  &c.dy_m,  &c.dz_m, &c.fnx_N,         &c.fny_N,          &c.fnz_N,
      &c.ftx_N,      &c.fty_N, &c.ftz_N, nullptr, &c.max_overlap_m, &c.pulloff_force_N};
  for (std::size_t k = 0; k < std::size(columns); ++k)
    if (columns[k]) *columns[k] = frame.column_values(k + 2);
  c.branch.resize(frame.n_rows);
  for (std::size_t r = 0; r < frame.n_rows; ++r) {
    const double v = frame.value(r, 12);
    const auto b = as_integer(v);
    if (!b || *b < 0 || *b > 4)
      fail(frame.source, frame.first_row_line + r,
           fmt::format("contact branch (p13, column '{}') = {} is not one of 0-4",
                       frame.columns[12], v));
    c.branch[r] = static_cast<ContactBranch>(*b);
    if (c.id1[r] > c.id2[r]) { // LAMMPS wrote x(id2) - x(id1)
      c.dx_m[r] = -c.dx_m[r];
      c.dy_m[r] = -c.dy_m[r];
      c.dz_m[r] = -c.dz_m[r];
    }
  }
  for (std::size_t k = plain.size(); k < frame.columns.size(); ++k)
    c.extra.push_back({frame.columns[k], frame.column_values(k)});
  return c;
}

std::vector<ParticleFrame> read_particle_dump(const std::filesystem::path &path)
{
  DumpReader reader(path);
  std::vector<ParticleFrame> frames;
  while (const auto frame = reader.next()) frames.push_back(to_particle_frame(*frame));
  return frames;
}

std::vector<ContactFrame> read_contact_dump(const std::filesystem::path &path)
{
  DumpReader reader(path);
  std::vector<ContactFrame> frames;
  while (const auto frame = reader.next()) frames.push_back(to_contact_frame(*frame));
  return frames;
}

} // namespace splitbottom
