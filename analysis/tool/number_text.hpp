#pragma once

// Internal to sbtool: a number given as text (an option's value, a CSV field), whole and finite.

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace sbtool {

// The number `text` spells out in full, or nullopt (empty, trailing characters, not finite).
inline std::optional<double> parse_finite(const std::string &text)
{
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception &) {
    return std::nullopt;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

} // namespace sbtool
