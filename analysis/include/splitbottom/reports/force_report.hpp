#pragma once

// Plain-text, CSV and JSON forms of the Bond numbers and force statistics.

#include "splitbottom/contacts/bond_number.hpp"
#include "splitbottom/contacts/force_statistics.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace splitbottom {

std::string bond_summary(const GlobalBondNumber &global, const std::vector<LocalBondNumber> &local);
// {"global": {...}, "local": [{...}, ...]}; failed measures have status and reason only.
std::string bond_json(const GlobalBondNumber &global, const std::vector<LocalBondNumber> &local);

std::string force_statistics_summary(const std::vector<ForceStatistics> &regions);
// One line per region: z range, status, counts, p, <f>, Shaebani's <f>, f_pos, f_neg, fractions,
// overlap, alpha, f0 (with errors), and the mean force per direction relative to <f>.
void write_force_statistics_csv(std::ostream &out, const std::vector<ForceStatistics> &regions);
// Everything, PDFs included.
std::string force_statistics_json(const std::vector<ForceStatistics> &regions);

} // namespace splitbottom
