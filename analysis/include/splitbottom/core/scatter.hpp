#pragma once

// The scatter of a set of values: how many, their mean and their sample standard deviation.

#include <cstddef>
#include <vector>

namespace splitbottom {

struct Scatter {
  std::size_t n = 0; // values present
  double mean = 0.0;
  double sd = 0.0; // sample standard deviation (n - 1); 0 for n < 2
};
Scatter scatter_of(const std::vector<double> &values);

} // namespace splitbottom
