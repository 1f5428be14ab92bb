#pragma once
// The DEM system: particles + domain + contact model + integrator.
//
// Equations of motion: paper eq:motion (gravity + contacts + external
// per-grain forces, torques from the tangential contact forces).
// Integrator: velocity Verlet (kick-drift-kick, symplectic for the
// conservative part), dt = t_c/N. Contact damping and the tangential spring
// are evaluated with the half-step velocities (as LAMMPS and LIGGGHTS do).
// Default N = 50, from the accuracy study printed by sedrans_bench and
// checked in tests/dem (head-on pair, paper k and gamma): relative error of e
// 8.5e-3 / 2.3e-3 / 5.7e-4 / 1.6e-4 and of t_c 1.2e-2 / 4.8e-3 / 1.6e-3 /
// 3.8e-4 at N = 10 / 20 / 50 / 200; the error of e grows like eta dt, so
// strongly damped contacts (e < 0.6) need N ~ 200 for 0.5 %.
//
// Usage:
//   Domain dom;  dom.layout = Layout::quasi_2d;  dom.length_x = 100;   // or periodic_3d + width_y
//   dom.floor_z = 0.0;                           // optional flat frictional floor
//   System sys(dom, ContactModel::paper());      // dt = t_c/50 by default
//   sys.add({x, y, z}, diameter, vel, omega, /*fixed=*/false);
//   sys.run(1000);                               // or sys.step(ext) with a force hook
//   const Particles& p = sys.particles();        // p.pos[i], p.mot[i], p.load[i]
// Beds: see bed.hpp (prepare_bed, measure_phi_profile).
//
// External forces (fluid drag, Archimedes, ...) enter through ONE narrow
// interface: step(ext) calls ext(const Particles&, double t, ForceView) after
// the contact forces of every force evaluation; ext adds into the view. The
// contact code does not know about it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "dem/contact/contact_model.hpp"
#include "dem/engine/options.hpp"
#include "dem/engine/work_units.hpp"
#include "dem/domain.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"

namespace sedrans::core {
class CheckpointWriter;
class CheckpointReader;
}  // namespace sedrans::core

namespace sedrans::dem {

namespace detail {
struct Moved;  // (kick_drift.hpp)
}

// What an external-force callable may touch: add into load[i].fx.. (force
// [m g]) and load[i].mx.. (torque / radius of grain i [m g]) for i < n.
struct ForceView {
  Load* load;
  std::size_t n;
};

struct NoExternalForce {
  void operator()(const Particles&, double, ForceView) const {}
};

// Default number of steps per (pair) contact time, from the accuracy study.
inline constexpr int default_steps_per_contact = 50;
// Adaptive neighbour skins (neighbor_list.hpp): a fast grain's skin covers
// this many steps of its motion at the list build (rebuilds caused by
// saltating grains every tens of steps instead of every few). 50 rather than
// 25: about half the list builds in the coupled water runs, fewer in air,
// and a cheaper coupled run in both regimes. Without spatial
// sorting trajectories do not depend on it (only touching pairs act; test
// adaptive_skins_leave_trajectories_unchanged); with sorting
// (set_sort_interval) the reorder waits for a rebuild, so the grain order,
// hence the round-off of the force sums, follows the rebuild times, and runs
// agree statistically, not bit for bit.
inline constexpr int fast_skin_steps = 50;
// Inner neighbour list (neighbor_list.hpp): a fast grain's inner skin q_i
// covers this many steps of its motion at the inner build.
inline constexpr int inner_skin_steps = 10;
// The inner list is switched off when two of its builds come less than
// inner_min_steps steps apart, and tried again inner_retry_builds outer
// builds later. In developed transport the inner builds would come every
// few steps and cost more than the shorter walk saves; on a settled bed they
// come every few hundred steps and the contact pass is faster with it.
inline constexpr long inner_min_steps = 20;
inline constexpr int inner_retry_builds = 8;

// Spatial order (sort_spatially, reorder_keep_history): 3D boxes at least
// this many cells wide in y order their (x, y) columns along a Morton curve,
// narrower ones by (x-column, z-slab, y) cells (system.cpp).
inline constexpr double morton_min_columns = 32;

struct ForcePassProbe;  // (sedrans_bench --force-pass: times compute_forces alone)

class System {
 public:
  // dt <= 0 selects t_c(pair of mean grains)/default_steps_per_contact.
  System(Domain domain, ContactModel contact, double dt = 0.0, double skin = 0.2);

  // The grains at the current time (velocities at the full step: a pending
  // second half-kick is applied first, see step()).
  const Particles& particles() const { finish_kick(); return p_; }
  // Mutable access invalidates the forces and neighbour list (rebuilt, with
  // history carried over, before the next step).
  Particles& mutable_particles() { finish_kick(); ready_ = false; return p_; }
  std::size_t add(Vec3 pos, double diameter, Vec3 vel = {}, Vec3 omega = {}, bool fixed = false) {
    finish_kick();
    ready_ = false;
    const std::size_t i = p_.add(pos, diameter, vel, omega, fixed);
    floor_hist_.resize(2 * p_.size(), 0.0);
    return i;
  }

