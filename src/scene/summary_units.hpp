#pragma once
// The unit of every number a run writes to summary.json, in the notation of
// the table headers (docs/output.md): the paper's units (d, sqrt(d/g),
// sqrt(g*d), rho_f*u_*^2, ...), "-" for pure numbers and counts, "s" for
// wall-clock times. run_scene attaches them to the summary (its "units"
// entry); a key not in the table gets none, which python/tests checks for
// every numeric key of real runs.
#include <string>

#include "core/output.hpp"

namespace sedrans::scene {

// The unit of summary key `key`, or nullptr where the table has none. A key
// "<k>_err" (an error bar) has the unit of <k>.
const char* summary_unit(const std::string& key);

// set_unit() for every key of `sum` with a known unit.
void attach_summary_units(core::Summary& sum);

}  // namespace sedrans::scene
