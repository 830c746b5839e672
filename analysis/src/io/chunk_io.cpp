#include "splitbottom/io/chunk_io.hpp"

#include "io/text_input.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>
#include <istream>
#include <stdexcept>

namespace splitbottom {
namespace {

using detail::excerpt;
using detail::fail;
using detail::LineReader;
using detail::parse_integer;
using detail::parse_real;
using detail::split_words;

void read_header(LineReader &lines, ChunkFile &file)
{
  const auto &source = file.source;
  const char *expected[] = {"the title line ('# Chunk-averaged data for fix ...')",
                            "'# Timestep Number-of-chunks Total-count'",
                            "the column names ('# Chunk [Coord1 ...] Ncount value ...')"};
  for (std::size_t k = 0; k < 3; ++k) {
    if (!lines.next()) {
      if (lines.bad()) fail(source, lines.number(), "read error");
      if (k == 0) fail(source, 0, "empty file: not fix ave/chunk output");
      fail(source, lines.number(),
           fmt::format("not fix ave/chunk output: the file ends before header line {}, {}", k + 1,
                       expected[k]));
    }
    const std::string_view text = lines.text();
    const auto words = split_words(text);
    const bool comment = !words.empty() && words[0].front() == '#';
    auto wrong = [&]() {
      fail(source, lines.number(),
           fmt::format("not fix ave/chunk output: header line {} should be {}, found '{}'", k + 1,
                       expected[k], excerpt(text)));
    };
    if (!comment || !lines.terminated()) wrong();
    // "#Chunk" and "# Chunk" both name the first column "Chunk".
    std::vector<std::string_view> names(words.begin() + 1, words.end());
    if (words[0].size() > 1) names.insert(names.begin(), words[0].substr(1));
    if (k == 0) {
      file.title = std::string(text.substr(text.find('#') + 1));
      if (const auto first = file.title.find_first_not_of(' '); first != std::string::npos)
        file.title.erase(0, first);
    } else if (k == 1) {
      if (names.size() != 3) wrong();
    } else {
      bool has_count = false;
      for (auto n : names) has_count = has_count || n == "Ncount";
      if (names.empty() || names[0] != "Chunk" || !has_count) wrong();
      for (auto n : names) file.columns.emplace_back(n);
    }
  }
}

} // namespace

std::optional<std::size_t> ChunkFile::find_column(std::string_view name) const
{
  return detail::find_name(columns, name);
}

std::size_t ChunkFile::column(std::string_view name) const
{
  if (const auto k = find_column(name)) return *k;
  throw std::runtime_error(
      fmt::format("{}: no column '{}' (the file has: {})", source, name, fmt::join(columns, " ")));
}

ChunkFile parse_chunk_file(std::istream &in, const std::string &source,
                           const ChunkReadOptions &options)
{
  ChunkFile file;
  file.source = source;
  LineReader lines(in);
  read_header(lines, file);
  const std::size_t n_columns = file.columns.size();

  // An incomplete last block: an error, or dropped and noted, as the options say.
  auto incomplete = [&](std::size_t line, const std::string &reason) {
    if (options.incomplete_last_block == IncompleteLastBlock::reject)
      fail(source, line,
           reason + " (incomplete last block: the run was cut short or is still writing)");
    file.dropped_block = DroppedBlock{line, reason};
  };

  while (!file.dropped_block && lines.next()) {
    const auto words = split_words(lines.text());
    if (words.empty()) continue;
    if (!lines.terminated()) {
      incomplete(lines.number(), fmt::format("the file ends inside a block's first line '{}'",
                                             excerpt(lines.text())));
      break;
    }
    if (words.size() != 3)
      fail(source, lines.number(),
           fmt::format("expected a block's first line 'timestep n-chunks total-count', found {} "
                       "fields '{}'{}",
                       words.size(), excerpt(lines.text()),
                       words.size() == n_columns ? " (more rows than the block announced?)" : ""));
    const auto timestep = parse_integer(words[0]);
    const auto n_chunks = parse_integer(words[1]);
    const auto total = parse_real(words[2]);
    if (!timestep || !n_chunks || *n_chunks < 0 || !total)
      fail(source, lines.number(),
           fmt::format("malformed block line '{}': expected an integer timestep, a chunk count "
                       ">= 0 and a total count",
                       excerpt(lines.text())));
    if (!file.blocks.empty() && *timestep <= file.blocks.back().timestep)
      fail(source, lines.number(),
           fmt::format("timestep {} does not follow the previous block's {} (blocks must be in "
                       "time order; was the file appended to by another run?)",
                       *timestep, file.blocks.back().timestep));

    ChunkBlock block;
    block.timestep = *timestep;
    block.n_chunks = static_cast<std::size_t>(*n_chunks);
    block.total_count = *total;
    block.line = lines.number();
    block.n_columns = n_columns;
    block.values.reserve(block.n_chunks * n_columns);
    auto cut_short = [&](std::size_t rows) {
      return fmt::format("block (timestep {}) announced {} chunks, the file ends after {}",
                         block.timestep, block.n_chunks, rows);
    };

    std::size_t rows = 0;
    while (rows < block.n_chunks) {
      if (!lines.next()) {
        if (lines.bad()) fail(source, lines.number(), "read error");
        incomplete(block.line, cut_short(rows));
        break;
      }
      const auto fields = split_words(lines.text());
      if (fields.empty()) continue;
      if (!lines.terminated()) { // a row cut off while being written
        incomplete(block.line, cut_short(rows));
        break;
      }
      if (fields.size() != n_columns) {
        if (fields.size() == 3)
          fail(source, lines.number(),
               fmt::format("block at line {} (timestep {}) announced {} chunks, but a new block "
                           "starts after {} rows",
                           block.line, block.timestep, block.n_chunks, rows));
        fail(source, lines.number(),
             fmt::format("expected {} fields ({}), found {}", n_columns,
                         fmt::join(file.columns, " "), fields.size()));
      }
      for (std::size_t c = 0; c < n_columns; ++c) {
        const auto v = parse_real(fields[c]);
        if (!v)
          fail(source, lines.number(),
               fmt::format("non-numeric or non-finite value '{}' in column '{}'",
                           excerpt(fields[c]), file.columns[c]));
        block.values.push_back(*v);
      }
      const double id = block.values[rows * n_columns];
      if (id != static_cast<double>(rows + 1))
        fail(source, lines.number(),
             fmt::format("chunk id {} out of sequence: expected {}", fields[0], rows + 1));
      ++rows;
    }
    if (!file.dropped_block) file.blocks.push_back(std::move(block));
  }
  if (lines.bad()) fail(source, lines.number(), "read error");
  return file;
}

ChunkFile read_chunk_file(const std::filesystem::path &path, const ChunkReadOptions &options)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open chunk file", path.string()));
  return parse_chunk_file(in, path.string(), options);
}

} // namespace splitbottom
