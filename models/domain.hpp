#pragma once
// Input checks shared by the models/ laws. Not a physical law: every function
// here throws std::invalid_argument whose message names the argument, the
// value received and the allowed range, e.g.
//   "settling_velocity: s = 0.5 is out of range (1, inf)".
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sedrans::models::detail {

[[noreturn]] inline void out_of_range(const char* where, const char* name, double value,
                                      const char* range) {
  std::ostringstream os;
  os << where << ": " << name << " = " << value << " is out of range " << range;
  throw std::invalid_argument(os.str());
}

// value in (0, inf), finite
inline void require_positive(const char* where, const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) out_of_range(where, name, value, "(0, inf)");
}

// value in [0, inf), finite
inline void require_non_negative(const char* where, const char* name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) out_of_range(where, name, value, "[0, inf)");
}

// value in (lo, hi), open interval; `range` is the text quoted in the error
inline void require_open_interval(const char* where, const char* name, double value, double lo,
                                  double hi, const char* range) {
  if (!(value > lo && value < hi)) out_of_range(where, name, value, range);
}

// density ratio s = rho_p/rho_f: the laws below all contain (s - 1) in a
// square root or denominator, so a grain lighter than or as dense as the
// fluid is out of their domain.
inline void require_density_ratio(const char* where, double s) {
  if (!(s > 1.0) || !std::isfinite(s)) out_of_range(where, "s", s, "(1, inf)");
}

// value >= bound, where the bound is itself a named parameter (e.g. theta >=
// theta_d); the message quotes both, e.g. "theta = 0.1 is out of range
// [theta_d = 0.12, inf)".
inline void require_at_least(const char* where, const char* name, double value,
                             const char* bound_name, double bound) {
  if (!(value >= bound) || !std::isfinite(value)) {
    std::ostringstream range;
    range << "[" << bound_name << " = " << bound << ", inf)";
    out_of_range(where, name, value, range.str().c_str());
  }
}

// a finite number
inline void require_finite(const char* where, const char* name, double value) {
  if (!std::isfinite(value)) out_of_range(where, name, value, "(-inf, inf), finite");
}

}  // namespace sedrans::models::detail
