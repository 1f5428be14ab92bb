#pragma once
// Inflow of zero flux in the periodic box (direct measurement of L_sat,
// paper section "Saturation length and time" and the Conclusions' "further
// work"): a strip x in [x0, x0 + width) at the upstream end where every
// mobile grain is held at rest every step. Grains arriving through the
// periodic boundary stop there and pile up on the strip (a frozen deposit).
// With refill = true, the grains of the strip above z_cut = z_surface + cut
// are instead taken out every recycle_interval and dropped at rest onto the
// top of the bed at the most eroded place downstream (the x-bin, bin d wide,
// with the least grain volume below z_cut). Caveat, seen in the first water
// runs: above the threshold a grain at rest on top of the bed is entrained at
// once, so the refill acts as a source of flux where the bed is most eroded
// rather than as a supply of bed from below; it does not stop the scour
// downstream of the strip. validate_saturation uses refill = false and a
// measuring time short enough for the scour to stay shallow.
// Either way no grain leaves the strip at its downstream edge:
// q(x0 + width) = 0. The bed where the flux grows erodes (scour): a grain in
// a scour hole sits deeper in the horizontally averaged flow than the bed
// surface and is sheltered, so the scour depth must stay well below d.
// Limitation: the coupled fluid is a horizontally averaged 1D column
// (column.hpp); it sees the strip and the growth region averaged with the
// saturated part, so the flow is homogeneous in x while the transport is not
// (the paper: inhomogeneous situations need a finer implementation).
// Known failure (2026-12-16, the quick water case: s = 2, L = 200 d, 3000
// grains, strip 20 d): with the strip the flux dies out in the whole box
// within 30-50 sqrt(d/g), at Theta = 0.3, 0.5, 0.8 and 1.5 alike. At 1.5
// the grains entrained at the start (137 moving, spread over the box) travel
// downstream as one wave into the strip, and none are entrained after them,
// not even far from the strip. The same bed without the strip (no kick)
// goes from 170 to 970 moving grains in 90 sqrt(d/g): there the flux grows by
// impacts. What dies is the flow: at Theta = 1.5 the fluid velocity 1 d
// above the bed falls from 5.1 to 1.0 sqrt(g d) (CoupledSolver::fluid_u) within 30
// sqrt(d/g) with the strip, and stays at 5.1-5.7 without it. Taking the
// strip's grains out of the fluid forces and the feedback does not change
// that (5.1 -> 0.8), nor does holding only the grains above z_cut (Theta =
// 0.3). And with the fluid frozen at its initial profile (fluid_interval =
// 100: u = 7.3 sqrt(g d) 1 d above the bed throughout) the flux dies all the
// same (97 -> 1 moving grains): the cause is granular, the slower flow
// follows from it. Holding only the grains more than 2 d above the bed
// surface (cut = 2, the flying ones) keeps the transport alive (170 -> 490
// moving at Theta = 1.5; it then decays slowly, 280 at t + 66, as the drag of
// the held grains slows the flow to 3.1 sqrt(g d)), but then the strip's own
// bed is eroded and the inflow is no longer of zero flux. So: held bed
// grains pin the whole quasi-2D packing (its top layer cannot creep between
// the two faces of the strip, and entrainment in these runs needs that
// creep or impacts). A zero-flux inflow that does not pin the bed (and keeps
// held grains out of the fluid) is the next step; not done. Until it is, L_sat is not measured:
// validate_saturation reports it undetermined ("the flux died out during the
// measurement").
// Units: DEM units (tab:units).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/system.hpp"

namespace sedrans::coupling {

struct InflowSpec {
  double x0 = 0.0;                 // upstream edge of the strip [d]
  double width = 10.0;             // [d]
  double cut = 0.5;                // z_cut - z_surface [d]
  double recycle_interval = 0.1;   // [sqrt(d/g)]
  double bin = 2.0;                // x-bins for the refill site [d]
  bool refill = false;             // recycle the grains above z_cut (see above)
  void validate(double length_x) const;
};

struct InflowStats {
  long held = 0;       // grain-steps held at rest in the strip
  long recycled = 0;   // grains taken out of the strip and put back downstream
};

class InflowStrip {
 public:
  // Keeps a reference to sys's particles: holding a grain at rest changes no
  // position, so it is done through that reference without invalidating the
  // neighbour list; a recycle goes through mutable_particles() (rebuild).
  InflowStrip(dem::System& sys, const InflowSpec& spec, double z_surface);
  // Call after every DEM step (an observer with observe_every = 1).
  void apply(dem::System& sys);
  const InflowStats& stats() const { return stats_; }
  const InflowSpec& spec() const { return spec_; }
  // Distance downstream of the strip's end of a point x (periodic) [d].
  double downstream(double x) const;
  bool in_strip(double x) const;

 private:
  void recycle(dem::System& sys);

  dem::Particles* p_;
  InflowSpec spec_;
  double z_surface_, z_cut_, length_;
  long steps_ = 0, recycle_every_ = 1;
  std::uint64_t rng_ = 0x2545F4914F6CDD1DULL;
  InflowStats stats_;
};

}  // namespace sedrans::coupling
