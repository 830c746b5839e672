#pragma once

// Normal-force statistics of the contacts of a region (Sec. IV of the paper): the mean force and
// Shaebani's prediction from the region's contact stress (contact_stress.hpp), the mean positive
// and negative forces, the fractions of repulsive and attractive contacts, the mean overlap over
// the plastic limit delta^p_max, the PDF of f/<f> with its stretched-exponential tail
// (force_pdf.hpp), and, given the flow, the forces along the strain-rate eigen-directions
// (strain_rate_directions.hpp). The normal force f = f_n . n is positive when repulsive; a contact
// with f = 0 counts as neither repulsive nor attractive.

#include "splitbottom/contacts/contact_region.hpp"
#include "splitbottom/contacts/contact_stress.hpp"
#include "splitbottom/contacts/force_pdf.hpp"
#include "splitbottom/contacts/strain_rate_directions.hpp"
#include "splitbottom/core/contact_law.hpp"
#include "splitbottom/core/fit_result.hpp"
#include "splitbottom/core/measure_status.hpp"
#include "splitbottom/io/contact_sample.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace splitbottom {

struct ForceStatisticsOptions {
  LudingParameters law; // for delta^p_max
  ForcePdfOptions pdf;
  TailFitOptions tail;
  double direction_threshold = 0.9;
};

struct ForceStatistics {
  MeasureStatus status = MeasureStatus::bad_input;
  std::string reason;
  std::string region;   // ContactRegion::description()
  ContactStress stress; // p, phi, C, g2, <f>, Shaebani's <f>, counts
  std::size_t n_contacts = 0;
  std::size_t n_repulsive = 0, n_attractive = 0;
  double mean_force_N = 0.0;
  double shaebani_mean_force_N = 0.0;
  double mean_positive_force_N = 0.0; // 0 when there is none
  double mean_negative_force_N = 0.0; // <= 0; 0 when there is none
  double fraction_repulsive = 0.0;
  double fraction_attractive = 0.0;
  double mean_overlap_over_plastic_limit = 0.0; // mean of delta / delta^p_max(a12) per contact
  ForcePdf pdf;                                 // of f / <f>
  FitResult tail; // alpha, f0, log_A; a failure when the tail is too thin or <f> <= 0
  std::optional<DirectionSplit> directions;

  bool ok() const { return status == MeasureStatus::ok; }
};

// The statistics of the contacts of `set` inside `region`; the directions when a gradient is
// given (band_omega_gradient). Statuses: those of contact_stress; non_positive_mean_force (then
// the counts, fractions and means are still filled, but there is no PDF, tail or split).
ForceStatistics force_statistics(const ContactSet &set, const ContactRegion &region,
                                 const ForceStatisticsOptions &options = {},
                                 const OmegaGradient *gradient = nullptr);

} // namespace splitbottom
