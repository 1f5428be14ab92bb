// The non-erodible bed (grains.bed = "rigid", dem::make_rigid): the frozen
// grains are never moved, whatever acts on them (contacts, the fluid, any
// external force); the stock of mobile grains is conserved; a stock smaller
// than one layer leaves part of the rigid bed bare; the fluid over a frozen
// bed is the fluid over the same bed at rest (LayerSpec::fixed_in_feedback),
// and the frozen grains count in phi(z), not in the flux
// (TransportSpec::fixed_volume).
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>
#include <unistd.h>

#include "core/errors.hpp"
#include "coupling/dem_access.hpp"
#include "diagnostics/transport.hpp"
#include "dem/bed.hpp"
#include "helpers.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"

namespace tt = boost::test_tools;
namespace fs = std::filesystem;
using namespace sedrans;

namespace {
dem::BedSpec spec(double length, std::size_t grains, std::size_t stock) {
  dem::BedSpec b;
  b.length_x = length;
  b.n_grains = grains;
  b.rigid = true;
  b.stock = stock;
  return b;
}
struct Frozen {
  std::vector<dem::PosRad> pos;
};
Frozen frozen_of(const dem::Particles& p) {
  Frozen f;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.fixed[i]) f.pos.push_back(p.pos[i]);
  return f;
}
using test::error_of;
}  // namespace

BOOST_AUTO_TEST_SUITE(rigid_bed)

BOOST_AUTO_TEST_CASE(frozen_bed_is_not_moved_by_any_force) {
  const auto b = spec(20.0, 150, 12);
  dem::System sys = dem::prepare_bed(b);
  const std::size_t n_bed = sys.particles().size();
  const dem::BedReport rep = dem::make_rigid(sys, b);
  BOOST_TEST(rep.fixed_grains == n_bed);
  BOOST_TEST(sys.particles().mobile_count() == b.stock);
  const Frozen before = frozen_of(sys.particles());
  // A force of 50 m g along x and 20 m g up on every grain, the frozen ones
  // included: the stock is blown away, the rigid bed stays to the last bit.
  auto push = [](const dem::Particles& p, double, dem::ForceView v) {
    for (std::size_t i = 0; i < p.size(); ++i) coupling::dem_access::add_force(v, i, 50.0, 0.0, 20.0);
  };
  double x0 = 0;
  for (std::size_t i = 0; i < sys.particles().size(); ++i)
    if (!sys.particles().fixed[i]) x0 += sys.particles().pos[i].x;
  sys.run(400, push);
  const auto& p = sys.particles();
  const Frozen after = frozen_of(p);
  BOOST_REQUIRE(after.pos.size() == before.pos.size());
  std::size_t moved = 0;
  for (std::size_t k = 0; k < after.pos.size(); ++k)
    if (after.pos[k].x != before.pos[k].x || after.pos[k].y != before.pos[k].y || after.pos[k].z != before.pos[k].z)
      ++moved;
  BOOST_TEST(moved == 0u);
  double vmax = 0, x1 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) vmax = std::max({vmax, std::fabs(p.mot[i].vx), std::fabs(p.mot[i].vz), std::fabs(p.mot[i].ux)});
    else x1 += p.pos[i].x;
  }
  BOOST_TEST(vmax == 0.0);
  BOOST_TEST(p.mobile_count() == b.stock);  // the stock is conserved
  BOOST_TEST(std::fabs(x1 - x0) > 0.0);     // (and it did move)
}

