#pragma once
// A [transport] scene converted once into the coupled solver's case
// (flow, column, layers, schedule, bed, diagnostics), and the start of a run
// from it: the bed prepared and relaxed, the phi(z) of the bed at rest.
// Shared by the scene runner (runner.cpp) and the validation drivers that
// need a transport run with extra control (step of Theta, inflow strip).
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/output.hpp"
#include "coupling/solver.hpp"
#include "dem/bed.hpp"
#include "diagnostics/transport.hpp"
#include "scene/schema.hpp"

namespace sedrans::scene {

// transport.theta_step: a square wave of the Shields number, the step
// experiment of a flume or a wind tunnel (the T_sat measurement of
// validate_saturation). Theta is transport.theta up to `start`, then
// theta_step, and switches between the two every `interval` (-1: never
// back, a single step). The switches are counted in DEM steps and fall on
// diagnostic samples (every `sample_steps` DEM steps), so that every
// plateau is sampled at the same whole sample intervals after its switch
// and a resumed run switches where the uninterrupted one does.
struct ThetaSquareWave {
  double base = 0, other = 0;        // transport.theta, transport.theta_step (0: off)
  double start = 0, interval = -1;   // [sqrt(d/g)]
  bool on() const { return other > 0.0; }
  // DEM steps to the first switch and between switches (0: no switch back),
  // with steps of dt and samples every sample_steps steps
  long first_step(double dt, long sample_steps) const;
  long interval_steps(double dt, long sample_steps) const;
  // Theta of the steps after the first `done` DEM steps (base when off)
  double after(long done, double dt, long sample_steps) const;
  // Theta changes after DEM step `done`
  bool switches_after(long done, double dt, long sample_steps) const;
};

struct TransportCase {
  coupling::FlowParams flow;
  coupling::ColumnSpec column;
  coupling::LayerSpec layers;
  coupling::Schedule schedule;
  dem::BedSpec bed;
  diagnostics::TransportSpec diag;
  coupling::FluctuationSpec fluctuations;  // [fluctuations]; disabled when the section is absent
  models::GrainWallFriction grain_walls;    // channel.grain_wall_mu (0: off)
  double duration = 100;  // the run's length; with a target error its maximum (max_duration)
  // transport.target_rel_error (0: a fixed duration), its quantities and the
  // shortest run (diagnostics::target_check_times).
  double target_rel_error = 0;
  std::vector<std::string> target_quantities;
  double min_duration = 0;
  // transport.start_from (empty: a bed at rest) and transport.end_checkpoint
  std::string start_from;
  bool end_checkpoint = false;
  ThetaSquareWave theta_wave;  // transport.theta_step (off by default)
  int threads = 1;
  double kick = 0;
  // DEM steps between spatial reorderings of the grains (history kept,
  // System::set_sort_interval): the transport layer wraps the box many times
  // per run and its grains would otherwise scatter in memory. Cost ~1 ms per
  // reorder at 15000 grains; changes no physics (tests/dem checks it).
  long sort_interval = 1000;
};

// Reads sections transport, coupling, grains, contact; throws InputError
// (naming the key) for combinations the schema cannot check alone.
TransportCase transport_case(const Scene& s);
// The [contact] section's model: contact.law, and k and gamma or the targets
// restitution and contact_time (linear), or hertz_modulus, poisson and
// restitution (hertz_mindlin); load_scene has refused mixed forms.
dem::ContactModel contact_model(const Scene& s);

// The memory a transport run needs, estimated from the case before anything
// is allocated (issue 30: a scene beyond the machine is refused with exit 2
// and the keys to change, not ended by std::bad_alloc after writing).
// Per grain and per column node: the engine's arrays (particles, both
// neighbour-list levels and their build scratch, per-thread buffers, the
// coupling's per-grain arrays) and the copies a checkpoint makes. Measured
// (peak RSS of the water scene, 20 grains per d of length, against
// grains.count): 1.65 kB per grain in quasi-2D (2000 -> 10000 grains), 1.8 kB
// in 3D (width 5 d, 1000 -> 5000); estimated 2.5 kB and 4 kB. Per column
// node: the solver's and feedback arrays and six per diagnostics block; per
// sample: the six time series, their copy in the results and the table's
// rows. The checkpoint bound: 3 kB / 6 kB per grain (measured 0.32 kB in
// quasi-2D) plus the column, series and layers.
struct MemoryEstimate {
  double grains = 0, column = 0, series = 0, fixed = 0;
  double nodes = 0;       // column mesh nodes (counted up to node_cap)
  bool nodes_capped = false;  // the count stopped at node_cap: at least `nodes`
  double samples = 0;     // diagnostic samples of the run
  double total() const { return grains + column + series + fixed; }
  // The largest checkpoint this case can write (CheckpointExpect::max_bytes).
  std::uint64_t checkpoint_max = 0;
};
MemoryEstimate transport_memory(const TransportCase& c, double node_cap = 1e12);
// Throws InputError when transport_memory exceeds the available memory
// (core::available_memory_bytes; nothing known: no check).
void check_transport_memory(const TransportCase& c);

// A prepared bed, ready for a CoupledSolver: the system (grains at rest),
// its measured phi(z) (z_surface, phi_b) and the bed report.
struct PreparedBed {
  dem::System sys;
  dem::PhiProfile phi0;
  dem::BedReport report;
  double wall_s = 0;
};
// With an open channel (flow.slope > 0) the bed is relaxed under vertical
// gravity and the returned system has gravity channel_gravity(slope).
PreparedBed prepare_transport_bed(const TransportCase& c);
// DEM steps between diagnostic samples (transport.sample_interval, at least 1).
inline long sample_steps(const TransportCase& c, const dem::System& sys) {
  return std::max(1L, std::lround(c.diag.sample_interval / sys.dt()));
}
// The flow scalars of a transport run's summary.json, the same for every
// transport scene ([inflow] included): s, theta (transport.theta), Re,
// Re_star, u_star, nu, grains (the mobile ones), length.
void set_flow_summary(core::Summary& sum, const TransportCase& c, const dem::System& sys);

// (sin alpha, 0, -cos alpha) [g]: gravity in the frame of a bed inclined by alpha.
inline dem::Vec3 channel_gravity(double slope) { return {std::sin(slope), 0.0, -std::cos(slope)}; }

}  // namespace sedrans::scene
