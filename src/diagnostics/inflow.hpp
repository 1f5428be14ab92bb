#pragma once
// q(x) downstream of a zero-flux inflow (coupling/inflow.hpp) and the length
// over which it saturates (paper, section "Saturation length and time":
// the flux equation dq/dx = (q_sat - q)/L_sat, whose solution from q(0) = q_0
// is q(x) = q_sat + (q_0 - q_sat) exp(-x/L_sat)).
//
// - InflowSampler bins the grain flux of the growth region (from the strip's
//   downstream end to the catch zone) along x, one profile per time batch:
//   q_b(x) = (pi/6) sum_bin (d_p/d)^3 u_x / (phi_b bin W), averaged over the
//   samples of batch b (defqsatnum per unit bed width, binned in x).
// - make_inflow_profile, fit_lsat_profile: the batch profiles -> q(x) with its standard error
//   over the batches, the far-field flux (mean over the downstream half), the
//   entry lengths x_10 and x_50 and the fit of the relaxation above, with a
//   jackknife error over the batches.
// Units: DEM units (tab:units): x [d], q [d sqrt(g d)].
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "coupling/inflow.hpp"
#include "models/fits.hpp"

namespace sedrans::diagnostics {

// Whether the time batches of q(x) are independent, as the standard errors
// over them assume (q_err, q_far_err, the jackknife of l_sat): the mean of a
// batch of length T_b of a series with integrated autocorrelation time
// tau_int is correlated with its neighbours' unless T_b is well above
// tau_int, and with T_b < 2 tau_int the spread of the batch means
// understates the error (a batch must span about two correlation times).
// tau_int is that of the far-field flux q_far(t) (the mean over the
// downstream half of the bins, sampled with q(x); models::
// autocorrelation_mean, in the units of t).
struct BatchCorrelation {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double batch_length = nan;  // duration / batches [sqrt(d/g)]
  double tau_int = nan;       // of q_far(t) [sqrt(d/g)]
  bool window_found = false;  // the automatic window of tau_int was found (else the series is too short for it)
  // batch_length < 2 tau_int, or tau_int not measured (window not found, or
  // fewer than 4 samples): the error bars over the batches are too small
  bool correlated = true;
};
// The check of a series x sampled at equally spaced times t (t in the units
// of batch_length).
BatchCorrelation batch_correlation(const std::vector<double>& t, const std::vector<double>& x, double batch_length);

class InflowSampler {
 public:
  // span: length of the growth region [d]; bins of `bin` d (floor(span/bin)
  // of them); `batches` equal time batches over `duration`.
  InflowSampler(double span, double bin, int batches, double duration);
  // One sample of the grains at time t since the start of the averaging.
  void sample(const dem::Particles& p, const coupling::InflowStrip& strip, double t);
  // q per batch and bin [d sqrt(g d)]: phi_b of the bed, W its width [d].
  std::vector<std::vector<double>> batch_profiles(double phi_b, double width) const;
  std::size_t bins() const { return nb_; }
  double bin() const { return bin_; }
  // The batches' independence, from the far-field flux of every sample.
  BatchCorrelation batch_correlation() const;

 private:
  double span_, bin_, duration_;
  std::size_t nb_;
  std::vector<std::vector<double>> acc_;  // per batch and bin: sum of (d_p/d)^3 u_x
  std::vector<long> ns_;                  // samples per batch
  std::vector<double> t_, far_;           // each sample's time and sum of (d_p/d)^3 u_x over the downstream half
};

// q(x) and its reduction (see above). summary.json writes these scalars
// under its own names (l_err as l_sat_err, far_first/far_last as
// q_far_first/q_far_last, q_sat/q0 as lsat_q_sat/lsat_q0; docs/output.md).
struct InflowProfile {
  double bin = 0;                        // [d]
  std::vector<double> x, q, q_err;       // bin centres downstream of the strip [d], q and its standard error
  std::vector<std::vector<double>> batches;  // q per time batch
};
InflowProfile make_inflow_profile(std::vector<std::vector<double>> batches, double bin);

struct LsatProfileFit {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double q_far = nan, q_far_err = nan;      // far field: mean over the downstream half; error over the batches (>= 4)
  double far_first = nan, far_last = nan;   // its mean over the first and the last quarter of the batches
  double x10 = nan, x50 = nan;              // first bin centre with q above 10 % / 50 % of q_far [d]
  double x_max = 0;                         // downstream end of the last bin [d]
  double fit_x0 = 0;                        // start of the fitted range (0, or x_50 with from_x50) [d]
  bool ok = false;                          // the fit converged
  std::string failure;                      // why it did not
  double l_sat = nan, l_err = nan;          // fitted length and its error [d] (models::leave_one_out_error)
  // l_err: the jackknife over the time batches, or the fit's own error when
  // fewer than 2 leave-one-out fits are kept
  models::ErrorSource l_err_source = models::ErrorSource::fit;
  double q_sat = nan, q0 = nan, chi2_dof = nan;
  int loo_rejected = 0;  // leave-one-out fits left out of the jackknife (outside (0, fitted range) or failed)
};
// from_x50: fit only the approach to saturation, from x_50 on with x measured
// from there (saltation: from a zero flux the flux first grows by the splash
// avalanche, a sigmoid, not a relaxation; eq:lsatsal's L_sat is its approach
// to saturation). Otherwise the whole profile, q_0 free.
LsatProfileFit fit_lsat_profile(const InflowProfile& p, bool from_x50);

// Scour: the largest drop of the bed level from `before` to `after` within
// max(20 d, 3 L_sat) of the strip (L_sat NaN: 10 d), and the mean change over
// the downstream half of the segments [d].
struct ScourResult {
  double scour = 0, far_change = std::numeric_limits<double>::quiet_NaN();
};
ScourResult bed_scour(const std::vector<double>& seg_x, const std::vector<double>& before,
                      const std::vector<double>& after, double l_sat);

}  // namespace sedrans::diagnostics
