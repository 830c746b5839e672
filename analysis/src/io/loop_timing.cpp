#include "splitbottom/io/loop_timing.hpp"

#include "io/text_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <stdexcept>

namespace splitbottom {

std::optional<double> LoopTiming::section_s(std::string_view name) const
{
  for (const auto &[n, t] : sections_s)
    if (n == name) return t;
  return std::nullopt;
}

std::optional<double> LoopTiming::core_us_per_atom_step(std::string_view section) const
{
  const auto t = section.empty() ? std::optional<double>(loop_s) : section_s(section);
  if (!t || steps <= 0 || atoms <= 0) return std::nullopt;
  return *t * procs / (static_cast<double>(atoms) * static_cast<double>(steps)) * 1e6;
}

LoopTiming combined_runs(const std::vector<LoopTiming> &runs)
{
  if (runs.empty()) throw std::invalid_argument("combined_runs: no run");
  LoopTiming out;
  out.procs = runs.front().procs;
  double atom_steps = 0.0;
  for (const auto &r : runs) {
    if (r.procs != out.procs)
      throw std::invalid_argument(
          fmt::format("combined_runs: runs on {} and {} ranks", out.procs, r.procs));
    out.loop_s += r.loop_s;
    out.steps += r.steps;
    atom_steps += static_cast<double>(r.atoms) * static_cast<double>(r.steps);
    for (const auto &[name, t] : r.sections_s) {
      auto it = std::find_if(out.sections_s.begin(), out.sections_s.end(),
                             [&](const auto &s) { return s.first == name; });
      if (it == out.sections_s.end())
        out.sections_s.emplace_back(name, t);
      else
        it->second += t;
    }
  }
  out.atoms = out.steps > 0 ? std::llround(atom_steps / static_cast<double>(out.steps))
                            : runs.front().atoms;
  return out;
}

std::vector<LoopTiming> read_loop_timings(const std::filesystem::path &file)
{
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", file.string()));
  static const std::regex loop(
      R"(^Loop time of ([-+0-9.eE]+) on ([0-9]+) procs( \([0-9]+ MPI x [0-9]+ OpenMP\))? for ([0-9]+) steps with ([0-9]+) atoms)");
  // LAMMPS: "Pair    | 229.81 | 246.67 | 263.52 | 107.3 | 42.52" (min, avg, max, ...);
  // LIGGGHTS: "Pair  time (%) = 0.29 (80.1)"
  static const std::regex table(R"(^([A-Za-z]+) *\|([^|]*)\|([^|]*)\|.*)");
  static const std::regex old(R"(^([A-Za-z]+) +time \(%\) = ([-+0-9.eE]+) )");
  std::vector<LoopTiming> out;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::smatch m;
    if (line.rfind("Loop time of", 0) == 0) {
      if (!std::regex_search(line, m, loop))
        throw std::runtime_error(
            fmt::format("{}:{}: a Loop time line of unknown form: {}", file.string(), n, line));
      LoopTiming t;
      t.loop_s = std::stod(m[1]);
      t.procs = std::stoi(m[2]);
      t.steps = std::stoll(m[4]);
      t.atoms = std::stoll(m[5]);
      out.push_back(std::move(t));
      continue;
    }
    if (out.empty()) continue;
    if (std::regex_search(line, m, table) && m[1] != "Section") {
      // the average column (Other's row has only that and its share)
      const std::string value = m[3];
      char *end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      if (end != value.c_str()) out.back().sections_s.emplace_back(m[1], x);
    } else if (std::regex_search(line, m, old)) {
      out.back().sections_s.emplace_back(m[1], std::stod(m[2]));
    }
  }
  return out;
}

} // namespace splitbottom
