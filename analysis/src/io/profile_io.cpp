#include "splitbottom/io/profile_io.hpp"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace splitbottom {
namespace {

constexpr std::array<std::string_view, 4> kColumns = {"r", "z", "omega", "sigma"};

std::string_view trim(std::string_view s)
{
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::string lower(std::string_view s)
{
  std::string out(s);
  for (char &c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::vector<std::string_view> split_fields(std::string_view line)
{
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// line 0: a problem with the input as a whole.
[[noreturn]] void fail(const std::string &source, std::size_t line, const std::string &problem)
{
  if (line == 0) throw std::runtime_error(fmt::format("{}: {}", source, problem));
  throw std::runtime_error(fmt::format("{}:{}: {}", source, line, problem));
}

} // namespace

Profile parse_profile_csv(std::istream &in, const std::string &source)
{
  std::array<std::size_t, 4> index{};
  std::size_t n_fields = 0;
  bool have_header = false;
  Profile profile;
  std::string raw;
  std::size_t line_no = 0;

  while (std::getline(in, raw)) {
    ++line_no;
    std::string_view line(raw);
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto fields = split_fields(line);

    if (!have_header) {
      n_fields = fields.size();
      std::vector<std::string> names;
      for (auto f : fields) names.push_back(lower(f));
      std::string missing;
      for (std::size_t c = 0; c < kColumns.size(); ++c) {
        std::size_t found = names.size();
        for (std::size_t k = 0; k < names.size(); ++k) {
          if (names[k] != kColumns[c]) continue;
          if (found != names.size())
            fail(source, line_no, fmt::format("duplicate column '{}' in the header", kColumns[c]));
          found = k;
        }
        if (found == names.size())
          missing += (missing.empty() ? "" : ", ") + std::string(kColumns[c]);
        index[c] = found;
      }
      if (!missing.empty())
        fail(source, line_no,
             fmt::format("missing column(s) {} in the header '{}' (need r, z, omega, sigma)",
                         missing, line));
      have_header = true;
      continue;
    }

    if (fields.size() < n_fields)
      fail(source, line_no,
           fmt::format("truncated line: expected {} fields, found {}", n_fields, fields.size()));
    if (fields.size() > n_fields)
      fail(source, line_no,
           fmt::format("too many fields: expected {}, found {}", n_fields, fields.size()));

    std::array<double, 4> v{};
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      const std::string text(fields[index[c]]);
      if (text.empty())
        fail(source, line_no, fmt::format("empty field for column '{}'", kColumns[c]));
      char *end = nullptr;
      errno = 0;
      const double x = std::strtod(text.c_str(), &end);
      if (end != text.c_str() + text.size())
        fail(source, line_no,
             fmt::format("non-numeric value '{}' in column '{}'", text, kColumns[c]));
      if (errno == ERANGE || !std::isfinite(x))
        fail(
            source, line_no,
            fmt::format("non-finite or out-of-range value '{}' in column '{}'", text, kColumns[c]));
      v[c] = x;
    }
    if (v[3] <= 0.0)
      fail(source, line_no, fmt::format("sigma must be > 0, found {}", fields[index[3]]));
    profile.push_back({v[0], v[1], v[2], v[3]});
  }
  if (in.bad()) fail(source, line_no, "read error");
  if (!have_header) fail(source, 0, "empty file: no header line with r, z, omega, sigma");
  if (profile.empty()) fail(source, line_no, "no data rows after the header");
  return profile;
}

Profile read_profile_csv(const std::filesystem::path &path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open profile file", path.string()));
  return parse_profile_csv(in, path.string());
}

void write_profile_csv(std::ostream &out, const Profile &profile, const std::string &comment)
{
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << '\n';
  out << "r,z,omega,sigma\n";
  // fmt's default float format is the shortest text that reads back to the same double.
  for (const auto &s : profile) out << fmt::format("{},{},{},{}\n", s.r_m, s.z_m, s.omega, s.sigma);
}

void write_profile_csv(const std::filesystem::path &path, const Profile &profile,
                       const std::string &comment)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path.string()));
  write_profile_csv(out, profile, comment);
  out.flush();
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", path.string()));
}

} // namespace splitbottom
