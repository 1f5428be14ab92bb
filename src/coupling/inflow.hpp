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
// mostly where the flux grows (the scour). With the horizontally averaged
// fluid a scour hole is fatal to the measurement: its grains sit below the
// mean bed surface, in flow that is nearly still, and are not entrained, so
// the growth moves downstream as the hole widens. Seen (quick water case,
// Theta = 0.3, 240 sqrt(d/g)): scour 2.7 d, and q(x) grew linearly over the
// whole 175 d, to 1.1, above the periodic box's 0.4-0.8. Hence BedFeeder
// below: the bed is fed from below, as by a piston, at the rate it loses
// grains, so its level stays where it was.
// Why a sink. Two earlier forms failed (2026-12-16/17, quick water case,
// s = 2, L = 200 d, 3000 grains, strip 20 d; validation/probes/probe_lsat):
//  1. every mobile grain of the strip held at rest (a frozen deposit): the
//     flux died out in the whole box within 30-50 sqrt(d/g), at Theta = 0.3,
//     0.5, 0.8 and 1.5 alike. The arriving grains stop against the strip's
//     upstream face and pile up outside it, in the flow (at Theta = 1.5 a
//     ramp 7 d high within 40 sqrt(d/g)); the horizontally averaged column
//     feels that static pile over the whole box, the fluid 1 d above the bed
//     falls from 5 to 0.8 sqrt(g d), and transport stops everywhere;
//  2. held only above the bed surface, the strip in still fluid: the same
//     pile forms, the same death (u 4.6 -> 0.8 at Theta = 1.5; 3.3 -> 1.5 at
//     0.5, moving grains 80 -> 10);
//  3. (refill) the grains of the strip put back on top of the most eroded
//     place downstream: a grain at rest on top of the bed is entrained at
//     once, so the refill acted as a source of flux.
// With the sink the transport lives: at Theta = 0.3 the far-field flux holds
// at 0.7-0.95 d sqrt(g d) for 270 sqrt(d/g) (periodic box: 0.4-0.8), at 0.5
// at 2.0-2.5; the flux 0-10 d downstream of the strip is 0.001-0.25. With
// the bed feeder too (quick tier, validate_saturation): the bed level stays
// within 0.12 d of where it started downstream of the strip (the base rose by
// up to 11.6 d where the flux grows, 1.3 d on average), and L_sat = 23 +- 9 d.
// Open: past its maximum the time-averaged flux falls again downstream, by
// 15-30 % over the last 50-70 d before the catch zone (quick and full water
// cases), and the bed there rises (up to 2.9 d over the full run): grains
// deposit upstream of the sink. Catching on the strip only by speed (not in
// the 5 d before it, whose bed grains slump towards the sink) does not change
// it (quick case: q 0.84 -> 0.64 of q_sat from x = 100 to 173 d, L_sat 22.3
// +- 6.3 d). Not explained; it lowers the far-field mean used by the verdicts.
// With the segmented fluid (validate_saturation since 2026-12-17, 10 d
// segments) the fall is smaller (full water case: 0.73 at x = 521 d, 0.63 at
// 561) and L_sat no longer depends on the domain: 13.8 +- 2.0 d (L = 200 d)
// and 16.5 +- 2.0 d (L = 600 d), against 23 and 42 d with one column. The
// far field still lies above the periodic box at the same Theta (full: 0.688
// +- 0.004 against 0.586 +- 0.002), as it did with one column (0.70). Most
// of it is the segments' own: in the periodic box without strip or sink
// (probe_lsat THETA none, PROBE_SEGMENTS=M; water, Theta = 0.3, L = 200 d,
// 3000 grains, 1000 sqrt(d/g), 38 interval means of 25 sqrt(d/g)) q = 0.581
// +- 0.021 with one column, 0.578 +- 0.004 with 50 d segments and 0.659 +-
// 0.007 with 10 d segments (2026-12-17): 10 d columns, each balancing the few
// grains moving over it (about 2), raise the flux by 13 %. Against that
// reference the full case's far field is 4 % high, the quick case's (0.65)
// not at all. The L_sat runs keep 10 d: 50 d segments cannot resolve an
// L_sat of 14 d. How L_sat depends on the segment length is not measured.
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
