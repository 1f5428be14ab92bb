#pragma once
// Stored (blessed) reference curves of a reduced transport run: the
// time-averaged profiles theta(z), phi(z), u(z) and the scalars q_sat,
// lambda, n, u-bar of a small, short water run (s = 2, Theta = 0.3, Re = 10,
// L = 30 d, 450 grains, 60 sqrt(d/g), grains.seed = 1), ~4 s of CPU.
//
// DEM trajectories are chaotic: a last-bit difference (another CPU takes
// another target_clones variant of the contact kernels, another libm) grows
// exponentially and gives, after the bed relaxation and the run, a different
// sample of the same statistics. A bitwise or tight tolerance would then fail
// on a correct build, so the comparison is statistical: the tolerance of each
// point is derived at bless time from the spread of the same case over
// `kSeeds` bed seeds (a different seed is a different sample, as a diverged
// trajectory is, and more so: its initial placement differs too):
//     tol_i = kSigma sqrt(2) s_i + atol,   kSigma = 4,
// s_i the seed-to-seed standard deviation, widened to the largest over the
// neighbours i-1..i+1 (a standard deviation from 8 samples is itself
// uncertain by ~25 %), sqrt(2) because a fresh sample is compared with one
// stored sample, and atol = 1e-3 of the curve's largest |value| for points
// where every seed agrees (deep in the bed, above the grains).
// Written by `make bless` (bless_reference_curves), compared by
// tests/regression (label regression). On the blessing machine the rerun is
// bitwise identical; the test prints its deviation in units of the tolerance.
#include <filesystem>
#include <string>
#include <vector>

namespace sedrans::validation {

inline constexpr int kTransportSeeds = 8;
inline constexpr double kTransportSigma = 4.0;

struct StatCurve {
  std::string name;  // file stem in data/blessed/ (".ci.dat" appended)
  std::string title, x_label, y_label;
  std::vector<double> x, y, tol;  // tol: empty for a fresh run
};

// The reduced run with grains.seed = seed, output in `dir`; curves without tol.
std::vector<StatCurve> run_transport_reference(unsigned seed, const std::filesystem::path& dir);

// Seed 1's curves with tolerances from kTransportSeeds seeds (runs in `work`).
std::vector<StatCurve> bless_transport_reference(const std::filesystem::path& work);

// File format: '#' header (title, provenance, tolerance rule), then x y tol rows.
std::string stat_curve_file(const StatCurve& c, const std::string& provenance);

}  // namespace sedrans::validation
