#pragma once

// Text output of LAMMPS `fix ave/chunk ... file`: three '#' header lines (a title; "Timestep
// Number-of-chunks Total-count"; the column names, "Chunk [OrigID] [Coord1 ...] Ncount value..."),
// then one block per output step: a line "timestep n-chunks total-count" followed by n rows, one
// per chunk, with the columns named in the third header line.
//
// The reader is generic: any number of coordinate and value columns, looked up by name. Units are
// whatever the run used (the split-bottom decks use SI: m, kg, s).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace splitbottom {

// One output of the fix: the averages over one interval, one row per chunk.
struct ChunkBlock {
  std::int64_t timestep = 0;  // the step the block was written at (end of its averaging interval)
  std::size_t n_chunks = 0;   // rows, as announced by the block's first line
  double total_count = 0.0;   // third field of that line (sum of Ncount over the chunks)
  std::size_t line = 0;       // 1-based line of that first line in the file
  std::size_t n_columns = 0;  // columns per row (ChunkFile::columns.size())
  std::vector<double> values; // n_chunks x n_columns, row-major, every column of the file

  // Row `chunk` (0-based; the file's Chunk column holds chunk + 1), column index from ChunkFile.
  double value(std::size_t chunk, std::size_t column) const
  {
    return values[chunk * n_columns + column];
  }
};

// What to do when the file ends inside its last block (fewer rows than announced, or a last line
// without its newline): the normal state of a file whose run was killed or is still being written.
enum class IncompleteLastBlock {
  reject, // throw, naming the file and the block's line (the default)
  drop,   // leave the block out and describe it in ChunkFile::dropped_block
};

struct ChunkReadOptions {
  IncompleteLastBlock incomplete_last_block = IncompleteLastBlock::reject;
};

// An incomplete last block that was left out (IncompleteLastBlock::drop only).
struct DroppedBlock {
  std::size_t line = 0; // first line of the block
  std::string reason;   // e.g. "block (timestep 5150) announced 902 chunks, the file ends after 17"
};

struct ChunkFile {
  std::string source;                        // file name, used in messages
  std::string title;                         // first header line without the leading '#'
  std::vector<std::string> columns;          // from the third header line, in file order
  std::vector<ChunkBlock> blocks;            // in file order, timesteps strictly increasing
  std::optional<DroppedBlock> dropped_block; // set when an incomplete last block was dropped

  // Index of the first column with this exact (case-sensitive) name.
  std::optional<std::size_t> find_column(std::string_view name) const;
  // As find_column, but throws std::runtime_error naming the file and the columns it does have.
  std::size_t column(std::string_view name) const;
};

// Throw std::runtime_error("<source>:<line>: <problem>") for a missing or unreadable file, a file
// that is not fix ave/chunk output (wrong header lines), malformed block lines or rows (wrong
// number of fields, non-numeric or non-finite values, chunk ids out of sequence), timesteps that
// do not increase, and a block cut short before the end of the file. An incomplete last block is
// rejected or dropped as `options` say. A file with the header and no block yet is valid (no
// blocks).
ChunkFile read_chunk_file(const std::filesystem::path &path, const ChunkReadOptions &options = {});
ChunkFile parse_chunk_file(std::istream &in, const std::string &source_name,
                           const ChunkReadOptions &options = {});

} // namespace splitbottom
