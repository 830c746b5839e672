#pragma once

// The thermo output of a LAMMPS run, read from its screen or log file: the rows printed under a
// header line that starts with "Step", columns by name, and how the run ended.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace splitbottom {

struct ThermoLog {
  std::string source;
  std::vector<std::string> columns; // of the last header
  // every row under a header with these columns (rows of earlier, other headers are dropped);
  // a value LAMMPS printed as nan or inf stays so
  std::vector<std::vector<double>> rows;
  bool completed = false;            // "Loop time" after the last header
  std::optional<std::string> error;  // the first ERROR line, without its "(src/...)" tail
  std::vector<std::string> warnings; // every WARNING line, in order
  std::optional<double> neighbors;   // "Total # of neighbors = N" of the last run that printed it

  std::optional<std::size_t> column(std::string_view name) const;
  // The largest value of a column: NaN when one of its values is not finite; empty when the
  // column is missing or there are no rows.
  std::optional<double> max_of(std::string_view name) const;
  // The value of a column in the last row; empty when the column is missing or there are no rows.
  std::optional<double> last_of(std::string_view name) const;
};

// Throws std::runtime_error naming the file when it cannot be read.
ThermoLog read_thermo_log(const std::filesystem::path &file);

} // namespace splitbottom
