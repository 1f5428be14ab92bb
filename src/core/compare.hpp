#pragma once
// Comparison of a computed curve with a reference curve (blessed or external):
// |a - b| <= rtol |b| + atol at every point (MercuryDPM-style relative
// tolerance plus zero threshold), with max/RMS relative error and the worst
// point named.
#include <string>
#include <vector>

namespace sedrans::core {

struct CurveComparison {
  std::size_t n = 0;
  double max_rel = 0, rms_rel = 0;  // relative error |a-b|/max(|b|, atol/rtol)
  std::size_t worst = 0;            // index of the worst point (largest excess over tolerance)
  double worst_x = 0, worst_a = 0, worst_b = 0;
  bool pass = true;
  std::string describe(const std::string& what) const;
};

// x: abscissa (for naming the worst point); a: computed; b: reference.
CurveComparison compare_curves(const std::vector<double>& x, const std::vector<double>& a,
                               const std::vector<double>& b, double rtol, double atol);

// Linear interpolation of (xs, ys) at x; xs increasing. Clamped at the ends.
double interp_linear(const std::vector<double>& xs, const std::vector<double>& ys, double x);

// Read a whitespace table by position (core::scan_table); lines starting
// with '#' or '%' are comments. Columns by name: core::read_named_table.
std::vector<std::vector<double>> read_table(const std::string& path);

}  // namespace sedrans::core
