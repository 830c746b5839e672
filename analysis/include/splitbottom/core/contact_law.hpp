#pragma once

// The luding normal contact law's plastic limit and pull-off force (docs/design.md, Sec. II of
// the paper): with a12 = 2 a1 a2 / (a1 + a2),
//   delta* = kp / (kp - k1) phi_f a12                      (delta^p_max, the plastic limit overlap)
//   k2(dm) = k1 + (kp - k1) min(dm, delta*) / delta*
//   f_m(dm) = -kc (k2 - k1) / (k2 + kc) min(dm, delta*)    (the pull-off force, <= 0)
// There are no default values: a run's law comes from its parameters.txt (run_parameters.hpp).

namespace splitbottom {

struct LudingParameters {
  double k1_N_per_m = 0.0; // loading stiffness
  double kp_N_per_m = 0.0; // limit unloading stiffness (> k1)
  double kc_N_per_m = 0.0; // adhesion stiffness (>= 0)
  double phi_f = 0.0;      // plastic limit fraction [-]
};

// Throws std::invalid_argument naming the value unless 0 < k1 < kp, kc >= 0 and phi_f > 0 (all
// finite).
void validate(const LudingParameters &law);

// a12 = 2 a1 a2 / (a1 + a2) [m]; a12 = a for two grains of radius a.
double reduced_radius_m(double a1_m, double a2_m);

// delta* = kp / (kp - k1) phi_f a12 [m].
double plastic_limit_overlap_m(const LudingParameters &law, double a12_m);

// k2(dm) [N/m], kp once dm >= delta*.
double unloading_stiffness_N_per_m(const LudingParameters &law, double max_overlap_m, double a12_m);

// f_m(dm) [N], <= 0 (0 for kc = 0 or dm <= 0).
double pulloff_force_N(const LudingParameters &law, double max_overlap_m, double a12_m);

} // namespace splitbottom
