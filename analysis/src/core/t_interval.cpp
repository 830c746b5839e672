#include "splitbottom/core/t_interval.hpp"

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include <cmath>
#include <stdexcept>

namespace splitbottom {

double standard_error(const Scatter &s)
{
  return s.n > 1 ? s.sd / std::sqrt(static_cast<double>(s.n)) : 0.0;
}

double confidence_half_width(const Scatter &s, double level)
{
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument(
        fmt::format("confidence level {:g}: must lie strictly between 0 and 1", level));
  if (s.n < 2) return 0.0;
  return gsl_cdf_tdist_Pinv(0.5 * (1.0 + level), static_cast<double>(s.n - 1)) * standard_error(s);
}

} // namespace splitbottom
