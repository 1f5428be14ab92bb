#pragma once
// The stored (blessed) reference curves of the quick tier: each is computed
// by exactly this code, both by `make bless` (which writes data/blessed/) and
// by the regression tests (which compare a fresh computation with the file).
#include <string>
#include <vector>

namespace sedrans::validation {

struct ReferenceCurve {
  std::string name;      // file stem in data/blessed/
  std::string title;     // header line
  std::string x_label, y_label;  // column headers name[unit] (core::Table)
  std::vector<double> x, y;
  double rtol = 0, atol = 0;  // regression tolerance: |a-b| <= rtol |b| + atol
  std::string tolerance_reason;
};

// All curves. `fast` = the reduced set CI runs (a subset of points).
std::vector<ReferenceCurve> compute_reference_curves(bool fast);

// File format: '#' header (title, columns, tolerance, provenance), then x y rows.
std::string reference_curve_file(const ReferenceCurve& c, const std::string& provenance);

}  // namespace sedrans::validation
