#include "splitbottom/core/scatter.hpp"

#include <cmath>

namespace splitbottom {

Scatter scatter_of(const std::vector<double> &xs)
{
  Scatter s;
  s.n = xs.size();
  if (s.n == 0) return s;
  double sum = 0.0;
  for (const double x : xs) sum += x;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n > 1) {
    double ss = 0.0;
    for (const double x : xs) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  }
  return s;
}

} // namespace splitbottom
