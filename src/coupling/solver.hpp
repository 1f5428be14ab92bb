#pragma once
// The coupled DEM-RANS solver (paper sections "Forces on particles" and
// "Hydrodynamics"): every DEM step adds drag (eq:drag, CdofR, slip with u(z)
// at the grain centre) and Archimedes (eq:arch) to each mobile grain through
// System::step(ext); every fluid_interval the binned, time-averaged feedback
// (feedback.hpp) is handed to the column (column.hpp), which is re-integrated
// from inside the bed; u(z) and dtau_f/dz are then tabulated on a uniform
// grid for the grains.
//
// Coupling schedule (Schedule), one choice for both s = 2 and s = 2000:
//  - feedback_mode = implicit_drag: the drag of the static grains responds
//    instantly to u and is stiff (loop gain ~ (depth/lambda_b)^2 ~ 10^2-10^3
//    in the explicit prescribed-stress fixed point); the linearised drag
//    A0 + A1 u puts it inside the column solve (a Newton-like step), so no
//    relaxation is needed (relaxation = 1) and the fixed point is still the
//    measured feedback (tau_f + tau_p = rho_f u_*^2 with the measured tau_p).
//  - fluid_interval = 0.1 sqrt(d/g): short against the grains' response,
//    the drag time t_drag = (4/3) s d/(C_d |w|) (>~ 1 sqrt(d/g) at s = 2,
//    ~10^2 at s = 2000) and the bed-load saturation time (a few sqrt(d/g),
//    section "Saturation length and time"), so the lag the grains see is
//    negligible, and the fluid solve stays a small share of a run
//    (make bench's coupled window prints it).
//    The air scene (transport_air.toml) solves every 0.2 sqrt(d/g): still
//    10^2-10^3 times shorter than its drag and saturation times, and it halves
//    the solve's share of a developed-saltation run against 0.1.
//  - averaging_time = 1 sqrt(d/g) (EMA of the block means): ~10^3 grain
//    samples per layer in the bed-load layer, enough to make u(z) smooth,
//    still short against the saturation and drag times, so the averaging
//    adds no slow mode of its own.
//  - sample_every = 10 DEM steps (t_c/2 at N = 20): samples 5 steps apart
//    saw the same grain configuration (a bed grain moves ~1e-3 d, a grain
//    at the fluid speed of the bed-load layer ~0.01 d between them), and the
//    sphere-slice binning of every grain costs a fair part of a step: 10
//    steps halve the sampling's share with the same information.
// What breaks when pushed (tests/coupling schedule suite, scene demos in the
// report): explicit feedback diverges within a few solves even with
// relaxation 0.05; update intervals of several sqrt(d/g) let the grains run
// ahead of a stale flow (u(z) jumps at every solve).
#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include "coupling/column.hpp"
#include "coupling/feedback.hpp"
#include "coupling/flow.hpp"
#include "coupling/fluctuations.hpp"
#include "coupling/fluid_force.hpp"
#include "dem/system.hpp"

namespace sedrans::core {
class CheckpointWriter;
class CheckpointReader;
}  // namespace sedrans::core

