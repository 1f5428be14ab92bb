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

// Reads the [inflow] section and checks it against the transport case
// (lengths inside the box, transport keys this kind does not use); throws
// InputError naming the key. `c` gets its fluid segments (LayerSpec::segments).
InflowCase inflow_case(const Scene& s, TransportCase& c);

// The run: into `out`, summary scalars into `sum`.
void run_inflow(const TransportCase& c, const InflowCase& in, const std::filesystem::path& out, core::Summary& sum,
                const RunOptions& opt);

}  // namespace sedrans::scene
