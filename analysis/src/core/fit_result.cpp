#include "splitbottom/core/fit_result.hpp"

#include <stdexcept>
#include <utility>

namespace splitbottom {

std::string_view to_string(FitStatus status)
{
  switch (status) {
  case FitStatus::ok:
    return "ok";
  case FitStatus::too_few_points:
    return "too_few_points";
  case FitStatus::no_band:
    return "no_band";
  case FitStatus::band_at_wall:
    return "band_at_wall";
  case FitStatus::no_convergence:
    return "no_convergence";
  case FitStatus::bad_input:
    return "bad_input";
  }
  return "unknown";
}

const FitParameter *FitResult::find(std::string_view name) const
{
  for (const auto &p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

const FitParameter &FitResult::at(std::string_view name) const
{
  if (const auto *p = find(name)) return *p;
  std::string msg = "fit has no parameter '" + std::string(name) + "'";
  if (!ok()) msg += " (status " + std::string(to_string(status)) + ": " + reason + ")";
  throw std::out_of_range(msg);
}

FitResult FitResult::failure(FitStatus status, std::string reason)
{
  FitResult r;
  r.status = status;
  r.reason = reason.empty() ? std::string(to_string(status)) : std::move(reason);
  return r;
}

} // namespace splitbottom