namespace sedrans::coupling {

struct Schedule {
  double fluid_interval = 0.1;   // [sqrt(d/g)] between column solves
  double averaging_time = 1.0;   // [sqrt(d/g)] EMA time of the feedback
  int sample_every = 10;         // DEM steps between feedback samples
  double relaxation = 1.0;       // u <- u + relaxation (u_solved - u)
  FeedbackMode mode = FeedbackMode::implicit_drag;
  int initial_iterations = 12;   // static-bed fixed point before t = 0
  void validate() const;
};

struct LayerSpec {
  double dz = 0.1;          // feedback layer thickness [d]
  double height = 60.0;     // layers reach z_surface + height [d]
  double table_dz = 0.01;   // step of the u(z) table the grains read [d]
  // Columns along x (1: the paper's horizontally averaged column). With
  // segments = M > 1 the box is cut into M equal segments of length L/M, each
  // with its own feedback bins and column (local equilibrium: the fluid of a
  // segment balances the far-field stress rho_f u_*^2 with the grains of that
  // segment alone; no streamwise momentum transport). A grain belongs to the
  // segment its centre is in: it sees that column's u(z) and dtau/dz, and
  // its drag and volume go to that segment's bins. (Linear weights in x to
  // the two nearest segment centres were tried first: a grain's drag then
  // depends on its neighbour's fluid but is linearised in its own, and a bed
  // with a 3-layer hole in one of four segments drove the fluid deep in the
  // next segments backwards, u = -0.15 sqrt(g d) 5 d under the surface, and
  // changed the fluid of the segment opposite: tests/coupling/test_segments.)
  // For boxes that are not homogeneous in x: the L_sat measurement
  // downstream of a zero-flux inflow (validate_saturation), where a single
  // column averages the unsaturated entry with the saturated far field and
  // so drives the whole box with a faster fluid than a periodic box at the
  // same Theta. Set by the caller (not a scene key); segmented solvers have
  // no checkpoint and no transport profiles (both refuse with an InputError).
  int segments = 1;
  // With one column, the fixed grains between the bottom and the top of the
  // layers enter the feedback (their volume and their drag at rest; no force
  // acts on them), as they do with segments: the frozen grains of a rigid
  // bed (grains.bed = "rigid") are the bed the fluid flows over and into.
  // Off: the fixed base stays out, as it always did.
  bool fixed_in_feedback = false;
};

struct SolverStats {
  long fluid_solves = 0;
  long shoot_solves = 0;
  double fluid_wall_s = 0;
  double dem_wall_s = 0;    // includes force_wall_s
  double force_wall_s = 0;  // drag + Archimedes on the grains (add_fluid_forces)
  // the part of force_wall_s that binning the feedback samples into the
  // layers takes: on one thread at every thread count (a threaded pass bins
  // its ranges' samples in grain order after them)
  double binning_wall_s = 0;
  long grains_above_layers = 0;  // samples of grains above the top layer (drag still applied)
};

class CoupledSolver {
 public:
  // sys: a prepared bed (grains at rest). z_surface: bed surface (phi = phi_b/2).
  CoupledSolver(dem::System& sys, const FlowParams& flow, const ColumnSpec& column, const LayerSpec& layers,
                const Schedule& schedule, double z_surface);

  // Static-bed fluid before t = 0 (grains held still).
  void initialise();
  // Launch the surface grains (centre above z_surface - 1/2 d) with velocity
  // (speed, speed/2): starts saltation where the flow alone cannot lift grains
  // from a bed at rest (static threshold above the dynamic one). Returns the
  // number of grains launched.
  std::size_t kick_surface(double speed);
  // Advance by `duration`; `observe(*this)` is called every `observe_every` DEM steps.
  void run(double duration, long observe_every, const std::function<void(const CoupledSolver&)>& observe);
  // The same loop over steps s = done + 1 .. total of a run of `total` steps
  // (run() is run_steps(0, lround(duration/dt), ...)); after every step,
  // `after(s)` is called last and a false return stops the run there. A run
  // stopped after step s and continued with done = s from a restored state
  // does what the uninterrupted run does (checkpoints, scene/runner.cpp).
  // Returns the last step done.
  long run_steps(long done, long total, long observe_every,
                 const std::function<void(const CoupledSolver&)>& observe, const std::function<bool(long)>& after);

  dem::System& system() { return sys_; }
  const dem::System& system() const { return sys_; }
  const FlowParams& flow() const { return flow_; }
  // The column of segment k (LayerSpec::segments; the only one, k = 0, by default).
  const FeedbackBins& feedback(std::size_t k = 0) const { return seg_.at(k).fb; }
  const ColumnFeedback& averaged_feedback(std::size_t k = 0) const { return seg_.at(k).cf; }
  const ColumnSolution& fluid(std::size_t k = 0) const { return seg_.at(k).sol; }
  std::size_t segments() const { return seg_.size(); }
  double segment_length() const { return seg_len_; }
  const CoupledColumn& column() const { return col_; }
  const Schedule& schedule() const { return sched_; }
  const SolverStats& stats() const { return stats_; }
  double z_surface() const { return z_surface_; }
  double area() const { return sys_.domain().length_x * sys_.domain().width_y; }  // L W [d^2]
  // Fluid seen by a grain at height z, DEM units (u in sqrt(g d)): the
  // column's, or with segments the mean over the segments.
  double fluid_u(double z) const;
  double fluid_dtau_col_dz(double z) const;
  // Fluid seen by a grain at (x, z): the column of the segment x is in.
  double fluid_u_at(double x, double z) const;

