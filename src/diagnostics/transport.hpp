#pragma once
// Diagnostics of a coupled transport run, from the paper's definitions:
//   q_sat  = (1/(A phi_b)) sum_p V_p u_p                      (defqsatnum)
//   n      = (sum_p v_p u_p)^2 / (A sum_p v_p u_p^2)          (defnumn)
//   u-bar  = sum_p v_p u_p^2 / sum_p v_p u_p                  (defnumup)
//   <w^2>  = sum_p v_p u_p w_p^2 / sum_p v_p u_p   (flux-weighted, so that
//            the static bed does not count; figLS's "vertical energy")
//   theta(z), phi(z): volume flux density and volume fraction per layer
//            (fig1, figQZ), int theta dz = q_sat
//   z-bar, lambda: models::transport_layer from z = 0 (phi = phi_b/2)
//   u(z), l(z), tau_f, tau_visc, tau_turb (fig_hydro, figTauZ, figUZ),
//   tau_p(z) (eq:taup) and the momentum check tau_f + tau_p = rho_f u_*^2,
//   z0 from u = (u_*/kappa) ln(z/z0) on the log region above the grains,
//   n_t of the ensemble of grains faster than sqrt(g d)/2 at t_E (figExt),
//            fitted with models::fit_expo_decay_nt (ExpoDecaynt).
// v_p = (d_p/d)^3 weights a polydisperse grain by its volume (V_p = (pi/6) v_p
// d^3), so q_sat = (pi/6) n u-bar / phi_b holds exactly (qsatnup).
// Error bars of the time-series scalars (q_sat, n, u-bar, <w^2>, u_1d): the
// integrated autocorrelation time of the steady part with Sokal's automatic
// window and the subtracted mean's bias corrected (models::
// autocorrelation_mean); summary.json gives it as X_err with X_tau_int
// [sqrt(d/g)], X_n_eff and, for q_sat, the batch-means error of the same
// part (q_sat_err_batch_means, the estimator before) and whether the window
// was found (q_sat_err_window_found; false: the run is shorter than ~10
// tau_int, too short for its own error bar). Batch means with 10 batches
// over the steady part of a quick-tier run are shorter than 2 tau_int of
// the flux (tau_int ~ 12 sqrt(d/g) in water at 2.5 Theta_d): their error
// bars were about 2.2 times too small against an ensemble of seeds (validation/
// README.md, "Error bars of time averages").
// Profile-derived numbers (lambda, z-bar, z0, tau residual) from the scatter
// of the values of the time blocks of the steady part.
// Steady state (detect_steady): the earliest t_ss in {0.1, 0.2, ..., 0.6} T
// whose [t_ss, T] passes three tests for q_sat and for n: the means of its
// two halves agree, the mean of its first fifth agrees with that of its
// second half (Geweke's comparison: an initial transient sits in the first
// fifth, where the halves dilute it), and its 10 batch means have no linear
// trend. Each test is at the Student-t critical value of its degrees of
// freedom (5 batches a part: 8; 10 batch means: 8) for a false-alarm
// probability `steady_alpha` over the six tests together (Bonferroni); if
// none passes, the last half is used and steady = false. A start that
// passes is moved, if need be, to 4 integrated autocorrelation times of
// q_sat or n (the longer, measured on the part) after the flow started
// (at most to the half; not where that tau_int's window is not found): the
// transient from the start relaxes on the time
// of the fluctuations, and after 4 tau_int it is e^-4 of its amplitude
// (in the quick tier's water box, tau_int ~ 12 sqrt(d/g), the tests above
// let runs of 150 start at 15, and the mean over [15, 150] is 3.3 +- 1.7 %
// below the long-run mean over 16 beds). (Before: halves and
// trend only, at a fixed 2 standard errors, i.e. ~8 % tests with so few
// batches, four of them. On synthetic stationary series of a paper run's
// length, thresholds of ~2 standard errors lose the first start in about a
// quarter of the series, these critical values in 3 %;
// tests/coupling/test_diagnostics.cpp.)
// Units: DEM units (tab:units); stresses in rho_f u_*^2 in the fluid table.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/output.hpp"
#include "coupling/solver.hpp"

namespace sedrans::core {
class CheckpointWriter;
class CheckpointReader;
}  // namespace sedrans::core

