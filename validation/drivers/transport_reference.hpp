#pragma once
// Stored (blessed) reference curves of a reduced transport run: the
// time-averaged profiles theta(z), phi(z), u(z) and the scalars q_sat,
// lambda, n, u-bar, phi_b of a small water run (s = 2, Theta = 0.3, Re = 10,
// L = 30 d, 450 grains, 100 sqrt(d/g)), about 2 s of CPU each.
//
// DEM trajectories are chaotic: a last-bit difference (another CPU takes
// another target_clones variant, another libm) grows exponentially and
// gives another sample of the same statistics, and a bed seed gives another
// sample still. So the reference and the test are both ENSEMBLE MEANS over
// independent bed seeds, and the tolerance comes from the seed-to-seed
// standard deviation s_i of each point:
//     |mean_test - mean_blessed| <= kTransportSigma s_i sqrt(1/K + 1/N) + atol,
// N = kBlessSeeds seeds (1 ... N) for the reference, K = kTestSeeds other
// seeds (1001 ...) for the test, kTransportSigma = 4 (about 100 points are
// compared: a false alarm below 1 %), s_i of the profiles widened to the
// largest over the neighbours i-1..i+1 (a standard deviation from N samples
// is itself uncertain by ~1/sqrt(2N)), atol = 1e-3 of the curve's largest
// |value| where every seed agrees. With these sizes the q_sat tolerance is
// about 7 % of q_sat, so a 10 % change of the flux law is caught with at
// least 95 % probability (the test checks it from the stored spread, and
// that the blessed mean moved by 10 % fails).
// Written by `make bless` (bless_reference_curves), compared by
// tests/regression (label regression).
#include <filesystem>
#include <string>
#include <vector>

namespace sedrans::validation {

inline constexpr int kBlessSeeds = 96;
inline constexpr int kTestSeeds = 32;
inline constexpr unsigned kTestFirstSeed = 1001;
inline constexpr double kTransportSigma = 4.0;

struct StatCurve {
  std::string name;  // file stem in data/blessed/ (".ci.dat" appended)
  std::string title, x_label, y_label;
  std::vector<double> x, y, tol;  // y: one run, or an ensemble mean; tol: empty unless blessed
  std::vector<double> sd;         // seed-to-seed standard deviation (ensembles)
  int samples = 1;                // runs behind y
};

// The reduced run with grains.seed = seed, output in `dir`; curves without tol.
std::vector<StatCurve> run_transport_reference(unsigned seed, const std::filesystem::path& dir);

// Ensemble mean and seed-to-seed standard deviation over `count` seeds from
// `first_seed` (runs in `work`, `threads` at a time).
std::vector<StatCurve> ensemble_transport_reference(unsigned first_seed, int count, const std::filesystem::path& work,
                                                    int threads = 2);

// The reference: the ensemble of kBlessSeeds seeds, with each point's
// tolerance for a test ensemble of kTestSeeds seeds (see above).
std::vector<StatCurve> bless_transport_reference(const std::filesystem::path& work);

// File format: '#' header (title, provenance, tolerance rule), then x y tol sd rows.
std::string stat_curve_file(const StatCurve& c, const std::string& provenance);

}  // namespace sedrans::validation