  // The external force of System::step (adds drag + Archimedes). With
  // System::threads() > 1 the grains are cut into ranges shared by the
  // threads; each grain's force is computed as with one thread and the
  // feedback samples are added to the bins in grain order, so the forces
  // and the bins are the same to the last bit at every thread count.
  void add_fluid_forces(const dem::Particles& p, dem::ForceView v, bool sample);
  // One column solve from the averaged feedback (public for the schedule tests).
  void update_fluid();
  // One fixed-point pass with the grains held still: measure the feedback at
  // the current fluid, solve the column(s) with `mode` (and the schedule's
  // relaxation). Returns the start velocity u_s of each segment. Used by
  // initialise() and by the schedule tests.
  std::vector<double> static_pass(FeedbackMode mode);
  Schedule& mutable_schedule() { return sched_; }

  // Step change of the Shields number of a running solver (saturation
  // transient, validate_saturation): the far-field stress rho_f u_*^2 is set
  // to the new Theta at once. The column units (u_*, nu/u_*) change, so the
  // feedback bins, the column mesh and the fluid forces are rebuilt, the
  // averaged feedback restarts, and the fluid is re-solved (initialise()'s
  // fixed point) with the grains as they are now: the RANS column is
  // quasi-steady, so the fluid follows the new stress instantly and the
  // grains then relax. The feedback EMA rebuilds over averaging_time.
  void set_theta(double theta);

  // A band of still fluid, x in [x0, x0 + width) (periodic in x): the grains
  // there feel the fluid at rest (u = 0 and no stress-gradient force, so
  // their drag only opposes their own motion; Archimedes' buoyancy stays)
  // and are left out of the feedback (segmented: they are sampled with their
  // drag at their segments' fluid, so the strip's columns have a bed). The zero-flux inflow of the L_sat
  // measurement (inflow.hpp) puts its strip in such a band, so that the
  // flow does not erode the strip's own bed. width = 0 (the default): none.
  // Not in the checkpoint: the caller that set it sets it again.
  void set_still_band(double x0, double width);
  bool in_still_band(double x) const;

  // Fluid velocity fluctuations seen by the grains (fluctuations.hpp,
  // models/turbulent_fluctuations.hpp); spec.enabled = false (the default):
  // none, and the solver is what it was without this call. Call before the
  // run (and, on a restore, before load()). The fluctuation is added to the
  // fluid velocity of the drag of every mobile grain during run_steps (not
  // in the static fixed point of initialise(), whose grains are held), from
  // the column's local l and du/dz at the grain centre; the drag sampled
  // into the feedback is the drag the grain felt (momentum is exchanged
  // as it is applied). A grain below the column start or in the still band
  // sees no fluctuation.
  void set_fluctuations(const FluctuationSpec& spec);
  // Friction of the lateral walls of a quasi-2D box on the mobile grains
  // (models::GrainWallFriction: Janssen's lateral load from the averaged phi,
  // Coulomb friction against the grain's velocity; not a fluid force: not in
  // the feedback). Off (mu = 0) by default; InputError in a 3D box.
  void set_grain_wall_friction(const models::GrainWallFriction& w);
  const GrainFluctuations* fluctuations() const { return fl_.enabled ? &fl_.state : nullptr; }
  // Local u_tau = l |du/dz| [sqrt(g d)] and du/dz [1/sqrt(d/g)] at height z
  // (segment 0), the inputs of the fluctuation law (0 below the column start).
  void fluctuation_scales(double z, double& u_tau, double& dudz) const;

  // Checkpoint (solver_io.cpp): feedback bins, averaged feedback, the column
  // solution (the next solve's start guess), the u(z) tables and the
  // counters. The column mesh and flow are rebuilt from the scene; load()
  // checks that they match the checkpoint's (theta, mesh size, grid).
  // A segmented solver refuses both (InputError).
  void save(core::CheckpointWriter& w) const;
  void load(core::CheckpointReader& r);

