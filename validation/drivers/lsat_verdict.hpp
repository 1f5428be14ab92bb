#pragma once
// Whether the flux profile of a direct L_sat measurement (validate_saturation,
// part (b): the flux growing downstream of an inflow of zero flux, fitted by
// q(x) = q_sat + (q_0 - q_sat) exp(-x/L_sat)) determines L_sat.
//
// A fit is a result only if its length lies inside the measured range
// (0, x_max) and its error bar is below the value. Otherwise L_sat is
// undetermined, and the reason says what the profile shows instead: a flux
// saturated within the first bin (an upper bound from the bin width), a flux
// that has not saturated in the domain, or only the entry length x_10. (A
// fit of an unsaturated profile can run away to lengths of 1e10 d, or to an
// error bar larger than the value; neither is a measurement of L_sat.)
#include <cmath>
#include <string>

#include "core/output.hpp"
#include "transport_sweep.hpp"

namespace sedrans::validation {

struct LsatFit {
  bool ok = false;        // the fit converged
  std::string failure;    // why it did not
  double bin = 0;         // width of the profile's bins [d]
  double x_max = 0;       // downstream end of the last bin [d]
  double l_sat = NAN, l_err = NAN;  // fitted length and its error bar [d]
  double x10 = NAN;       // centre of the first bin with q > 10 % of q_far [d]
  double q_far = NAN;     // far-field flux: mean over the downstream half
  double q_far_err = NAN; // its standard error over the time batches (NaN: not known)
  double far_first = NAN, far_last = NAN;  // its mean over the first and the last quarter of the batches
  double fit_x0 = 0;      // start of the fitted range [d] (0: the whole profile; saltation: x_50)
};

// u such that a bin [0, u L] averages 10 % of q_sat for q_sat (1 - exp(-x/L)):
// 1 - (1 - e^-u)/u = 0.1 (u = 0.2146). A first bin above 10 % means bin/L > u.
inline double first_bin_ten_percent_u() {
  double lo = 1e-3, hi = 2.0;
  for (int k = 0; k < 60; ++k) {
    const double u = 0.5 * (lo + hi);
    (1.0 - (1.0 - std::exp(-u)) / u < 0.1 ? lo : hi) = u;
  }
  return 0.5 * (lo + hi);
}

// Empty if the fit determines L_sat; otherwise why not, in words (no "nan"
// in the words: they go to results.tsv).
inline std::string lsat_undetermined(const LsatFit& f) {
  // A profile of a flux that died out during the measurement, or that is not
  // resolved, is no saturation profile whatever the fit gives (a fit can
  // return a tidy length with a small error bar for a far-field flux of a
  // thousandth of the periodic box's at the same Theta: transport had stopped).
  if (std::isfinite(f.far_first) && std::isfinite(f.far_last) && f.far_first > 0.0 && f.far_last < 0.5 * f.far_first)
    return "the flux died out during the measurement (far-field flux " + num3(f.far_first) + " in the first quarter, " +
           num3(f.far_last) + " in the last)";
  if (std::isfinite(f.q_far_err) && !(f.q_far > 3.0 * f.q_far_err))
    return "the far-field flux is not resolved (" + (std::isfinite(f.q_far) ? num3(f.q_far) : std::string("undefined")) +
           " +- " + num3(f.q_far_err) + ")";
  if (!f.ok) return "the fit failed (" + f.failure + ")";
  if (!(f.x_max > 0.0)) return "no bins downstream of the strip";
  std::string why;
  const double range = f.x_max - f.fit_x0;  // the fit's own range
  if (!(f.l_sat > 0.0 && f.l_sat < range))
    why = "the fitted length " + num3(f.l_sat) + " d lies outside the measured range (0, " + num3(range) + " d" +
          (f.fit_x0 > 0.0 ? " fitted from x = " + num3(f.fit_x0) + " d" : std::string()) + ")";
  else if (!(f.l_err < f.l_sat))
    why = "the fit does not constrain it (" + num3(f.l_sat) + " +- " + num3(f.l_err) + " d)";
  else
    return "";
  if (!(f.q_far > 0.0))
    return why + "; the far-field flux is " + (std::isfinite(f.q_far) ? num3(f.q_far) : std::string("undefined")) +
           ": no transport to saturate";
  if (f.x10 <= f.bin)
    return why + "; the flux exceeds 10 % of its far-field value in the first bin (x_10 = " + num3(f.x10) +
           " d): L_sat < " + num3(f.bin / first_bin_ten_percent_u()) + " d, below what " + num3(f.bin) + " d bins resolve";
  if (!std::isfinite(f.x10))
    return why + "; no bin reaches 10 % of the downstream-half mean: the profile has no entry length";
  if (f.x10 > 0.5 * f.x_max)
    return why + "; the flux stays below 10 % of its downstream-half mean up to x_10 = " + num3(f.x10) + " of " +
           num3(f.x_max) + " d: it has not saturated in this domain";
  return why + "; x_10 = " + num3(f.x10) + " d would give L_sat ~ x_10 / 0.105 = " + num3(f.x10 / 0.105) +
         " d for a pure exponential";
}

}  // namespace sedrans::validation
