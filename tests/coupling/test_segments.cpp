// The segmented fluid (LayerSpec::segments): one column per x segment, each
// grain in the segment its centre is in. Checks against exact statements: a
// bed uniform in x gives every segment the single column's fluid; a grain
// sees its own segment's column; a hole in the bed changes only the fluid of
// its segment; the still band keeps its at-rest force and a bed under the
// strip's fluid; fixed grains under the surface are bed.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "core/checkpoint.hpp"
#include "core/errors.hpp"
#include "coupling/dem_access.hpp"
#include "diagnostics/transport.hpp"
#include "helpers.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

namespace {
// 12 hexagonal layers, 40 d long, no jitter: the bed repeats every 1 d in x,
// so each 10 d segment holds the same grains, shifted. hole: remove the top
// `hole_layers` layers over x in [20, 30).
struct Bed {
  dem::System sys{test::quasi2d(40.0), dem::ContactModel::paper()};
  double zs;
  std::unique_ptr<coupling::CoupledSolver> solver;
  // fix_below: grains deeper than this under zs, x in [0, 20), made fixed where they are
  Bed(int segments, int hole_layers = 0, double band = 0.0, double fix_below = -1.0) {
    zs = test::hex_bed(sys, 12, 40, 0.0);
    if (fix_below >= 0.0) {
      auto& p = sys.mutable_particles();
      for (std::size_t i = 0; i < p.size(); ++i) {
        const auto g = coupling::dem_access::grain(p, i);
        if (g.x < 20.0 && g.z < zs - fix_below) coupling::dem_access::park(p, i, g.x, g.z);
      }
    }
    if (hole_layers > 0) {
      auto& p = sys.mutable_particles();
      const double z_cut = zs - 0.5 - hole_layers * std::sqrt(3.0) / 2.0 + 0.1;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const auto g = coupling::dem_access::grain(p, i);
        if (g.x >= 20.0 && g.x < 30.0 && g.z > z_cut) coupling::dem_access::park(p, i, g.x, zs + 30.0);  // fixed, out of the bed and the fluid
      }
    }
    coupling::FlowParams flow;
    flow.theta = 0.3;
    coupling::LayerSpec l;
    l.height = 20.0;
    l.segments = segments;
    solver = std::make_unique<coupling::CoupledSolver>(sys, flow, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
    if (band > 0.0) solver->set_still_band(0.0, band);
    solver->initialise();
  }
};
}  // namespace

BOOST_AUTO_TEST_SUITE(segments)

BOOST_AUTO_TEST_CASE(a_bed_uniform_in_x_gives_every_segment_the_single_column) {
  Bed one(1), four(4);
  BOOST_TEST(four.solver->segments() == 4u);
  BOOST_TEST(four.solver->segment_length() == 10.0);
  for (double dz : {-2.0, -0.5, 0.0, 0.5, 2.0, 10.0, 30.0}) {  // 30: above the layers (log-z interpolation)
    const double z = one.zs + dz, u1 = one.solver->fluid_u(z);
    for (double x : {0.3, 5.0, 12.7, 25.0, 39.9})
      BOOST_TEST(four.solver->fluid_u_at(x, z) == u1, tt::tolerance(1e-8));
    BOOST_TEST(four.solver->fluid_u(z) == u1, tt::tolerance(1e-8));
  }
  BOOST_TEST(four.solver->fluid_u(one.zs + 2.0) > 0.1);  // the fluid flows above the bed
}

BOOST_AUTO_TEST_CASE(a_hole_in_the_bed_changes_the_fluid_of_its_segment_only) {
  Bed one(1, 3), four(4, 3);
  const double z = four.zs - 1.0;  // inside the bed, above the hole's floor
  const double u_hole = four.solver->fluid_u_at(25.0, z), u_far = four.solver->fluid_u_at(5.0, z);
  BOOST_TEST_MESSAGE("hole: u(" << z << ") = " << u_hole << " over the hole, " << u_far << " far from it, "
                                 << one.solver->fluid_u(z) << " single column");
  BOOST_TEST(u_hole > 2.0 * u_far);  // clear fluid where the grains were taken out
  // the single column averages the hole over the box: between the two
  BOOST_TEST(one.solver->fluid_u(z) > u_far);
  BOOST_TEST(one.solver->fluid_u(z) < u_hole);
  // every other segment has the fluid of a bed without a hole
  Bed whole(4);
  for (double dz : {-2.0, -1.0, 0.0, 1.0, 5.0})
    for (double x : {5.0, 15.0, 35.0})
      BOOST_TEST(four.solver->fluid_u_at(x, four.zs + dz) == whole.solver->fluid_u_at(x, four.zs + dz), tt::tolerance(1e-8));
}

