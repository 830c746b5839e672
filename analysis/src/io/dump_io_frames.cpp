// The typed views of dump frames: particle and contact frames checked and converted from the
// generic frames of the reader (dump_io.cpp).

#include "splitbottom/io/dump_io.hpp"

#include "io/text_input.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

namespace splitbottom {
namespace {

using detail::fail;
using detail::parse_integer;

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
