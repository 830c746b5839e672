#pragma once

// The outcome of a statistic over a set of contacts: ok, or why there is no value. As with fits
// (fit_result.hpp), a failed measure carries a reason and its numbers stay 0, never NaN.

#include <string_view>

namespace splitbottom {

enum class MeasureStatus {
  ok,
  no_contacts,             // the selection holds no touching contact (or no grain)
  non_positive_mean_force, // <f> <= 0: nothing to divide by
  bad_input,               // a volume <= 0, non-finite values
};

// Stable lower-case name ("ok", "no_contacts", ...) used in tables and JSON.
std::string_view to_string(MeasureStatus status);

} // namespace splitbottom
