#include "splitbottom/contacts/force_statistics.hpp"

#include <fmt/format.h>

namespace splitbottom {

ForceStatistics force_statistics(const ContactSet &set, const ContactRegion &region,
                                 const ForceStatisticsOptions &options,
                                 const OmegaGradient *gradient)
{
  validate(options.law);
  ForceStatistics s;
  s.region = region.description();
  const auto selected = select(set, region);
  s.stress = contact_stress(selected, region.volume_m3());
  s.n_contacts = selected.contacts.size();
  if (!s.stress.ok()) {
    s.status = s.stress.status;
    s.reason = s.stress.reason;
    s.tail = FitResult::failure(FitStatus::too_few_points, s.reason);
    return s;
  }
  double positive = 0.0, negative = 0.0, overlap = 0.0;
  for (const auto &c : selected.contacts) {
    if (c.normal_force_N > 0.0) positive += c.normal_force_N, ++s.n_repulsive;
    if (c.normal_force_N < 0.0) negative += c.normal_force_N, ++s.n_attractive;
    overlap += c.overlap_m /
               plastic_limit_overlap_m(options.law, reduced_radius_m(c.radius1_m, c.radius2_m));
  }
  const double n = static_cast<double>(s.n_contacts);
  s.mean_force_N = s.stress.mean_force_N;
  s.shaebani_mean_force_N = s.stress.shaebani_mean_force_N;
  if (s.n_repulsive > 0) s.mean_positive_force_N = positive / static_cast<double>(s.n_repulsive);
  if (s.n_attractive > 0) s.mean_negative_force_N = negative / static_cast<double>(s.n_attractive);
  s.fraction_repulsive = static_cast<double>(s.n_repulsive) / n;
  s.fraction_attractive = static_cast<double>(s.n_attractive) / n;
  s.mean_overlap_over_plastic_limit = overlap / n;
  if (!(s.mean_force_N > 0.0)) {
    s.status = MeasureStatus::non_positive_mean_force;
    s.reason = fmt::format("mean force {:.4g} N of {} contacts is not positive: no f/<f>",
                           s.mean_force_N, s.n_contacts);
    s.tail = FitResult::failure(FitStatus::bad_input, s.reason);
    return s;
  }
  std::vector<double> x;
  x.reserve(selected.contacts.size());
  for (const auto &c : selected.contacts) x.push_back(c.normal_force_N / s.mean_force_N);
  s.pdf = make_force_pdf(x, options.pdf);
  s.tail = fit_stretched_exponential_tail(s.pdf, options.tail);
  if (gradient)
    s.directions = split_by_direction(selected.contacts, *gradient, s.mean_force_N,
                                      options.direction_threshold, options.pdf);
  s.status = MeasureStatus::ok;
  return s;
}

} // namespace splitbottom
