#pragma once

// Helpers shared by the readers of text files (chunk files, dumps, run folders): words of a line,
// numbers that must be exactly that, lines that remember whether they ended with a newline, and
// errors of the form "<source>:<line>: <problem>". Private to the library.

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace splitbottom::detail {

// Words separated by blanks, tabs or carriage returns, into `words` (cleared first).
inline void split_words(std::string_view line, std::vector<std::string_view> &words)
{
  words.clear();
  std::size_t pos = 0;
  while (true) {
    pos = line.find_first_not_of(" \t\r", pos);
    if (pos == std::string_view::npos) break;
    const auto end = line.find_first_of(" \t\r", pos);
    words.push_back(line.substr(pos, end - pos));
    if (end == std::string_view::npos) break;
    pos = end;
  }
}

inline std::vector<std::string_view> split_words(std::string_view line)
{
  std::vector<std::string_view> words;
  split_words(line, words);
  return words;
}

// The start of a line, printable, for messages about lines that are not what they should be.
inline std::string excerpt(std::string_view line)
{
  constexpr std::size_t kMax = 60;
  std::string out;
  for (char c : line.substr(0, kMax)) out += (c >= 32 && c < 127) ? c : '?';
  if (line.size() > kMax) out += "...";
  return out;
}

// "<source>:<line>: <problem>", or "<source>: <problem>" for line 0 (the file as a whole).
[[noreturn]] inline void fail(const std::string &source, std::size_t line,
                              const std::string &problem)
{
  if (line == 0) throw std::runtime_error(fmt::format("{}: {}", source, problem));
  throw std::runtime_error(fmt::format("{}:{}: {}", source, line, problem));
}

// A decimal integer and nothing else (an optional sign).
inline std::optional<std::int64_t> parse_integer(std::string_view word)
{
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (word.empty() || ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return v;
}

// A decimal floating-point number and nothing else; may be infinite or NaN ("inf", "nan"): check
// with std::isfinite. Locale-independent.
inline std::optional<double> parse_number(std::string_view word)
{
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (word.empty() || ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return v;
}

// Finite doubles only; nullopt for anything else.
inline std::optional<double> parse_real(std::string_view word)
{
  const auto v = parse_number(word);
  if (!v || !std::isfinite(*v)) return std::nullopt;
  return v;
}

// Lines with their number and whether they ended with a newline: LAMMPS ends every line it
// writes with one, so a last line without it was cut off while being written.
class LineReader {
 public:
  explicit LineReader(std::istream &in) : in_(&in) {}
  bool next()
  {
    if (!std::getline(*in_, text_)) return false;
    ++number_;
    terminated_ = !in_->eof();
    return true;
  }
  const std::string &text() const { return text_; }
  std::size_t number() const { return number_; }
  bool terminated() const { return terminated_; }
  bool bad() const { return in_->bad(); }

 private:
  std::istream *in_;
  std::string text_;
  std::size_t number_ = 0;
  bool terminated_ = true;
};

// position of a column by its name in a header
inline std::optional<std::size_t> find_name(const std::vector<std::string> &names,
                                            std::string_view name)
{
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return k;
  return std::nullopt;
}

} // namespace splitbottom::detail
