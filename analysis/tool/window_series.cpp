#include "window_series.hpp"

#include "number_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace sbtool {

void write_windows_csv(std::ostream &out, const WindowSeries &series)
{
  auto csv = [](const std::optional<double> &v) {
    return v ? fmt::format("{:.10g}", *v) : std::string();
  };
  out << kWindowsCsvHeader << "\n";
  for (const auto &w : series.rows)
    out << fmt::format("{},{},{:.10g},{},{},{},{},{},{},\"{}\"\n", w.from_rad, w.to_rad, w.H_m,
                       csv(w.Rc_top_m), csv(w.W_top_m), csv(w.beta), csv(w.gamma),
                       csv(w.overlap_over_limit), w.snapshots, w.status);
}

// Nine numeric fields (empty: not measured), then the status in quotes, which may hold commas.
WindowSeries read_windows_csv(const std::string &spec)
{
  WindowSeries series;
  std::string path = spec;
  if (const auto eq = spec.find('='); eq != std::string::npos) {
    series.label = spec.substr(0, eq);
    path = spec.substr(eq + 1);
  }
  if (series.label.empty()) series.label = fs::absolute(path).parent_path().filename().string();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path));
  std::string line;
  if (!std::getline(in, line) || line != kWindowsCsvHeader)
    throw std::runtime_error(fmt::format(
        "{}:1: not a CSV of `sbtool windows --csv` (its header is '{}')", path, kWindowsCsvHeader));
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (fields.size() < 9) {
      const auto comma = line.find(',', start);
      if (comma == std::string::npos) break;
      fields.push_back(line.substr(start, comma - start));
      start = comma + 1;
    }
    if (fields.size() < 9)
      throw std::runtime_error(
          fmt::format("{}:{}: {} fields before the status, not 9", path, number, fields.size()));
    auto number_at = [&](std::size_t k) -> std::optional<double> {
      if (fields[k].empty()) return std::nullopt;
      const auto v = parse_finite(fields[k]);
      if (!v)
        throw std::runtime_error(
            fmt::format("{}:{}: field {} = '{}' is not a number", path, number, k + 1, fields[k]));
      return v;
    };
    WindowRow row;
    const auto from = number_at(0), to = number_at(1);
    if (!from || !to || !(*to > *from))
      throw std::runtime_error(fmt::format("{}:{}: the window [{}, {}] is not an interval", path,
                                           number, fields[0], fields[1]));
    row.from_rad = *from;
    row.to_rad = *to;
    row.Rc_top_m = number_at(3);
    row.W_top_m = number_at(4);
    row.beta = number_at(5);
    row.gamma = number_at(6);
    row.H_m = number_at(2).value_or(0.0);
    row.overlap_over_limit = number_at(7);
    const auto snapshots = number_at(8);
    if (!snapshots || *snapshots < 0 || *snapshots != std::floor(*snapshots))
      throw std::runtime_error(
          fmt::format("{}:{}: snapshots = '{}' is not a count", path, number, fields[8]));
    row.snapshots = static_cast<std::size_t>(*snapshots);
    std::string status = line.substr(start);
    if (status.size() >= 2 && status.front() == '"' && status.back() == '"')
      status = status.substr(1, status.size() - 2);
    row.status = status;
    series.rows.push_back(row);
  }
  if (series.rows.empty()) throw std::runtime_error(fmt::format("{}: no windows", path));
  return series;
}

namespace {

struct Quantity {
  const char *name;
  double scale; // to the unit shown
  std::optional<double> WindowRow::*member;
  bool relative; // the relative tolerance applies (not to a position, whose origin is arbitrary)
};

constexpr Quantity kQuantities[] = {
    {"Rc at the top (mm)", 1e3, &WindowRow::Rc_top_m, false},
    {"W at the top (mm)", 1e3, &WindowRow::W_top_m, true},
    {"beta", 1.0, &WindowRow::beta, true},
    {"gamma", 1.0, &WindowRow::gamma, true},
    {"<delta>/delta^p_max", 1.0, &WindowRow::overlap_over_limit, true},
};

std::string num(double v)
{
  return fmt::format("{:.4g}", v);
}
std::string pm(double v, double e)
{
  return fmt::format("{:.4g} ± {:.2g}", v, e);
}

} // namespace

std::string steady_state_markdown(const WindowSeries &series,
                                  const splitbottom::SteadyStateOptions &options)
{
  std::string out = fmt::format(
      "Approach to the steady state of {}: windows from {} rad on, fitted with x(theta) = x_inf + "
      "dx exp(-(theta - theta_0)/theta_r), theta_0 the first window's middle; a drift counts "
      "beyond {} standard errors, and a quantity is settled where what is left of it falls below "
      "one window's scatter or {} % of its mean (Rc: the scatter alone).\n\n",
      series.label, options.from_rad, options.resolve_sigma, 100.0 * options.relative_tolerance);
  out +=
      "| quantity | approach | steady value | theta_r (rad) | later half off the fit (per rad) | "
      "settled from (rad) | drift left at the last window | slope (per rad) | scatter "
      "|\n|---|---|---|---|---|---|---|---|---|\n";
  std::optional<double> window_from; // the latest settling angle of all quantities
  std::vector<std::string> unsettled;
  // the run's last window middle, which a quantity too short to fit still reaches
  double last = 0.0;
  for (const auto &r : series.rows) last = std::max(last, 0.5 * (r.from_rad + r.to_rad));
  for (const auto &q : kQuantities) {
    std::vector<splitbottom::AngleSample> samples;
    for (const auto &r : series.rows)
      if (const auto &v = r.*q.member)
        samples.push_back({0.5 * (r.from_rad + r.to_rad), q.scale * *v});
    auto o = options;
    if (!q.relative) o.relative_tolerance = 0.0;
    splitbottom::SteadyState s;
    try {
      s = splitbottom::steady_state(samples, o);
    } catch (const std::invalid_argument &e) {
      out += fmt::format("| {} | — ({}) | | | | | | | |\n", q.name, e.what());
      unsettled.push_back(q.name);
      continue;
    }
    std::string theta_r = "—", tail = "—", drift = "—";
    if (s.approach == splitbottom::Approach::relaxing ||
        s.approach == splitbottom::Approach::creeping) {
      theta_r = pm(s.relaxation.value("theta_r"), s.relaxation.error("theta_r"));
      tail = pm(s.tail_slope_per_rad, s.tail_slope_error_per_rad);
      drift = num(s.drift_at_last);
    }
    std::string settled = "not within the run";
    if (s.settled_rad)
      settled = num(*s.settled_rad) + (s.settled_within_run() ? "" : " (beyond the run)");
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", q.name,
                       to_string(s.approach),
                       s.steady ? pm(*s.steady, *s.steady_error) : std::string("—"), theta_r, tail,
                       settled, drift, pm(s.slope_per_rad, s.slope_error_per_rad), num(s.scatter));
    if (s.settled_within_run())
      window_from = std::max(window_from.value_or(0.0), *s.settled_rad);
    else
      unsettled.push_back(q.name);
  }
  out += "\n";
  if (unsettled.empty() && window_from)
    out +=
        fmt::format("Every quantity is settled from {} rad on (window middles): average over the "
                    "windows from there (`--skip-angle`).\n",
                    num(*window_from));
  else {
    std::string names;
    for (const auto &n : unsettled) names += (names.empty() ? "" : ", ") + n;
    out += fmt::format("Not settled within the run (to {} rad): {}. A mean over its windows is a "
                       "mean over a transient there.\n",
                       num(last), names);
  }
  return out;
}

} // namespace sbtool