  const Domain& domain() const { return dom_; }
  // Tilt gravity between steps (an inclined channel: the bed is prepared
  // under vertical gravity, then the slope is switched on with the flow).
  void set_gravity(Vec3 g) { finish_kick(); ready_ = false; dom_.gravity = g; }
  const ContactModel& contact() const { return model_; }
  // Change the contact law between steps (e.g. extra damping while a bed relaxes).
  void set_contact(const ContactModel& m) { m.validate(); model_ = m; }
  double dt() const { return dt_; }
  double time() const { return time_; }
  long step_count() const { return step_; }
  void set_threads(int n) { threads_ = n < 1 ? 1 : n; }
  int threads() const { return threads_; }
  const NeighborList& neighbor_list() const { return nl_; }

  // One velocity-Verlet step. The second half-kick (v += dt/2 f/m with the
  // forces just computed) is left pending and done in the next step's first
  // pass over the grains, before that step's own half-kick with the same
  // forces: one pass over the velocities and forces per step less (the same
  // operations in the same order, so trajectories are bit-identical). Any
  // access to the grains between steps (particles(), diagnostics, save())
  // completes it first.
  template <class Ext>
  void step(Ext&& ext) {
    if (!ready_) {
      prepare();
      ext(static_cast<const Particles&>(p_), time_, view());
      ready_ = true;
    }
    kick_drift();
    time_ += dt_;
    ++step_;
    compute_forces(true);
    ext(static_cast<const Particles&>(p_), time_, view());
    kick_pending_ = true;
  }
  void step() { step(NoExternalForce{}); }
  // `steps` steps. Without external forces, outside a reordering run
  // (set_sort_interval), each step's force pass is fused with the next
  // step's kick-drift (run_fused, system.cpp): the same operations on each
  // grain in the same order, so the same trajectories to the last bit as
  // step() after step() (test fused_run_matches_single_steps).
  template <class Ext>
  void run(long steps, Ext&& ext) {
    if constexpr (std::is_same_v<std::decay_t<Ext>, NoExternalForce>) {
      if (engine_.fused && !outer_each_step()) {
        run_fused(steps);
        return;
      }
    }
    for (long s = 0; s < steps; ++s) step(ext);
  }
  void run(long steps) { run(steps, NoExternalForce{}); }
  // How the passes run (engine/options.hpp): the contact pass and kick-drift
  // forms, row prefetch, fused steps, the inner bound. Every choice gives
  // the same trajectories to the last bit; the default is the fastest the
  // CPU has. Between steps only.
  void set_engine(const EngineOptions& o) { engine_ = o; forms_ = engine_forms(o); }
  const EngineOptions& engine() const { return engine_; }
  // The forms that run on this CPU for engine() (describe(forms) in words).
  const EngineForms& engine_forms_in_use() const { return forms_; }

  // Wrap positions, rebuild the list (history kept), compute forces at the
  // current state without advancing the history.
  void prepare();
  // Reorder grains along the cell grid for memory locality (tags follow).
  // Drops the contact history (for a configuration read from file).
  void sort_spatially();
  // Keep the memory order spatial during a run: at the first neighbour-list
  // rebuild after every `steps` steps (0 = never, the default), the grains
  // are reordered along the cell grid WITH their contact history (pair and
  // floor springs carried to the new indices). Grains that travel (the
  // transport layer wraps the periodic box many times per run) otherwise end
  // up far in memory from their neighbours, and at 15000 grains every
  // neighbour becomes a cache miss. Indices change; tags follow the grains.
  void set_sort_interval(long steps) { sort_interval_ = steps < 0 ? 0 : steps; }
  // Adaptive neighbour skins (neighbor_list.hpp): a grain's skin covers
  // `time` of its motion at the build (default fast_skin_steps dt; 0 = the
  // uniform skin/2 for every grain). Takes effect at the next list build.
  void set_fast_skin_time(double time) { nl_.fast_time = time < 0 ? 0 : time; }
  // Inner list skin of two slow grains [d] (neighbor_list.hpp; default 0.01,
  // 0 = no inner level). Takes effect at the next list build. The
  // trajectories do not depend on it.
  void set_inner_skin(double skin) { nl_.inner_skin = skin < 0 ? 0 : skin; }
  // Inner builds closer than `steps` switch the inner list off for a while
  // (default inner_min_steps; 0 = never off).
  void set_inner_min_steps(long steps) { inner_min_steps_ = steps < 0 ? 0 : steps; }
  long sort_interval() const { return sort_interval_; }
  long sorts() const { return sorts_; }
  // Fused steps (run()) whose kick-drift left the inner displacements of
  // its vector groups unchecked (run_fused), and those of them where the
  // bound did not suffice, so that every grain was checked after the drift.
  long inner_checks_skipped() const { return inner_skipped_; }
  long inner_checks_redone() const { return inner_redone_; }
  // The reordering itself (also callable between steps): history, floor
  // springs and the list's reference positions follow the grains.
  void reorder_keep_history();