BOOST_AUTO_TEST_CASE(a_grain_sees_the_column_of_the_segment_its_centre_is_in) {
  Bed four(4, 3);
  for (double z : {four.zs - 1.5, four.zs - 0.3, four.zs + 1.0}) {
    const double c1 = four.solver->fluid_u_at(15.0, z), c2 = four.solver->fluid_u_at(25.0, z);
    BOOST_TEST(c1 != c2);  // the hole is in segment 2, [20, 30)
    BOOST_TEST(four.solver->fluid_u_at(10.0, z) == c1);
    BOOST_TEST(four.solver->fluid_u_at(19.999, z) == c1);
    BOOST_TEST(four.solver->fluid_u_at(20.0, z) == c2);
    BOOST_TEST(four.solver->fluid_u_at(29.999, z) == c2);
    // periodic images
    BOOST_TEST(four.solver->fluid_u_at(40.0 + 25.0, z) == c2);
    BOOST_TEST(four.solver->fluid_u_at(-15.0, z) == c2);
    BOOST_TEST(four.solver->fluid_u_at(39.9999999, z) == four.solver->fluid_u_at(35.0, z));
    // the box mean
    double mean = 0;
    for (double x : {5.0, 15.0, 25.0, 35.0}) mean += 0.25 * four.solver->fluid_u_at(x, z);
    BOOST_TEST(four.solver->fluid_u(z) == mean, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(the_still_band_keeps_its_force_at_rest_and_a_bed_under_its_fluid) {
  // band [0, 10): exactly segment 0
  Bed band1(1, 0, 10.0), four(4, 0, 10.0), plain1(1), plain4(4);
  const double z = four.zs + 1.0;
  // segmented: the column over the band is that of the bed (its grains are in the feedback),
  // so the whole box has the fluid of a bed without a band
  for (double x : {5.0, 10.0, 25.0})
    BOOST_TEST(four.solver->fluid_u_at(x, z) == plain4.solver->fluid_u_at(x, z), tt::tolerance(1e-8));
  BOOST_TEST(four.solver->fluid_u_at(25.0, z) == plain1.solver->fluid_u(z), tt::tolerance(1e-8));
  // the single column leaves the band out of its feedback: another fluid (4.03 against 4.11 sqrt(g d) here)
  BOOST_TEST(std::fabs(band1.solver->fluid_u(z) / plain1.solver->fluid_u(z) - 1.0) > 1e-3);
  auto forces = [](Bed& b) {
    b.sys.prepare();
    std::vector<dem::Load> f(b.sys.particles().size());
    b.solver->add_fluid_forces(b.sys.particles(), coupling::dem_access::make_view(f), false);
    return f;
  };
  const auto fb1 = forces(band1), f4 = forces(four), fp1 = forces(plain1);
  double worst = 0, fmax = 0;
  int in_band = 0;
  for (std::size_t i = 0; i < f4.size(); ++i) {
    const auto g = coupling::dem_access::grain(four.sys.particles(), i);
    if (!g.mobile) continue;
    if (g.x < 10.0) {
      // a band grain at rest: no drag, only buoyancy, as with one column
      ++in_band;
      BOOST_TEST(f4[i].fx == 0.0);
      BOOST_TEST(f4[i].fz == fb1[i].fz, tt::tolerance(1e-12));
    } else {
      // outside: the fluid of a bed without a band
      worst = std::max(worst, std::fabs(f4[i].fx - fp1[i].fx) + std::fabs(f4[i].fz - fp1[i].fz));
      fmax = std::max(fmax, std::fabs(fp1[i].fx));
    }
  }
  BOOST_TEST_MESSAGE(in_band << " band grains; largest force difference outside the band " << worst << " (largest drag "
                             << fmax << ")");
  BOOST_TEST(in_band > 100);
  BOOST_TEST(fmax > 0.0);
  BOOST_TEST(worst <= 1e-8 * fmax);
}

BOOST_AUTO_TEST_CASE(fixed_grains_under_the_surface_are_part_of_a_segmented_bed) {
  // the fixed bed of the inflow strip and the base the feeder raises: seen as
  // a bed at rest, as the same grains mobile and at rest are
  Bed fixed(4, 0, 0.0, 1.0), mobile(4);
  int n_fixed = 0;
  for (std::size_t i = 0; i < fixed.sys.particles().size(); ++i) n_fixed += fixed.sys.particles().fixed[i] != 0;
  BOOST_TEST(n_fixed > 100);
  for (double dz : {-3.0, -1.5, -0.5, 1.0})
    for (double x : {5.0, 15.0, 30.0})
      BOOST_TEST(fixed.solver->fluid_u_at(x, fixed.zs + dz) == mobile.solver->fluid_u_at(x, mobile.zs + dz),
                 tt::tolerance(1e-8));
  // and they get no force
  fixed.sys.prepare();
  std::vector<dem::Load> f(fixed.sys.particles().size());
  fixed.solver->add_fluid_forces(fixed.sys.particles(), coupling::dem_access::make_view(f), true);
  for (std::size_t i = 0; i < f.size(); ++i)
    if (fixed.sys.particles().fixed[i] != 0) BOOST_TEST((f[i].fx == 0.0 && f[i].fz == 0.0));
}

BOOST_AUTO_TEST_CASE(bad_segment_counts_checkpoints_and_profiles_are_refused) {
  dem::System sys{test::quasi2d(40.0), dem::ContactModel::paper()};
  const double zs = test::hex_bed(sys, 6, 40, 0.0);
  coupling::LayerSpec l;
  l.height = 20.0;
  for (int m : {0, -1, 21}) {  // 21 segments of 40 d: under 2 d each
    l.segments = m;
    BOOST_CHECK_THROW(coupling::CoupledSolver(sys, coupling::FlowParams{}, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs),
                      InputError);
  }
  l.segments = 20;
  coupling::CoupledSolver s(sys, coupling::FlowParams{}, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
  s.initialise();
  core::CheckpointWriter w;
  BOOST_CHECK_THROW(s.save(w), InputError);
  BOOST_CHECK_THROW(diagnostics::TransportDiagnostics(s, diagnostics::TransportSpec{}, 0.6), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
