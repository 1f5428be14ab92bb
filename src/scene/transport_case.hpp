#pragma once
// A [transport] scene converted once into the coupled solver's case
// (flow, column, layers, schedule, bed, diagnostics), and the start of a run
// from it: the bed prepared and relaxed, the phi(z) of the bed at rest.
// Shared by the scene runner (runner.cpp) and the validation drivers that
// need a transport run with extra control (step of Theta, inflow strip).
#include <memory>

#include "coupling/solver.hpp"
#include "dem/bed.hpp"
#include "diagnostics/transport.hpp"
#include "scene/schema.hpp"

namespace sedrans::scene {

struct TransportCase {
  coupling::FlowParams flow;
  coupling::ColumnSpec column;
  coupling::LayerSpec layers;
  coupling::Schedule schedule;
  dem::BedSpec bed;
  diagnostics::TransportSpec diag;
  double duration = 100;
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

// A prepared bed, ready for a CoupledSolver: the system (grains at rest),
// its measured phi(z) (z_surface, phi_b) and the bed report.
struct PreparedBed {
  dem::System sys;
  dem::PhiProfile phi0;
  dem::BedReport report;
  double wall_s = 0;
};
PreparedBed prepare_transport_bed(const TransportCase& c);

}  // namespace sedrans::scene