namespace sedrans::diagnostics {

struct TransportSpec {
  double duration = 100.0;        // run length [sqrt(d/g)] (sets the time blocks)
  double sample_interval = 0.05;  // [sqrt(d/g)] between samples
  int blocks = 20;                // time blocks of the profile averages
  int batches = 10;               // batches of the steadiness tests (and of q_sat_err_batch_means)
  double steady_alpha = 0.05;     // false-alarm probability of the steadiness tests together
  double exchange_start = -1.0;   // t_E [sqrt(d/g)]; < 0: 0.4 duration
  // Under steps of Theta (transport.theta_step): the fluid profiles average
  // only the samples taken at this Shields number (their units u_* and
  // nu/u_*, and the column mesh, change with Theta); 0: every sample.
  double fluid_theta = 0.0;
  double exchange_speed = 0.5;    // [sqrt(g d)] (paper: sqrt(g d)/2)
  double log_z_min = -1.0;        // log region for z0 (above the surface) [d]; < 0: auto
  double log_z_max = -1.0;
  // The fixed grains count in phi(z) (not in the flux, n, u-bar): the frozen
  // bed of grains.bed = "rigid", whose phi_b and surface the profiles use.
  bool fixed_volume = false;
};

struct Estimate {
  double value = 0, error = 0;
  // time-series scalars: integrated autocorrelation time [sqrt(d/g)],
  // effective independent samples, and whether the automatic window was found
  double tau_int = NAN, n_eff = NAN, dof = NAN;  // dof: of the error estimate (models::AutocorrelationMean)
  bool window_found = false;
  double error_batch_means = NAN;  // the batch-means error of the same samples
};

struct TransportResults {
  bool steady = false;
  double t_steady = 0;
  double phi_b = 0, z_surface = 0;
  Estimate q_sat, n, u_bar, w2, lambda, z_bar, z0, q_profile, u_1;
  double u_1_sd = 0;  // standard deviation of u1 over the steady part (oscillation of the coupling)
  double momentum_residual_max = 0, momentum_residual_rms = 0;  // |tau_f + tau_p - 1| on [0, z_grains]
  double z_grains = 0;            // top of the transport layer used for the check (99.9 % of q)
  double log_z_min = 0, log_z_max = 0;
  std::string z0_note;  // why z0 is undetermined (empty when it is)
  // exchange time
  bool exchange_fitted = false;
  double t_ex = 0, t_ex_err = 0, n0 = 0, n_inf = 0, ensemble_size = 0;
  std::string exchange_note;
  // profiles (z shifted: 0 at phi = phi_b/2)
  std::vector<double> pz, phi, theta, u_p, w2_z;
  std::vector<double> fz, fu, fl, ftau, fvisc, fturb, ftaup;
  // time series
  std::vector<double> t, q, nn, ub, ww, u1;  // u1: fluid u at 1 d above the initial surface [u_*]
  // the imposed Theta of each sample, under steps of Theta (transport.theta_step; empty: none);
  // filled by the caller, written as a last column of timeseries.dat
  std::vector<double> theta_imposed;
  std::vector<double> et, ent;
};

// The steady-state test of the header comment on a time series t (sorted)
// with the two quantities x1 and x2 (q_sat and n) sampled at t.
struct SteadyState {
  bool steady = false;
  std::size_t from = 0;  // first sample of the steady part (the last half when !steady)
};
SteadyState detect_steady(const std::vector<double>& t, const std::vector<double>& x1, const std::vector<double>& x2,
                          int batches, double alpha);

// ---- stop at the error asked for (transport.target_rel_error) ------------
// A run with a target relative error runs at least min_duration and at most
// max_duration, and looks at its error bars only at the times
// target_check_times(min, max): min, 1.25 min, 1.25^2 min, ... (< max).
// Few looks, spaced geometrically, so the stopping rule cannot pick a lucky
// moment of a fluctuating error estimate (a check at every sample would stop
// at the first dip of the batch-means error, and the estimate it stops on
// would be biased towards values with small scatter); with growth 1.25 a
// factor 5 between min and max gives 8 looks.
std::vector<double> target_check_times(double min_duration, double max_duration);

// The time-series scalars a target may name (summary.json keys): q_sat, n,
// u_bar, w2, u_1d.
const std::vector<std::string>& target_quantity_names();

// What a check sees: the steady state detected on [0, T] (detect_steady on
// q_sat and n, as finish() does), and for each target quantity the
// estimate over [t_ss, T] of summary.json (steady_estimate) and its
// relative error |err/value|. `met` holds when the steady state is
// detected, every quantity has a finite error at or below `target`, and the
// automatic window of every quantity's autocorrelation was found (else the
// part is shorter than ~10 tau_int and its error bar is not to be trusted:
// `window_not_found`).
struct Precision {
  bool steady = false;
  double t_steady = 0;
  double worst_rel_error = 0;  // the largest relative error of the quantities (inf: undetermined)
  std::string worst;           // the quantity with it
  bool window_not_found = false;  // some quantity's part is too short for its autocorrelation window
  bool met = false;
};
// The estimate of a time-series scalar x over its steady part, samples
// from .. end of x sampled at t: models::autocorrelation_mean (tau_int in
// the units of t), with the batch-means error of `batches` batches beside
// it; error NaN with fewer than 2 batches' worth (2 x batches) of samples.
Estimate steady_estimate(const std::vector<double>& t, const std::vector<double>& x, std::size_t from, int batches);
// Only the samples with t <= t_end count (the series as it was at an
// earlier look).
Precision steady_precision(const std::vector<double>& t, const std::vector<double>& q, const std::vector<double>& n,
                          const std::vector<std::pair<std::string, const std::vector<double>*>>& quantities,
                          int batches, double alpha, double target, double t_end = INFINITY);

// The stopping rule: a run stops at look k >= 1 (time t_k) when the target
// is met at t_k and was met at the look before, t_{k-1} (a confirmation: a
// single look stops on an error estimate that happens to be low, and the
// error bars of such runs cover the spread less often; measured in
// tests/coupling/test_diagnostics.cpp). Both are computed from the series,
// so a resumed run decides as the uninterrupted one.
bool target_reached(const std::vector<double>& t, const std::vector<double>& q, const std::vector<double>& n,
                    const std::vector<std::pair<std::string, const std::vector<double>*>>& quantities, int batches,
                    double alpha, double target, double t_look, double t_previous_look);

class TransportDiagnostics {
 public:
  TransportDiagnostics(const coupling::CoupledSolver& s, const TransportSpec& spec, double phi_b0);
  void sample(const coupling::CoupledSolver& s);
  TransportResults finish(const coupling::CoupledSolver& s) const;
  // steady_precision of the series so far for the named quantities
  // (target_quantity_names), with the spec's batches and steady_alpha.
  Precision precision(const std::vector<std::string>& quantities, double target, double t_end = INFINITY) const;
  // target_reached on the series so far (times since the flow started).
  bool target_reached(const std::vector<std::string>& quantities, double target, double t_look,
                      double t_previous_look) const;
  // Tables (timeseries.dat, transport_profile.dat, fluid_profile.dat,
  // exchange.dat) and the summary scalars.
  static void write(const std::filesystem::path& dir, const TransportResults& r, const coupling::CoupledSolver& s,
                    core::Summary& sum);
  // Checkpoint (transport_io.cpp): the time series, block sums and the
  // exchange ensemble so far; load() checks the blocks fit the scene's and
  // the ensemble fits the grains of `s` (restored first).
  void save(core::CheckpointWriter& w) const;
  void load(core::CheckpointReader& r, const coupling::CoupledSolver& s);

 private:
  struct Block {
    long samples = 0;
    long fluid_samples = 0;  // those in the fluid sums (all of them unless spec_.fluid_theta is set)
    std::vector<double> vol, flux, u2v, w2v;        // per layer
    std::vector<double> u, l, tau, visc, turb, taup;  // per column node
  };
  TransportSpec spec_;
  double phi_b0_, area_, t0_, block_len_;
  coupling::BinGrid grid_;
  std::vector<Block> blocks_;
  std::vector<double> t_, q_, n_, ub_, w2_, u1_;
  // exchange ensemble
  bool ens_set_ = false;
  double t_e_ = 0;
  std::vector<std::uint8_t> in_e_;
  std::vector<double> et_, ent_;
  std::size_t ens_size_ = 0;
};

}  // namespace sedrans::diagnostics
