#pragma once
// Inflow of zero flux in the periodic box (direct measurement of L_sat,
// paper section "Saturation length and time" and the Conclusions' "further
// work"): a sink that takes out of the simulation every grain in transport
// that reaches the upstream end of the measuring region, and a strip of still
// fluid on which the flux starts from zero.
//
//   ... growth region ... | catch zone | strip (still fluid)        | growth region ...
//                          x0 - catch   x0        x0 + width/2       x0 + width
//                         <------ grains caught ------>
//
// - The strip x in [x0, x0 + width) lies in a band of still fluid
//   (CoupledSolver::set_still_band): its grains feel the fluid at rest, so the
//   flow does not erode the strip's own bed; with one fluid column they are
//   left out of the feedback, with segments (LayerSpec::segments) they are
//   the bed under the strip's columns. Its bed is neither held nor fixed.
// - Catch zone x in [x0 - catch_length, x0 + width/2): a mobile grain there
//   that moves faster than v_catch, or whose centre is higher than z_surface
//   + cut, is caught: it is parked at rest as a fixed grain on a sparse
//   lattice above the fluid layers (no contact, no fluid force, no feedback).
//   Flux arriving through the periodic boundary, rolling or flying, ends
//   there; so no grain in transport crosses the strip and q(x0 + width) = 0.
// - Downstream of the strip the flux grows from zero (the growth region).
// What the sink costs: the grains it catches leave the box, at the rate of the
// saturated flux, so the growth region loses bed at q_sat, by mass balance
// mostly where the flux grows (the scour). A scour hole spoils the
// measurement: its grains sit below the mean bed surface, in flow that is
// nearly still, and are not entrained, so the growth moves downstream as the
// hole widens. Hence BedFeeder below: the bed is fed from below, as by a
// piston, at the rate it loses grains, so its level stays where it was.
// Why a sink and not a strip of held grains: the arriving grains stop against
// a held strip's upstream face and pile up in the flow; the averaged fluid
// column feels that pile over the whole box and transport dies out
// everywhere (also with the strip held only above the bed surface). Putting
// the strip's grains back downstream does not work either: a grain at rest on
// top of the bed is entrained at once, a source of flux. The measurements
// behind these choices are in validation/README.md ("Measuring L_sat").
// The fluid: with one horizontally averaged 1D column (column.hpp) the
// growth region and the saturated part are averaged together, so the flow is
// homogeneous in x while the transport is not; validate_saturation therefore
// runs a column per x segment (LayerSpec::segments, local equilibrium). Still
// no streamwise momentum transport (the paper: inhomogeneous situations need
// a finer implementation).
// Units: DEM units (tab:units).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coupling/solver.hpp"

namespace sedrans::coupling {

struct InflowSpec {
  double x0 = 0.0;            // upstream edge of the strip [d]
  double width = 20.0;        // strip of still fluid [d]
  double catch_length = 5.0;  // catch zone upstream of the strip [d]
  double cut = 0.5;           // grains higher than z_surface + cut are caught [d]
  double v_catch = 0.3;       // grains faster than this are caught [sqrt(g d)]
  // The bed of the strip and the catch zone deeper than this below z_surface
  // is made fixed at construction: without it the sink digs a hole into its
  // own bed (grains slumping into the catch zone move and are caught), which
  // the bed upstream slides into [d]
  double fixed_depth = 0.5;
  void validate(double length_x) const;
};

struct InflowStats {
  long fixed = 0;              // bed grains of the strip and catch zone made fixed at construction
  long caught = 0;             // grains taken out (parked)
  double caught_volume = 0.0;  // their volume [d^3]
};

class InflowStrip {
 public:
  // Sets the solver's still-fluid band over the strip and fixes the deep bed
  // of the strip and catch zone (fixed_depth). Grains are parked at
  // z_park = top of the solver's fluid layers + 10 d, rows 1.5 x the largest
  // diameter apart.
  InflowStrip(CoupledSolver& solver, const InflowSpec& spec);
  // Call after every DEM step (an observer with observe_every = 1): catches
  // the grains of the catch zone that are in transport. A catch changes
  // positions, so it goes through mutable_particles() (list rebuilt before
  // the next step); a step without one touches nothing.
  void apply(dem::System& sys);
  const InflowStats& stats() const { return stats_; }
  const InflowSpec& spec() const { return spec_; }
  // Distance downstream of the strip's end of a point x (periodic) [d].
  double downstream(double x) const;
  bool in_strip(double x) const;
  bool in_catch_zone(double x) const;
  double z_park() const { return z_park_; }

 private:
  InflowSpec spec_;
  dem::Domain domain_;  // the box (periodic in x) the strip's windows are offsets in
  double z_cut_, z_park_, spacing_;
  long per_row_ = 1;
  InflowStats stats_;
  std::vector<std::size_t> out_;  // scratch
};

// Bed fed from below (see above): the box is cut into segments (segment d
// long); every `interval` the grain volume of each segment (mobile grains)
// is compared with its value at construction, and the fixed base grains
// under it are raised by the deficit in bed height, (V_0 - V)/(phi_b
// segment W), interpolated linearly between segment centres, never below
// where they started, by at most max_rate d per sqrt(d/g). The base follows
// the deficit down as well as up: raised only (a ratchet), it followed the
// fluctuations of the segment volumes (grains in transport, bedforms) and
// overshot, mean lift 1.6 d where the grains taken out called for 1.1. A base that
// moves changes positions: the neighbour list is rebuilt at each update that
// moves a base grain by more than 1e-4 d. The parked grains (above the flow)
// are not base grains: only fixed grains below z_surface are. Segments whose
// centre lies in the strip or the catch zone are never raised: there a raised
// bed would push its top grains above the cut into the sink, which would take
// them and call for more lift (seen: the whole bed lifted out, 15 d, within
// 80 sqrt(d/g)).
struct FeederSpec {
  double segment = 5.0;    // [d]
  double interval = 0.05;  // [sqrt(d/g)] between updates
  double max_rate = 0.2;   // [d / sqrt(d/g)] fastest lift of a base grain
  void validate(double length_x) const;
};

class BedFeeder {
 public:
  BedFeeder(dem::System& sys, const InflowStrip& strip, double z_surface, double phi_b, const FeederSpec& spec = {});
  // Call after every DEM step; acts every spec.interval.
  void apply(dem::System& sys);
  double max_lift() const;   // largest lift of a segment so far [d]
  double lift_at(double x) const;  // lift of the base at x, interpolated between segment centres [d]
  double mean_lift() const;  // mean over the segments [d]
  long updates() const { return updates_; }

 private:
  std::vector<double> volumes(const dem::Particles& p) const;
  FeederSpec spec_;
  double z_surface_, phi_b_, length_, width_;
  std::size_t nseg_ = 1;
  long every_ = 1, steps_ = 0, updates_ = 0;
  std::vector<double> v0_, lift_;  // per segment: volume at construction [d^3], lift [d]
  std::vector<std::uint8_t> fed_;  // per segment: 1 in the growth region (raised), 0 in the strip or catch zone
  std::vector<double> z0_;         // per tag: height at construction (base grains), NaN otherwise
};

}  // namespace sedrans::coupling
