#pragma once

// The median of a sample: the middle value, or the mean of the two middle values.

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace splitbottom {

inline double median(std::vector<double> v)
{
  if (v.empty()) throw std::invalid_argument("the median of no values");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace splitbottom
