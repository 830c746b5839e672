#include "splitbottom/io/dump_io.hpp"

#include "io/text_input.hpp"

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

} // namespace splitbottom
