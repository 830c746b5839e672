#pragma once

// The Student-t confidence interval of a mean, from the scatter of the values it is taken over.

#include "splitbottom/core/scatter.hpp"

namespace splitbottom {

// The standard error of a mean over independent runs (packings), sd / sqrt(n).
double standard_error(const Scatter &s);

// The half-width of the `level` confidence interval of a mean over packings: Student's
// t_{(1+level)/2, n-1} standard errors (12.7 for two packings, 4.30 for three, 3.18 for four at
// 95 %), so that few packings do not pass for many; 0 for n < 2. Throws std::invalid_argument for
// a level outside (0, 1).
double confidence_half_width(const Scatter &s, double level = 0.95);

} // namespace splitbottom
