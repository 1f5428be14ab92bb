#pragma once
// Shared fixtures of the coupling tests: a static hexagonal bed of mobile
// grains (no relaxation needed: the tests hold the grains still), an open
// channel over such a bed with its coupled solver, a poured, relaxed bed
// under water with its coupled solver (the runs), and the message a refused
// scene text gives.
#include <cmath>
#include <memory>
#include <string>

#include "core/errors.hpp"
#include "coupling/solver.hpp"
#include "dem/bed.hpp"
#include "models/channel.hpp"
#include "scene/schema.hpp"

namespace sedrans::test {

// Quasi-2D hexagonal layers of unit grains, L = per_layer d, each grain
// shifted vertically by a deterministic jitter in [-jitter, jitter] d so that
// the layers are not perfect plates (a stand-in for a disordered bed; the
// grains are held still, overlaps are harmless). Returns the height of the
// top layer's centres + 1/2 d (close to the surface phi = phi_b/2).
inline double hex_bed(dem::System& sys, int layers, int per_layer, double jitter = 0.25) {
  const double dz = std::sqrt(3.0) / 2.0;
  dem::SplitMix64 rng{7};
  for (int j = 0; j < layers; ++j)
    for (int i = 0; i < per_layer; ++i)
      sys.add({i + 0.5 * (j % 2) + 0.25, 0.5, 0.5 + j * dz + jitter * (2.0 * rng.uniform() - 1.0)}, 1.0);
  return 0.5 + (layers - 1) * dz + 0.5;
}

inline dem::Domain quasi2d(double length) {
  dem::Domain d;
  d.length_x = length;
  return d;
}

// An open channel (ColumnSpec::channel_depth) of water `depth` d deep over
// a static hex bed of 12 layers on L = 20 d: s = 2.5, Re = 300, slope 0.02,
// Theta = depth sin(alpha)/(s - 1), the paper's mesh step (dz_fraction
// 0.5), feedback layers 10 d high; with the options it names (lateral walls
// of the fluid, hindrance of the drag, grain-wall friction); initialised
// (the static-bed fixed point).
struct ChannelOptions {
  double wall_width = 0.0;          // ColumnSpec::wall_width (0: none)
  double hindrance_exponent = 0.0;  // FlowParams::hindrance_exponent (0: none)
  double grain_wall_mu = 0.0;       // models::GrainWallFriction::mu (0: none)
};
struct StaticChannel {
  dem::System sys{quasi2d(20.0), dem::ContactModel::paper()};
  double zs, h;
  coupling::FlowParams flow;
  coupling::ColumnSpec spec;
  std::unique_ptr<coupling::CoupledSolver> solver;
  explicit StaticChannel(double depth, ChannelOptions o = {}) : h(depth) {
    zs = hex_bed(sys, 12, 20);
    flow.s = 2.5;
    flow.re = 300.0;
    flow.slope = 0.02;
    flow.theta = h * std::sin(flow.slope) / (flow.s - 1.0);
    flow.hindrance_exponent = o.hindrance_exponent;
    spec.channel_depth = h;
    spec.wall_width = o.wall_width;
    spec.dz_fraction = 0.5;
    coupling::LayerSpec l;
    l.height = 10.0;
    solver = std::make_unique<coupling::CoupledSolver>(sys, flow, spec, l, coupling::Schedule{}, zs);
    if (o.grain_wall_mu > 0.0) {
      models::GrainWallFriction w;
      w.mu = o.grain_wall_mu;
      solver->set_grain_wall_friction(w);
    }
    solver->initialise();
  }
  double z_fs() const { return zs + h; }
};

// A poured and relaxed quasi-2D bed (dem::prepare_bed) under water, s = 2,
// at Shields number theta, with its coupled solver initialised (static-bed
// fluid); the feedback layers reach 20 d above the surface.
struct WaterRun {
  dem::System sys;
  dem::PhiProfile phi0;
  std::unique_ptr<coupling::CoupledSolver> solver;
  WaterRun(double length, int grains, double theta) : sys(bed(length, grains)), phi0(dem::measure_phi_profile(sys, 0.1)) {
    coupling::FlowParams f;
    f.s = 2.0;
    f.theta = theta;
    coupling::LayerSpec l;
    l.height = 20.0;
    solver = std::make_unique<coupling::CoupledSolver>(sys, f, coupling::ColumnSpec{}, l, coupling::Schedule{}, phi0.z_surface);
    solver->initialise();
  }
  static dem::System bed(double length, int grains) {
    dem::BedSpec b;
    b.length_x = length;
    b.n_grains = grains;
    return dem::prepare_bed(b);
  }
};

// The InputError message of loading `text` as a scene ("inline.toml"), or
// "" when it loads (the refusal tests check the message names the key).
inline std::string error_of(const std::string& text) {
  try {
    scene::load_scene_text(text, "inline.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sedrans::test
