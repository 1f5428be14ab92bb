// The threaded per-grain fluid forces (CoupledSolver::add_fluid_forces with
// System::threads() > 1): each grain's force is computed as with one thread
// and the feedback samples enter the bins in grain order, so the forces, the
// bins and the fluid solved from them are the same to the last bit at every
// thread count. A coupled run then depends on the thread count only as the
// DEM does (docs/engine.md, "Determinism"): 2 and 3 threads, and one thread
// given the same work units, give the same state to the last bit; one thread
// without units rounds the contact sums otherwise, and stays within
// round-off of the threaded run over a short time.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "coupling/dem_access.hpp"
#include "helpers.hpp"

using namespace sedrans;

namespace {

// Whether two arrays of doubles hold the same bits (and how many entries differ).
template <class V>
std::size_t bit_differences(const V& a, const V& b) {
  if (a.size() != b.size()) return std::max(a.size(), b.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof a[i]) != 0;
  return n;
}

std::vector<double> loads(const std::vector<dem::Load>& f) {
  std::vector<double> v;
  for (const auto& l : f) v.insert(v.end(), {l.fx, l.fy, l.fz, l.mx, l.my, l.mz});
  return v;
}

// Position, velocity and spin of every grain, in tag order (the runs reorder the grains).
std::vector<double> exact_state(const dem::System& s) {
  const auto& p = s.particles();
  std::vector<double> v(9 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto x = p.position(i), u = p.velocity(i), w = p.omega(i);
    const double g[9] = {x.x, x.y, x.z, u.x, u.y, u.z, w.x, w.y, w.z};
    std::copy(g, g + 9, v.begin() + 9 * static_cast<std::ptrdiff_t>(p.tag[i]));
  }
  return v;
}

// What one force pass with feedback sampling gives: the loads, the block
// means of every segment's bins, the fluid solved from them and the count
// of samples above the layers.
struct PassResult {
  std::vector<double> load, bins, fluid;
  long above = 0;
};

// A jittered hexagonal bed of 1200 grains (L = 100 d: several ranges of the
// threaded pass), grains moving in every direction, some of them lifted
// above the feedback layers and, with `fixed`, the lowest grains fixed.
// segments > 1 with a still band over [10, 30) d; hindrance and the walls'
// friction on the grains with `laws`.
PassResult one_pass(int threads, int segments, bool fixed, bool laws) {
  dem::System sys{test::quasi2d(100.0), dem::ContactModel::paper()};
  const double zs = test::hex_bed(sys, 12, 100);
  {
    auto& p = sys.mutable_particles();
    dem::SplitMix64 rng{3};
    for (std::size_t i = 0; i < p.size(); ++i) {
      auto g = coupling::dem_access::grain(p, i);
      if (fixed && g.z < 6.0 && g.x < 60.0) {  // (the layers start at 4.5 d)
        coupling::dem_access::park(p, i, g.x, g.z);
        continue;
      }
      if (i % 41 == 7) coupling::dem_access::move_to(p, i, g.x, g.y, zs + 25.0);  // above the layers' top zs + 20
      p.mot[i].vx = 2.0 * rng.uniform() - 0.5;
      p.mot[i].vy = 0.1 * (rng.uniform() - 0.5);
      p.mot[i].vz = rng.uniform() - 0.5;
    }
  }
  sys.set_threads(threads);
  coupling::FlowParams flow;
  flow.s = 2.0;
  flow.theta = 0.4;
  if (laws) flow.hindrance_exponent = 3.1;
  coupling::LayerSpec l;
  l.height = 20.0;
  l.segments = segments;
  l.fixed_in_feedback = fixed && segments == 1;
  coupling::CoupledSolver solver(sys, flow, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
  if (segments > 1) solver.set_still_band(10.0, 20.0);
  if (laws) {
    models::GrainWallFriction w;
    w.mu = 0.4;
    solver.set_grain_wall_friction(w);
  }
  solver.initialise();  // (its static passes run on the threads too)
  sys.prepare();
  std::vector<dem::Load> f(sys.particles().size());
  solver.add_fluid_forces(sys.particles(), coupling::dem_access::make_view(f), true);
  solver.update_fluid();
  PassResult r;
  r.load = loads(f);
  for (std::size_t k = 0; k < solver.segments(); ++k) {
    for (const auto* v : {&solver.feedback(k).phi(), &solver.feedback(k).drag(), &solver.feedback(k).sensitivity()})
      r.bins.insert(r.bins.end(), v->begin(), v->end());
    r.fluid.insert(r.fluid.end(), solver.fluid(k).u.begin(), solver.fluid(k).u.end());
  }
  r.above = solver.stats().grains_above_layers;
  return r;
}

// A short coupled water run (Theta = 0.5: the surface grains move) of a
// relaxed 1200-grain bed with the fluctuations, the hindrance and one
// spatial reorder, at `threads` threads and `units` work units.
std::vector<double> coupled_run(const dem::System& bed, int threads, int units, std::vector<double>* fluid = nullptr) {
  dem::System sys = bed;
  sys.set_threads(threads);
  sys.set_work_units(units);
  sys.set_sort_interval(400);
  coupling::FlowParams flow;
  flow.s = 2.0;
  flow.theta = 0.5;
  flow.hindrance_exponent = 3.1;
  coupling::LayerSpec l;
  l.height = 20.0;
  const auto phi0 = dem::measure_phi_profile(sys, 0.1);
  coupling::CoupledSolver solver(sys, flow, coupling::ColumnSpec{}, l, coupling::Schedule{}, phi0.z_surface);
  coupling::FluctuationSpec fs;
  fs.enabled = true;
  fs.seed = 5;
  solver.set_fluctuations(fs);
  solver.initialise();
  solver.kick_surface(2.0);
  solver.run(1.5, 0, {});
  BOOST_TEST(sys.sorts() >= 1);
  if (fluid) *fluid = solver.fluid().u;
  return exact_state(sys);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(threads)

BOOST_AUTO_TEST_CASE(fluid_forces_and_feedback_are_the_same_to_the_bit_at_every_thread_count) {
  struct Case {
    const char* name;
    int segments;
    bool fixed, laws;
  };
  for (const Case c : {Case{"one column", 1, false, false}, Case{"one column, fixed base in the feedback, laws", 1, true, true},
                       Case{"5 segments, still band, fixed base", 5, true, false}}) {
    BOOST_TEST_CONTEXT(c.name) {
      const PassResult one = one_pass(1, c.segments, c.fixed, c.laws);
      // the pass does something: forces on the grains, grains in the bins and above them
      double drag = 0;
      for (std::size_t i = 0; i < one.load.size(); i += 6) drag += std::fabs(one.load[i]);
      BOOST_TEST(drag > 0.0);
      BOOST_TEST(one.above >= 10);
      for (int threads : {2, 3, 7}) {
        BOOST_TEST_CONTEXT(threads << " threads") {
          const PassResult t = one_pass(threads, c.segments, c.fixed, c.laws);
          BOOST_TEST(bit_differences(one.load, t.load) == 0u);
          BOOST_TEST(bit_differences(one.bins, t.bins) == 0u);
          BOOST_TEST(bit_differences(one.fluid, t.fluid) == 0u);
          BOOST_TEST(one.above == t.above);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(coupled_runs_follow_the_engines_thread_promise) {
  dem::BedSpec b;
  b.length_x = 80.0;
  b.n_grains = 1200;
  const dem::System bed = dem::prepare_bed(b);
  const int units = dem::System::work_units_for(bed.particles().size());
  std::vector<double> fluid2, fluid1;
  const auto two = coupled_run(bed, 2, 0, &fluid2);
  // 3 threads, and one thread given the units of the threaded runs: the same state to the last bit
  BOOST_TEST(bit_differences(two, coupled_run(bed, 3, 0)) == 0u);
  BOOST_TEST(bit_differences(two, coupled_run(bed, 1, units, &fluid1)) == 0u);
  BOOST_TEST(bit_differences(fluid2, fluid1) == 0u);
  // one thread without units: other roundings of the contact sums, within round-off after 1.5 sqrt(d/g)
  const auto one = coupled_run(bed, 1, 0);
  BOOST_TEST(bit_differences(two, one) > 0u);
  double worst = 0, moved = 0;
  const auto& p = bed.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t k = 9 * i;
    worst = std::max(worst, std::hypot(two[k] - one[k], two[k + 2] - one[k + 2]));
    moved = std::max(moved, std::fabs(two[k + 3]));
  }
  BOOST_TEST_MESSAGE("one thread without units against two threads: largest position difference " << worst
                                                                                                    << " d; fastest grain "
                                                                                                    << moved << " sqrt(g d)");
  BOOST_TEST(moved > 0.5);  // (the flow moves grains: the comparison sees transport, not a bed at rest)
  BOOST_TEST(worst < 1e-9);  // (the bound of the engine's two_threads_give_the_same_trajectories_as_one)
}

BOOST_AUTO_TEST_SUITE_END()
