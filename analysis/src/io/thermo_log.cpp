#include "splitbottom/io/thermo_log.hpp"

#include "io/text_input.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace splitbottom {
namespace {

// A word LAMMPS printed as a number, including nan, -nan and inf (which from_chars-style
// parsers refuse).
std::optional<double> thermo_number(std::string_view word)
{
  const std::string w(word);
  char *end = nullptr;
  const double x = std::strtod(w.c_str(), &end);
  if (end == w.c_str() || *end != '\0') return std::nullopt;
  return x;
}

} // namespace

std::optional<std::size_t> ThermoLog::column(std::string_view name) const
{
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return k;
  return std::nullopt;
}

std::optional<double> ThermoLog::max_of(std::string_view name) const
{
  const auto k = column(name);
  if (!k || rows.empty()) return std::nullopt;
  double m = -INFINITY;
  for (const auto &r : rows) {
    if (!std::isfinite(r[*k])) return NAN;
    m = std::max(m, r[*k]);
  }
  return m;
}

std::optional<double> ThermoLog::last_of(std::string_view name) const
{
  const auto k = column(name);
  if (!k || rows.empty()) return std::nullopt;
  return rows.back()[*k];
}

ThermoLog read_thermo_log(const std::filesystem::path &file)
{
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", file.string()));
  ThermoLog log;
  log.source = file.string();
  std::string line;
  std::vector<std::string_view> words;
  bool in_block = false;
  while (std::getline(in, line)) {
    if (line.rfind("ERROR", 0) == 0) {
      if (!log.error) log.error = line.substr(0, line.find(" (src/"));
      in_block = false;
      continue;
    }
    if (line.rfind("WARNING", 0) == 0) {
      log.warnings.push_back(line);
      continue;
    }
    if (line.rfind("Total # of neighbors", 0) == 0) {
      const auto eq = line.find('=');
      if (eq != std::string::npos) {
        std::string_view rest(line);
        rest.remove_prefix(eq + 1);
        detail::split_words(rest, words);
        if (!words.empty())
          if (const auto n = thermo_number(words[0])) log.neighbors = *n;
      }
      continue;
    }
    if (line.rfind("Loop time", 0) == 0) {
      in_block = false;
      log.completed = true;
      continue;
    }
    detail::split_words(line, words);
    if (!words.empty() && words[0] == "Step") {
      std::vector<std::string> header(words.begin(), words.end());
      if (header != log.columns) log.rows.clear();
      log.columns = std::move(header);
      in_block = true;
      log.completed = false;
      continue;
    }
    if (!in_block || words.size() != log.columns.size()) continue;
    std::vector<double> row;
    for (const auto w : words) {
      const auto x = thermo_number(w);
      if (!x) break;
      row.push_back(*x);
    }
    // a thermo row starts with its integer step
    if (row.size() == words.size() && row[0] == std::floor(row[0])) log.rows.push_back(row);
  }
  return log;
}

} // namespace splitbottom
