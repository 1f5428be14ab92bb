#pragma once
// A [transport] scene with an [inflow] section: the direct measurement of
// L_sat (paper, section "Saturation length and time"). The transport run's
// bed and fluid, plus the components the section names: the zero-flux inflow
// (coupling::InflowStrip: a strip of still fluid and a sink upstream of it),
// the bed fed from below (coupling::BedFeeder, inflow.feed), one fluid column
// per inflow.fluid_segment, and the q(x) profile of the growth region
// (diagnostics::InflowSampler), averaged over transport.duration after
// inflow.spin_up. Writes inflow_profile.dat, bed_level.dat and the L_sat fit
// into summary.json (docs/output.md). A run of this kind writes no
// checkpoint: its strip, sink and feeder state is not part of the transport
// checkpoint.
#include <filesystem>

#include "core/output.hpp"
#include "coupling/inflow.hpp"
#include "diagnostics/inflow.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"
#include "scene/transport_case.hpp"

namespace sedrans::scene {

struct InflowCase {
  coupling::InflowSpec strip;
  bool feed = true;
  coupling::FeederSpec feeder;
  double fluid_segment = 10;  // [d]; 0: one horizontally averaged column
  double spin_up = 30;        // [sqrt(d/g)] before the averaging
  double bin = 2;             // [d] of q(x)
  int batches = 8;
  bool from_x50 = false;      // fit of L_sat from x_50 on (diagnostics::fit_lsat_profile)
  double level_segment = 5;   // [d] of bed_level.dat
};

// The scalars of an [inflow] run's summary.json (docs/output.md) besides
// the flow scalars (set_flow_summary) and the run's set-up: written by
// run_inflow, read back by validate_saturation.
struct InflowSummary {
  long long below_base = 0;   // grains_below_base: mobile grains more than 2 d below the base at the end
  long long kicked = 0;       // grains_kicked
  long long fixed = 0;        // inflow_fixed: grains of the strip and catch zone fixed at t = 0
  long long caught = 0;       // inflow_caught: grains taken out by the sink
  double caught_volume = 0;   // inflow_caught_volume [d^3]
  double feeder_max_lift = 0, feeder_mean_lift = 0;  // [d]
  long long fluid_segments = 0;
  long long bins = 0;         // inflow_bins: bins of q(x)
  diagnostics::LsatProfileFit fit;  // under the names of docs/output.md (inflow_x_max, l_sat_err, ...)
  diagnostics::ScourResult scour;   // scour, far_change
  diagnostics::BatchCorrelation batches;  // inflow_batch_length, q_far_tau_int, inflow_batches_correlated
  long long mobile_end = 0;         // grains_mobile_end: mobile grains at the end (grains - fixed - caught; -1: not recorded)
};
void write_inflow_summary(core::Summary& sum, const InflowSummary& in);
// The same back from a summary (as written, or as read from summary.json,
// where a NaN was written as null and its key is absent: NaN again). A
// missing count or flag is an InputError naming the key.
InflowSummary read_inflow_summary(const core::Summary& sum);

// Reads the [inflow] section and checks it against the transport case
// (lengths inside the box, transport keys this kind does not use); throws
// InputError naming the key. `c` gets its fluid segments (LayerSpec::segments).
InflowCase inflow_case(const Scene& s, TransportCase& c);

// The run: into `out`, summary scalars into `sum`.
void run_inflow(const TransportCase& c, const InflowCase& in, const std::filesystem::path& out, core::Summary& sum,
                const RunOptions& opt);

}  // namespace sedrans::scene
