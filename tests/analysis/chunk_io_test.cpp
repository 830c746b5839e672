#include "splitbottom/io/chunk_io.hpp"

#include "chunk_file_support.hpp"

#include "test_expectations.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

namespace splitbottom {
namespace {

ChunkFile parse(const std::string &text, const ChunkReadOptions &options = {})
{
  std::istringstream in(text);
  return parse_chunk_file(in, "omega_rz.txt", options);
}

// The message of the runtime_error parsing `text` throws, or "" if it does not throw.
std::string parse_error(const std::string &text, const ChunkReadOptions &options = {})
{
  try {
    parse(text, options);
  } catch (const std::runtime_error &e) {
    return e.what();
  }
  return "";
}

// Three blocks of a 2 x 3 grid (6 chunks), written as the deck writes them: lines 1-3 header,
// block k's first line at 4 + 7 k.
std::string three_blocks()
{
  const test::ChunkGrid grid{{0.004, 0.005}, {0.0005, 0.0015, 0.0025}};
  return test::chunk_file_text(grid, 3, 6440, 6440, [](int k, std::size_t ir, std::size_t iz) {
    return test::ChunkBinValues{1.0 + k + ir, 1000.0 + iz, 2e-6, 1e-8 * (k + 1)};
  });
}

TEST(ChunkFile, ReadsHeaderColumnsAndBlocks)
{
  const auto f = parse(three_blocks());
  EXPECT_EQ(f.source, "omega_rz.txt");
  EXPECT_EQ(f.title, "Chunk-averaged data for fix prof and group mobile");
  const std::vector<std::string> columns = {"Chunk",        "Coord1", "Coord2",  "Ncount",
                                            "density/mass", "mass",   "v_mvphi", "v_omega"};
  EXPECT_EQ(f.columns, columns);
  EXPECT_FALSE(f.dropped_block);
  ASSERT_EQ(f.blocks.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto &b = f.blocks[k];
    EXPECT_EQ(b.timestep, static_cast<std::int64_t>(6440 * (k + 1)));
    EXPECT_EQ(b.n_chunks, 6u);
    EXPECT_EQ(b.n_columns, 8u);
    EXPECT_EQ(b.values.size(), 48u);
    EXPECT_EQ(b.line, 4 + 7 * k);
  }
  const auto &b = f.blocks[2];
  EXPECT_DOUBLE_EQ(b.total_count, 3 * 3.0 + 3 * 4.0);
  // Chunk 5 (row 4): ir = 1, iz = 1.
  EXPECT_EQ(b.value(4, f.column("Chunk")), 5.0);
  EXPECT_DOUBLE_EQ(b.value(4, f.column("Coord1")), 0.005);
  EXPECT_DOUBLE_EQ(b.value(4, f.column("Coord2")), 0.0015);
  EXPECT_DOUBLE_EQ(b.value(4, f.column("Ncount")), 4.0);
  EXPECT_DOUBLE_EQ(b.value(4, f.column("density/mass")), 1001.0);
  EXPECT_DOUBLE_EQ(b.value(4, f.column("v_mvphi")), 3e-8);
}

TEST(ChunkFile, ColumnLookup)
{
  const auto f = parse(three_blocks());
  EXPECT_EQ(f.find_column("mass"), std::optional<std::size_t>(5));
  EXPECT_FALSE(f.find_column("MASS")); // names are exact
  try {
    f.column("v_vz");
    FAIL() << "no exception";
  } catch (const std::runtime_error &e) {
    EXPECT_CONTAINS(e.what(), "omega_rz.txt");
    EXPECT_CONTAINS(e.what(), "no column 'v_vz'");
    EXPECT_CONTAINS(e.what(), "Coord1 Coord2 Ncount");
  }
}

TEST(ChunkFile, AnyNumberOfValueColumns)
{
  const auto f = parse("# Chunk-averaged data for fix a and group all\n"
                       "# Timestep Number-of-chunks Total-count\n"
                       "# Chunk Coord1 Ncount vx\n"
                       "100 2 3\n"
                       "  1 0.5 1 -0.25\n"
                       "  2 1.5 2 1e-3\n"
                       "200 2 4\n"
                       "  1 0.5 2 0\n"
                       "  2 1.5 2 0\n");
  ASSERT_EQ(f.blocks.size(), 2u);
  EXPECT_EQ(f.columns.size(), 4u);
  EXPECT_DOUBLE_EQ(f.blocks[0].value(0, f.column("vx")), -0.25);
  EXPECT_DOUBLE_EQ(f.blocks[0].value(1, f.column("vx")), 1e-3);
}

TEST(ChunkFile, HeaderWithoutBlocksIsValid)
{
  // What a run shorter than one output interval leaves (a real tiny run looks like this).
  const auto f = parse(test::chunk_header());
  EXPECT_TRUE(f.blocks.empty());
  EXPECT_EQ(f.columns.size(), 8u);
}

TEST(ChunkFile, TruncatedLastBlockIsRejected)
{
  auto text = three_blocks();
  text.resize(text.rfind("  5 ")); // the last block loses its rows 5 and 6
  const auto msg = parse_error(text);
  EXPECT_CONTAINS(msg, "omega_rz.txt:18:"); // the block's first line
  EXPECT_CONTAINS(msg, "timestep 19320");
  EXPECT_CONTAINS(msg, "announced 6 chunks, the file ends after 4");
  EXPECT_CONTAINS(msg, "incomplete last block");
}

TEST(ChunkFile, LastLineCutMidwayIsDetected)
{
  auto text = three_blocks();
  text.resize(text.size() - 5); // the last row loses its end and its newline
  EXPECT_CONTAINS(parse_error(text), "the file ends after 5");

  // Cut inside the last block's first line.
  auto header_cut = three_blocks();
  header_cut.resize(header_cut.find("19320") + 3);
  const auto msg = parse_error(header_cut);
  EXPECT_CONTAINS(msg, "omega_rz.txt:18:");
  EXPECT_CONTAINS(msg, "ends inside a block's first line");
}

TEST(ChunkFile, TruncatedLastBlockCanBeDropped)
{
  auto text = three_blocks();
  text.resize(text.rfind("  5 "));
  ChunkReadOptions options;
  options.incomplete_last_block = IncompleteLastBlock::drop;
  const auto f = parse(text, options);
  ASSERT_EQ(f.blocks.size(), 2u);
  EXPECT_EQ(f.blocks.back().timestep, 12880);
  ASSERT_TRUE(f.dropped_block);
  EXPECT_EQ(f.dropped_block->line, 18u);
  EXPECT_CONTAINS(f.dropped_block->reason, "announced 6 chunks");
  // A complete file has nothing to drop.
  EXPECT_FALSE(parse(three_blocks(), options).dropped_block);
}

TEST(ChunkFile, ShortBlockInsideTheFileIsAlwaysAnError)
{
  auto text = three_blocks();
  const auto cut = text.find("  6 ");              // first block's last row
  text.erase(cut, text.find('\n', cut) + 1 - cut); // remove it
  ChunkReadOptions options;
  options.incomplete_last_block = IncompleteLastBlock::drop;
  const auto msg = parse_error(text, options);
  EXPECT_CONTAINS(msg, "omega_rz.txt:10:");
  EXPECT_CONTAINS(msg, "block at line 4 (timestep 6440) announced 6 chunks");
}

TEST(ChunkFile, WrongFilesAreRejected)
{
  EXPECT_CONTAINS(parse_error(""), "empty file");
  // A profile CSV.
  EXPECT_CONTAINS(parse_error("r,z,omega,sigma\n0.05,0.01,0.5,0.01\n"),
                  "omega_rz.txt:1: not fix ave/chunk output");
  // A LAMMPS dump.
  EXPECT_CONTAINS(parse_error("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n"),
                  "not fix ave/chunk output");
  // fix ave/time output: two header lines, then data.
  const auto msg = parse_error("# Time-averaged data for fix t\n# TimeStep v_ke\n100 0.5\n");
  EXPECT_CONTAINS(msg, "omega_rz.txt:2:");
  EXPECT_CONTAINS(msg, "header line 2");
  // Header cut short, or a third line that names no chunk columns.
  EXPECT_CONTAINS(parse_error("# Chunk-averaged data\n# Timestep Number-of-chunks Total-count\n"),
                  "ends before header line 3");
  EXPECT_CONTAINS(
      parse_error("# Chunk-averaged data\n# Timestep Number-of-chunks Total-count\n# a b c\n"),
      "header line 3");
  // Binary junk.
  EXPECT_CONTAINS(parse_error(std::string("\x7f"
                                          "ELF\x02\x01\x01\0\0\0",
                                          10)),
                  "not fix ave/chunk output");
}

TEST(ChunkFile, MalformedBlocksNameTheLine)
{
  const std::string head = test::chunk_header();
  const std::string row2 = "  2 0.004 0.0015 1 1000 2e-06 1e-08 0.001\n";
  const std::string good_block = "100 2 2\n  1 0.004 0.0005 1 1000 2e-06 1e-08 0.001\n" + row2;

  EXPECT_CONTAINS(parse_error(head + "100 2\n"), "omega_rz.txt:4: expected a block's first line");
  EXPECT_CONTAINS(parse_error(head + "1e2 2 2\n"), "malformed block line");
  EXPECT_CONTAINS(parse_error(head + "100 -2 2\n"), "malformed block line");

  auto msg = parse_error(head + "100 2 2\n  1 0.004 abc 1 1000 2e-06 1e-08 0.001\n" + row2);
  EXPECT_CONTAINS(msg, "omega_rz.txt:5:");
  EXPECT_CONTAINS(msg, "'abc' in column 'Coord2'");
  EXPECT_CONTAINS(parse_error(head + "100 2 2\n  1 0.004 0.0005 1 nan 2e-06 1e-08 0.001\n" + row2),
                  "non-finite value 'nan' in column 'density/mass'");

  msg = parse_error(head + "100 2 2\n  1 0.004 0.0005 1 1000\n" + row2);
  EXPECT_CONTAINS(msg, "omega_rz.txt:5: expected 8 fields");
  EXPECT_CONTAINS(msg, "found 5");

  msg = parse_error(head + "100 2 2\n  2 0.004 0.0005 1 1000 2e-06 1e-08 0.001\n" + row2);
  EXPECT_CONTAINS(msg, "chunk id 2 out of sequence: expected 1");

  msg = parse_error(head + good_block + good_block);
  EXPECT_CONTAINS(msg, "omega_rz.txt:7: timestep 100 does not follow the previous block's 100");

  // A block with more rows than it announced: the extra row is not a block line.
  msg = parse_error(head + good_block + "  3 0.004 0.0025 1 1000 2e-06 1e-08 0.001\n");
  EXPECT_CONTAINS(msg, "omega_rz.txt:7:");
  EXPECT_CONTAINS(msg, "more rows than the block announced");
}

TEST(ChunkFile, MissingFileIsNamed)
{
  const std::filesystem::path missing = "/nonexistent/dir/omega_rz.txt";
  try {
    read_chunk_file(missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error &e) {
    EXPECT_CONTAINS(e.what(), missing.string());
    EXPECT_CONTAINS(e.what(), "cannot open");
  }
}

} // namespace
} // namespace splitbottom
