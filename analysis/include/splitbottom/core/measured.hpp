#pragma once

// A measured value with its one-standard-error uncertainty.

namespace splitbottom {

struct Measured {
  double value = 0.0;
  double error = 0.0; // one standard error
};

} // namespace splitbottom
