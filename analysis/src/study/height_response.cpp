#include "splitbottom/study/height_response.hpp"

#include <fmt/format.h>

namespace splitbottom {

std::vector<double> response_levels()
{
  std::vector<double> levels;
  for (int k = 1; k <= 9; ++k) levels.push_back(0.1 * k);
  return levels;
}

std::vector<HeightResponse> height_response(const SweepRow &lo, const SweepRow &hi,
                                            const std::vector<double> &levels)
{
  std::vector<HeightResponse> out;
  for (const double z : levels) {
    HeightResponse r;
    r.z_over_H = z;
    const auto w_lo = width_at(lo.rows, z), w_hi = width_at(hi.rows, z);
    if (w_lo && w_hi && w_lo->value > 0.0) r.width_ratio = w_hi->value / w_lo->value;
    const auto c_lo = centre_at(lo.rows, z), c_hi = centre_at(hi.rows, z);
    if (c_lo && c_hi) r.centre_shift_m = c_hi->value - c_lo->value;
    out.push_back(r);
  }
  return out;
}

std::string width_ratio_cell(const HeightResponse &r)
{
  return r.width_ratio ? fmt::format("{:.3f}", *r.width_ratio) : "—";
}

std::string centre_shift_cell_mm(const HeightResponse &r)
{
  return r.centre_shift_m ? fmt::format("{:+.2f}", 1e3 * *r.centre_shift_m) : "—";
}

} // namespace splitbottom