 private:
  // One column of the fluid: its feedback bins, their time average, its
  // solution and the uniform u(z) table the grains read: u [sqrt(g d)],
  // dtau_col/dz [rho_f u_*^2/d]. All segments share the column mesh, so
  // their tables start at the same z and have the same length.
  struct Segment {
    FeedbackBins fb;
    ColumnFeedback cf;
    ColumnSolution sol;
    std::vector<double> t_u, t_g;
    // with fluctuations: l |du/dz| [sqrt(g d)] and du/dz [1/sqrt(d/g)] on the
    // same uniform grid, from the solution (not relaxed, so load() rebuilds them)
    std::vector<double> t_ut, t_s;
    // with hindrance (FlowParams::hindrance_exponent): (1 - phi)^(-n) on the
    // same grid from the averaged phi of cf (rebuilt by load() from cf)
    std::vector<double> t_h;
    // with grain-wall friction (set_grain_wall_friction): the walls' normal
    // load per grain [m g] on the same grid (models::grain_wall_load)
    std::vector<double> t_n;
  };
  void tabulate(Segment& sg);
  // t_h and t_n from the averaged phi of cf (either may be off: empty)
  void tabulate_hindrance_and_wall_load(Segment& sg) const;
  // A grain-fraction table of a segment (t_h, t_n) at z: its value, its first
  // value below the start (the bed goes on), `above` above the table (no
  // grains: hindrance factor 1, wall load 0) or when the table is off (empty)
  double segment_table(const std::vector<double>& t, double z, double above) const;
  void tabulate_fluctuation_scales(Segment& sg) const;
  void segment_scales(const Segment& sg, double z, double& u_tau, double& dudz) const;
  void reset_segments(const BinGrid& g);
  // Where z falls in the uniform table: -1 below its start (or no table:
  // fluid at rest), 0 inside (interpolate between k and k + 1 with weight w),
  // +1 above its last interval. The one lookup of fluid_u, fluid_dtau_col_dz
  // and the per-grain loop of add_fluid_forces.
  int table_locate(double z, std::size_t& k, double& w) const {
    const double t = (z - t_z0_) / t_dz_;
    if (t <= 0.0 || seg_.front().t_u.empty()) return -1;
    k = static_cast<std::size_t>(t);
    if (k + 1 >= seg_.front().t_u.size()) return 1;
    w = t - static_cast<double>(k);
    return 0;
  }
  // The segment x is in (periodic): [k L/M, (k + 1) L/M).
  std::size_t segment_of(double x) const;
  double segment_u(const Segment& sg, double z) const;
  double segment_dtau(const Segment& sg, double z) const;
  // u and dtau/dz of one segment at z with one table lookup (left as they
  // are below the column start)
  void segment_at(const Segment& sg, double z, double& u, double& gr) const;
  template <class F>
  double mean_over_segments(F&& f) const;

  dem::System& sys_;
  FlowParams flow_;
  ColumnSpec col_spec_;
  Schedule sched_;
  FluidForceLaw law_;
  double z_surface_;
  CoupledColumn col_;
  std::vector<Segment> seg_;
  double seg_len_ = 0;  // L / segments [d]
  bool fixed_in_feedback_ = false;  // LayerSpec::fixed_in_feedback
  double t_z0_ = 0, t_dz_ = 0.01;  // start and step of the u(z) tables
  SolverStats stats_;
  models::GrainWallFriction gwall_{};
  double band_x0_ = 0, band_w_ = 0;  // still-fluid band (width 0: none)
  bool sample_ = false;
  struct Fluct {
    bool enabled = false;
    bool active = false;  // inside run_steps
    GrainFluctuations state;
  } fl_;
  // The per-grain fluid forces of add_fluid_forces over grains [i0, i1):
  // drag, Archimedes and the walls' friction added into v, and on a sample
  // step each grain's feedback sample, added into the bins (rec null: the
  // one-thread pass) or recorded into *rec in grain order (a range of a
  // threaded pass, binned afterwards in grain order). ForcePass
  // (solver.cpp): what the pass computes once for all its ranges.
  struct ForcePass;
  struct ForceScratch {
    FluidForceBatch b;   // the grains of a batch
    FluidForceBatch bs;  // the still-band grains of a segmented sample, at their segments' fluid
    int band[FluidForceBatch::size] = {};  // their places in b
  };
  struct GrainSample {  // FeedbackBins::add's inputs and the grain's segment
    double z, d, dx, dfdu;
    std::uint32_t seg;
  };
  void force_range(const dem::Particles& p, dem::ForceView v, std::size_t i0, std::size_t i1, const ForcePass& c,
                   ForceScratch& s, std::vector<GrainSample>* rec);
  // The recorded samples of a threaded pass into the bins, in grain order.
  void bin_samples(std::size_t ranges, double top);
  std::vector<ForceScratch> scratch_;  // one per thread of the force pass
  std::vector<std::vector<GrainSample>> range_samples_;  // one per grain range of a threaded pass
};

}  // namespace sedrans::coupling
