#include "core/compare.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/table.hpp"

namespace sedrans::core {

CurveComparison compare_curves(const std::vector<double>& x, const std::vector<double>& a,
                               const std::vector<double>& b, double rtol, double atol) {
  if (a.size() != b.size() || x.size() != a.size())
    throw NumericalError("compare_curves: sizes differ (" + std::to_string(a.size()) + " computed vs " +
                         std::to_string(b.size()) + " reference points)");
  CurveComparison c;
  c.n = a.size();
  double worst_excess = -1e300, sum2 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double diff = std::fabs(a[i] - b[i]);
    const double allowed = rtol * std::fabs(b[i]) + atol;
    const double scale = std::max(std::fabs(b[i]), rtol > 0 ? atol / rtol : atol);
    const double rel = scale > 0 ? diff / scale : diff;
    if (!std::isfinite(a[i]) || !(diff <= allowed)) c.pass = false;
    c.max_rel = std::max(c.max_rel, std::isfinite(rel) ? rel : 1e300);
    sum2 += rel * rel;
    const double excess = allowed > 0 ? diff / allowed : diff;
    if (!(excess <= worst_excess)) {
      worst_excess = std::isfinite(excess) ? excess : 1e300;
      c.worst = i;
    }
  }
  c.rms_rel = c.n ? std::sqrt(sum2 / static_cast<double>(c.n)) : 0.0;
  if (c.n) {
    c.worst_x = x[c.worst];
    c.worst_a = a[c.worst];
    c.worst_b = b[c.worst];
  }
  return c;
}

std::string CurveComparison::describe(const std::string& what) const {
  std::ostringstream os;
  os << what << ": " << (pass ? "PASS" : "FAIL") << " over " << n << " points, max rel err "
     << format_double(max_rel) << ", rms rel err " << format_double(rms_rel) << "; worst point #" << worst
     << " at x = " << format_double(worst_x) << ": computed " << format_double(worst_a) << " vs reference "
     << format_double(worst_b);
  return os.str();
}

double interp_linear(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (xs.empty()) throw NumericalError("interp_linear: empty table");
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t j = static_cast<std::size_t>(it - xs.begin());
  const double t = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
  return ys[j - 1] + t * (ys[j] - ys[j - 1]);
}

std::vector<std::vector<double>> read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot read table '" + path + "'");
  std::vector<std::vector<double>> rows;
  try {
    scan_table(in, path, "#%", [](std::size_t, const std::string&) {},
               [&](std::size_t, std::vector<double>& row) { rows.push_back(row); });
  } catch (const InputError& e) {
    throw IoError(e.what());  // (a run's own output that does not read back: not the user's input)
  }
  return rows;
}

}  // namespace sedrans::core
