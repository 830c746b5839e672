#include "splitbottom/core/measure_status.hpp"

namespace splitbottom {

std::string_view to_string(MeasureStatus status)
{
  switch (status) {
  case MeasureStatus::ok:
    return "ok";
  case MeasureStatus::no_contacts:
    return "no_contacts";
  case MeasureStatus::non_positive_mean_force:
    return "non_positive_mean_force";
  case MeasureStatus::bad_input:
    return "bad_input";
  }
  return "unknown";
}

} // namespace splitbottom
