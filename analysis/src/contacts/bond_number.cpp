#include "splitbottom/contacts/bond_number.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace splitbottom {

GlobalBondNumber global_bond_number(const ContactSet &set, const GlobalBondOptions &options)
{
  validate(options.law);
  if (!(options.layer_diameters > 0.0))
    throw std::invalid_argument(fmt::format("global Bond number: layer_diameters = {} must be > 0",
                                            options.layer_diameters));
  GlobalBondNumber b;
  b.frames = set.frames;
  double a_sum = 0.0;
  for (const auto &g : set.grains)
    if (options.size_type == 0 || g.type == options.size_type) {
      a_sum += g.radius_m;
      ++b.n_grains;
    }
  if (b.n_grains == 0) {
    b.status = MeasureStatus::no_contacts;
    b.reason =
        options.size_type == 0
            ? std::string("no grains: the mean size is unknown")
            : fmt::format("no grains of type {}: the mean size is unknown", options.size_type);
    return b;
  }
  b.mean_radius_m = a_sum / static_cast<double>(b.n_grains);
  b.plastic_limit_overlap_m = plastic_limit_overlap_m(options.law, b.mean_radius_m);
  b.pulloff_force_N = pulloff_force_N(options.law, b.plastic_limit_overlap_m, b.mean_radius_m);
  b.layer_top_m = options.layer_diameters * 2.0 * b.mean_radius_m;
  double f_sum = 0.0;
  for (const auto &c : set.contacts)
    if (c.z_m() < b.layer_top_m) {
      f_sum += c.normal_force_N;
      ++b.n_contacts;
    }
  if (b.n_contacts == 0) {
    b.status = MeasureStatus::no_contacts;
    b.reason = fmt::format("no contact within {:g} diameters (z < {:.4g} m) of the bottom",
                           options.layer_diameters, b.layer_top_m);
    return b;
  }
  b.mean_force_N = f_sum / static_cast<double>(b.n_contacts);
  if (!(b.mean_force_N > 0.0)) {
    b.status = MeasureStatus::non_positive_mean_force;
    b.reason = fmt::format("mean force {:.4g} N of the {} contacts near the bottom is not positive",
                           b.mean_force_N, b.n_contacts);
    return b;
  }
  b.bond_number = -b.pulloff_force_N / b.mean_force_N;
  b.status = MeasureStatus::ok;
  return b;
}

double analytical_pulloff_force_N(const LudingParameters &law, double p_over_p_max,
                                  double plastic_limit_overlap_m)
{
  const double x = std::clamp(p_over_p_max, 0.0, 1.0);
  const double k1 = law.k1_N_per_m, kp = law.kp_N_per_m, kc = law.kc_N_per_m;
  return -kc * (kp - k1) * plastic_limit_overlap_m * x * x / (kc + k1 + (kp - k1) * x);
}

GlobalBondNumber global_bond_number(const std::vector<ContactSet> &snapshots,
                                    const GlobalBondOptions &options)
{
  ContactSet pooled;
  for (const auto &s : snapshots) append(pooled, s);
  auto b = global_bond_number(pooled, options);
  if (!b.ok() || snapshots.size() < 2) return b;
  std::vector<double> values;
  for (std::size_t i = 0; i < snapshots.size(); ++i) {
    const auto one = global_bond_number(snapshots[i], options);
    if (!one.ok()) {
      b.status = one.status;
      b.reason = fmt::format("snapshot {}: {}", i, one.reason);
      return b;
    }
    values.push_back(one.bond_number);
  }
  const double n = static_cast<double>(values.size());
  double mean = 0.0;
  for (const double v : values) mean += v / n;
  double ss = 0.0;
  for (const double v : values) ss += (v - mean) * (v - mean);
  b.bond_number_error = std::sqrt(ss / (n - 1.0) / n);
  return b;
}

LocalBondNumber local_bond_number(const ContactSet &set, const ContactRegion &region,
                                  const LocalBondOptions &options)
{
  validate(options.law);
  LocalBondNumber b;
  b.region = region.description();
  const auto selected = select(set, region);
  b.stress = contact_stress(selected, region.volume_m3());
  if (!b.stress.ok()) {
    b.status = b.stress.status;
    b.reason = b.stress.reason;
    return b;
  }
  const double n = static_cast<double>(selected.contacts.size());
  double a12_sum = 0.0, fm_sum = 0.0;
  for (const auto &c : selected.contacts) {
    a12_sum += reduced_radius_m(c.radius1_m, c.radius2_m);
    fm_sum += c.pulloff_force_N;
    b.strongest_pulloff_force_N = std::min(b.strongest_pulloff_force_N, c.pulloff_force_N);
  }
  b.mean_pulloff_force_N = fm_sum / n;
  b.mean_reduced_radius_m = a12_sum / n;
  b.plastic_limit_overlap_m = plastic_limit_overlap_m(options.law, b.mean_reduced_radius_m);
  const double f = b.stress.mean_force_N;
  if (!(f > 0.0)) {
    b.status = MeasureStatus::non_positive_mean_force;
    b.reason = fmt::format("mean force {:.4g} N of the {} contacts is not positive", f,
                           selected.contacts.size());
    return b;
  }
  b.simulation_bond_number = -b.mean_pulloff_force_N / f;

  const double pi = std::acos(-1.0);
  const double denominator = b.stress.solid_fraction * b.stress.coordination * b.stress.g2;
  if (!(denominator > 0.0) || !(b.stress.pressure_Pa > 0.0)) {
    b.status = MeasureStatus::bad_input;
    b.reason = fmt::format("p = {:.4g} Pa, phi C g2 = {:.4g}: no representative area for the "
                           "analytical pull-off force",
                           b.stress.pressure_Pa, denominator);
    return b;
  }
  b.representative_area_m2 = 4.0 * pi * b.stress.mean_radius2_m2 / denominator;
  b.p_max_Pa = options.p_max_Pa
                   ? *options.p_max_Pa
                   : options.law.k1_N_per_m * b.plastic_limit_overlap_m / b.representative_area_m2;
  if (!(b.p_max_Pa > 0.0) || !std::isfinite(b.p_max_Pa)) {
    b.status = MeasureStatus::bad_input;
    b.reason = fmt::format("p_max = {} Pa must be > 0", b.p_max_Pa);
    return b;
  }
  b.p_over_p_max = b.stress.pressure_Pa / b.p_max_Pa;
  b.analytical_pulloff_force_N =
      analytical_pulloff_force_N(options.law, b.p_over_p_max, b.plastic_limit_overlap_m);
  b.analytical_bond_number = -b.analytical_pulloff_force_N / f;
  b.status = MeasureStatus::ok;
  return b;
}

} // namespace splitbottom