BOOST_AUTO_TEST_CASE(small_stock_rests_on_the_rigid_bed_and_leaves_it_partly_bare) {
  const auto b = spec(40.0, 300, 10);
  dem::System sys = dem::prepare_bed(b);
  const dem::PhiProfile phi0 = dem::measure_phi_profile(sys, 0.1);
  dem::make_rigid(sys, b);
  const auto& p = sys.particles();
  std::vector<std::pair<double, double>> cover;  // x intervals shaded by the stock
  const double L = b.length_x;
  auto dx = [&](std::size_t i, std::size_t j) {
    double d = p.pos[i].x - p.pos[j].x;
    return d - L * std::round(d / L);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) continue;
    cover.emplace_back(p.pos[i].x - p.pos[i].r, p.pos[i].x + p.pos[i].r);
    // at rest on the bed (make_rigid zeroes the velocities after relaxing):
    // it touches a grain, and no frozen grain lies above it (on the
    // surface, not inside the bed)
    BOOST_TEST(p.mot[i].vx == 0.0);
    bool touches = false, buried = false;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      const double h = dx(i, j), v = p.pos[i].z - p.pos[j].z, rr = p.pos[i].r + p.pos[j].r;
      touches = touches || h * h + v * v < rr * rr;
      buried = buried || (p.fixed[j] && std::fabs(h) < 0.5 * p.pos[i].r && v < 0.0);
    }
    BOOST_TEST(touches);
    BOOST_TEST(!buried);
  }
  BOOST_REQUIRE(cover.size() == b.stock);
  // ...above the surface of the frozen bed's phi(z) to within one grain
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) BOOST_TEST(p.pos[i].z > phi0.z_surface - 1.0);
  // the union of the shadows is shorter than the box: part of the floor is bare
  std::sort(cover.begin(), cover.end());
  double covered = 0, hi = -1e300;
  for (const auto& [a, c] : cover) {
    if (a > hi) { covered += c - a; hi = c; }
    else if (c > hi) { covered += c - hi; hi = c; }
  }
  BOOST_TEST(covered < 0.5 * b.length_x);
  // spread along the box, not heaped: no gap between neighbours (periodic) longer than L/3
  double gap = cover.front().first + b.length_x - cover.back().first;
  for (std::size_t k = 1; k < cover.size(); ++k) gap = std::max(gap, cover[k].first - cover[k - 1].first);
  BOOST_TEST(gap < b.length_x / 3.0);
}