  // diagnostics [m g d], [m sqrt(g d)]
  double kinetic_energy() const;        // translational + rotational
  double potential_energy() const;      // gravity, relative to z = 0
  double elastic_energy() const;        // normal + tangential springs
  Vec3 momentum() const;
  std::size_t contact_count() const;    // grain-grain + grain-floor contacts
  // Contacts of each grain (index order of particles()): the overlapping
  // pairs it is in, plus 1 when it touches the floor; sums to
  // 2 x grain-grain + grain-floor of contact_count(). For snapshots.
  std::vector<std::uint32_t> contacts_per_grain() const;

  // Checkpoint (system_io.cpp): the whole dynamic state (grains, neighbour
  // list with contact history, floor history, time, step, whether the forces
  // are current), so that the step after load() does exactly what the step
  // after save() would have done. load() replaces the grains of a system
  // built with the same domain, contact law and dt; it checks the data
  // (sizes, indices, finiteness) and throws InputError naming the field.
  void save(core::CheckpointWriter& w) const;
  void load(core::CheckpointReader& r);

  // The work units of a threaded contact pass (engine/work_units.hpp).
  using RowSplit = detail::RowSplit;
  // The unit count for n grains (set_work_units; 0: work_units_for(n)).
  // More units balance the threads better on a shared machine and cost
  // more spills (about 60 grains per cut on the peer scene).
  static int work_units_for(std::size_t n);
  static constexpr int max_work_units = 1 << 16;
  void set_work_units(int units);  // 0 (the default) to max_work_units; InputError otherwise
  int work_units() const { return work_units_ > 0 ? work_units_ : work_units_for(p_.size()); }

 private:
  friend struct ForcePassProbe;
  // Whether the kick-drift pass checks the outer list every step (a run that
  // reorders the grains at outer builds) or only at inner builds (system.cpp).
  bool outer_each_step() const { return sort_interval_ > 0; }
  // The work units of the passes: work_units() with threads; with one
  // thread none (0: no spills) unless set_work_units asked for some (then
  // the values of a threaded run).
  int pass_units() const { return threads_ > 1 ? work_units() : work_units_; }
  // The inner level built again at the current positions (after a reorder
  // or a checkpoint load); marked stale where the outer list does not fit it
  // (NeighborList::inner_fits), so that the next kick-drift rebuilds both.
  void rebuild_inner_level();
  // reorder_keep_history without the inner level (dropped, for the list
  // build that follows at kick_drift's outer builds); false where there is
  // no list yet to carry.
  bool reorder_grains();
  ForceView view() {
    return {p_.load.data(), p_.size()};
  }
  void kick_drift();
  // The kick-drift pass (first half-kick and drift of a step, after the last
  // step's pending second half-kick) and what follows it: the list checks
  // and builds.
  detail::Moved kick_drift_pass();
  void after_drift(const detail::Moved& moved);
  void run_fused(long steps);
  void kick() const;  // the pending second half-kick (touches only the mutable grains)
  void finish_kick() const {
    if (kick_pending_) kick();
  }
  void compute_forces(bool advance_history);
  std::vector<std::size_t> spatial_permutation() const;  // new index k <- old perm[k]
  void apply_permutation(const std::vector<std::size_t>& perm);

  // mutable: a const accessor may complete the pending half-kick (finish_kick)
  mutable Particles p_;
  Domain dom_;
  ContactModel model_;
  double dt_;
  NeighborList nl_;
  std::vector<double> floor_hist_;  // 2 per grain (x, y)
  std::vector<Load> buf_;           // per-thread force buffers
  RowSplit split_;
  double time_ = 0.0;
  long step_ = 0;
  int threads_ = 1;
  int work_units_ = 0;  // set_work_units
  bool ready_ = false;
  mutable bool kick_pending_ = false;  // second half-kick of the last step not yet applied
  long sort_interval_ = 0, last_sort_step_ = 0, sorts_ = 0;
  long last_inner_step_ = 0;  // step of the last inner (or outer) list build
  long inner_min_steps_ = inner_min_steps;
  EngineOptions engine_;
  EngineForms forms_ = engine_forms(EngineOptions{});
  // Whether some grain has 1/m = 0 (fixed): counted again wherever the
  // grains may have changed (prepare(), load()); false lets the kick-drift
  // skip its test for fixed grains in every group.
  bool any_fixed_ = true;
  void count_fixed();
  // pair(i, j) for each overlapping listed pair (outer list), floor(i) for each
  // mobile grain touching the floor (contact_count, contacts_per_grain).
  template <class Pair, class Floor>
  void for_each_contact(Pair&& pair, Floor&& floor) const;
  int inner_off_builds_ = 0;  // outer builds left with the inner list switched off
  long inner_skipped_ = 0, inner_redone_ = 0;  // (inner_checks_skipped, inner_checks_redone)
};

}  // namespace sedrans::dem