BOOST_AUTO_TEST_CASE(fluid_over_a_frozen_bed_is_the_fluid_over_the_same_bed_at_rest) {
  dem::BedSpec b = spec(20.0, 200, 0);
  b.rigid = false;
  dem::System mobile = dem::prepare_bed(b);
  dem::System frozen = mobile;
  dem::System frozen_unseen = mobile;
  b.rigid = true;
  dem::make_rigid(frozen, b);
  dem::make_rigid(frozen_unseen, b);
  const double zs = dem::measure_phi_profile(mobile, 0.1).z_surface;
  coupling::FlowParams f;
  f.s = 2.0;
  f.theta = 0.3;
  coupling::LayerSpec l;
  l.height = 20.0;
  coupling::CoupledSolver a(mobile, f, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
  a.initialise();
  l.fixed_in_feedback = true;
  coupling::CoupledSolver c(frozen, f, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
  c.initialise();
  const auto& ua = a.fluid().u;
  const auto& uc = c.fluid().u;
  BOOST_REQUIRE(ua.size() == uc.size());
  double worst = 0;
  for (std::size_t j = 0; j < ua.size(); ++j) worst = std::max(worst, std::fabs(uc[j] - ua[j]) / std::max(1e-12, std::fabs(ua[j])));
  BOOST_TEST(worst < 1e-12);
  // without LayerSpec::fixed_in_feedback the column finds no bed where it starts
  l.fixed_in_feedback = false;
  coupling::CoupledSolver d(frozen_unseen, f, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
  BOOST_CHECK_THROW(d.initialise(), NumericalError);
}

BOOST_AUTO_TEST_CASE(frozen_grains_count_in_phi_and_not_in_the_flux) {
  const auto b = spec(20.0, 200, 10);
  dem::System sys = dem::prepare_bed(b);
  const dem::PhiProfile phi0 = dem::measure_phi_profile(sys, 0.1);
  dem::make_rigid(sys, b);
  coupling::FlowParams f;
  f.s = 2.0;
  f.theta = 0.3;
  coupling::LayerSpec l;
  l.height = 20.0;
  l.fixed_in_feedback = true;
  coupling::CoupledSolver s(sys, f, coupling::ColumnSpec{}, l, coupling::Schedule{}, phi0.z_surface);
  s.initialise();
  // every grain moves at 1 sqrt(g d) along x in the sample: only the stock is flux
  auto& p = s.system().mutable_particles();
  for (std::size_t i = 0; i < p.size(); ++i) p.mot[i].vx = 1.0;
  diagnostics::TransportSpec ds;
  ds.duration = 1.0;
  ds.blocks = 2;
  ds.batches = 2;
  ds.fixed_volume = true;
  diagnostics::TransportDiagnostics diag(s, ds, phi0.phi_b);
  for (int k = 0; k < 10; ++k) diag.sample(s);
  double v_stock = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) v_stock += M_PI / 6.0 * std::pow(2.0 * p.pos[i].r, 3);
  const auto r = diag.finish(s);
  // q = (1/(A phi_b)) sum_p V_p u_p over the mobile grains (defqsatnum)
  BOOST_TEST(r.q.back() == v_stock / (20.0 * phi0.phi_b), tt::tolerance(1e-12));
  // the profiles' bulk phi is the frozen bed's (phi_b 2.5 to 1.5 d below its surface)
  BOOST_TEST(r.phi_b == phi0.phi_b, tt::tolerance(0.1));
  ds.fixed_volume = false;  // without: the bulk under the surface is empty
  diagnostics::TransportDiagnostics bare(s, ds, phi0.phi_b);
  for (int k = 0; k < 10; ++k) bare.sample(s);
  BOOST_TEST(bare.finish(s).phi_b < 0.05);
}

BOOST_AUTO_TEST_CASE(stock_on_an_erodible_bed_is_refused_by_name) {
  const auto e = error_of("[transport]\n[grains]\nstock = 20\n");
  BOOST_TEST(e.find("grains.stock") != std::string::npos);
  BOOST_TEST(error_of("[transport]\n[grains]\nbed = \"rigid\"\nstock = 20\n") == "");
}

BOOST_AUTO_TEST_CASE(unknown_bed_kind_is_refused_by_name) {
  const auto e = error_of("[transport]\n[grains]\nbed = \"solid\"\n");
  BOOST_TEST(e.find("grains.bed") != std::string::npos);
  BOOST_TEST(error_of("[transport]\n[grains]\nbed = \"rigid\"\nstock = -1\n").find("grains.stock") != std::string::npos);
}

// Two layers of stock (grains.stock = 2 L) kicked off the frozen bed: during
// the kick's burst (t ~ 2-3 sqrt(d/g)) the saltating stock makes tau_top(u_m)
// so steep that adjacent values of the shooting parameter x = asinh(u_m/eps)
// straddle the root; the column's bisection in u_m itself, down to adjacent
// doubles (src/coupling/column.cpp), carries the run through the burst.
BOOST_AUTO_TEST_CASE(two_layer_stock_runs_through_the_kick) {
  const fs::path root = fs::temp_directory_path() / ("sedrans_test_rigid_stock_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const auto sc = scene::load_scene(std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/saltation_rigid_bed_air.toml",
                                    {"grains.stock=200", "transport.duration=5"});
  scene::RunOptions o;
  o.out_dir = root;
  o.quiet = true;
  const auto sum = scene::run_scene(sc, o);
  BOOST_TEST(std::get<bool>(*sum.find("complete")));
  // every solve of the schedule (coupling.fluid_interval = 0.2) accepted
  BOOST_TEST(std::get<long long>(*sum.find("fluid_solves")) >= 25);
  fs::remove_all(root);
}

// Three layers of stock are beyond the double-precision resolution of the
// column's shooting (the round-off floor of tau_top - 1 grows ~7-fold a
// layer): refused before the run, naming the key and the bound.
BOOST_AUTO_TEST_CASE(stock_of_more_than_two_layers_is_refused_with_its_bound) {
  const std::string base = "[transport]\n[grains]\nlength = 100.0\ncount = 700\nbed = \"rigid\"\n";
  BOOST_TEST(error_of(base + "stock = 200\n") == "");
  const auto e = error_of(base + "stock = 201\n");
  BOOST_TEST(e.find("grains.stock") != std::string::npos, e);
  BOOST_TEST(e.find("at most 2 length width / d^2 = 200 grains") != std::string::npos, e);
  // 3D: a layer holds ~ L W grains
  const std::string b3 = "[transport]\n[grains]\nlayout = \"periodic_3d\"\nlength = 20.0\nwidth = 5.0\ncount = 700\nbed = \"rigid\"\n";
  BOOST_TEST(error_of(b3 + "stock = 200\n") == "");
  BOOST_TEST(error_of(b3 + "stock = 201\n").find("= 200 grains") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
