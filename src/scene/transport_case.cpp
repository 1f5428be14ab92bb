#include "scene/transport_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/errors.hpp"
#include "core/memory.hpp"
#include "core/output.hpp"
#include "fluid/volume_fraction.hpp"

namespace sedrans::scene {

dem::ContactModel contact_model(const Scene& s) {
  const auto& sec = s.sections.at("contact");
  const double mu = s.real("contact", "mu"), e = s.real("contact", "restitution");
  if (dem::contact_law_named(s.str("contact", "law")) == dem::ContactLaw::hertz_mindlin)
    return dem::ContactModel::hertz_mindlin(s.real("contact", "hertz_modulus"), s.real("contact", "poisson"), e, mu);
  dem::ContactModel m = dem::ContactModel::paper();
  if (sec.at("restitution").origin != "default" || sec.at("contact_time").origin != "default") {
    m = dem::ContactModel::from_targets(s.real("contact", "contact_time"), e, mu);  // (NormalLinear::from_targets)
  } else {
    m.normal.k = s.real("contact", "k");
    m.normal.gamma = s.real("contact", "gamma");
    m.tangential.k_t = 2.0 / 7.0 * m.normal.k;
    m.tangential.mu = mu;
  }
  return m;
}

long ThetaSquareWave::first_step(double dt, long sample_steps) const {
  return sample_steps * std::lround(start / (dt * static_cast<double>(sample_steps)));
}
long ThetaSquareWave::interval_steps(double dt, long sample_steps) const {
  if (!(interval > 0.0)) return 0;
  return sample_steps * std::max(1L, std::lround(interval / (dt * static_cast<double>(sample_steps))));
}
double ThetaSquareWave::after(long done, double dt, long sample_steps) const {
  const long n0 = first_step(dt, sample_steps);
  if (!on() || done < n0) return base;
  const long ni = interval_steps(dt, sample_steps);
  if (ni == 0) return other;
  return ((done - n0) / ni) % 2 == 0 ? other : base;
}
bool ThetaSquareWave::switches_after(long done, double dt, long sample_steps) const {
  if (!on()) return false;
  const long n0 = first_step(dt, sample_steps), ni = interval_steps(dt, sample_steps);
  return done == n0 || (ni > 0 && done > n0 && (done - n0) % ni == 0);
}

TransportCase transport_case(const Scene& s) {
  TransportCase c;
  c.flow.s = s.real("transport", "s");
  c.flow.theta = s.real("transport", "theta");
  c.flow.re = s.real("transport", "Re");
  c.flow.drag.cd_inf = s.real("coupling", "cd_inf");
  c.flow.drag.r_c = s.real("coupling", "R_u_c");
  c.flow.closure.kappa = s.real("coupling", "kappa");
  c.flow.closure.r_c = s.real("coupling", "R_c");
  c.flow.hindrance_exponent = s.real("coupling", "hindrance_exponent");
  c.flow.validate();
  c.duration = s.real("transport", "duration");
  c.threads = static_cast<int>(s.integer("transport", "threads"));
  c.kick = s.real("transport", "initial_kick");
  c.schedule.fluid_interval = s.real("coupling", "fluid_interval");
  c.schedule.averaging_time = s.real("coupling", "averaging_time");
  c.schedule.sample_every = static_cast<int>(s.integer("coupling", "sample_every"));
  c.schedule.relaxation = s.real("coupling", "relaxation");
  c.schedule.mode = s.str("coupling", "feedback_mode") == "prescribed_stress" ? coupling::FeedbackMode::prescribed_stress
                                                                              : coupling::FeedbackMode::implicit_drag;
  c.schedule.validate();
  if (s.has("fluctuations") && s.str("fluctuations", "model") == "langevin") {
    auto& f = c.fluctuations;
    f.enabled = true;
    f.seed = static_cast<std::uint64_t>(s.integer("fluctuations", "seed"));
    f.constants.c_u = s.real("fluctuations", "c_u");
    f.constants.c_v = s.real("fluctuations", "c_v");
    f.constants.c_w = s.real("fluctuations", "c_w");
    f.constants.c_t = s.real("fluctuations", "c_t");
    f.constants.reynolds_stress = s.boolean("fluctuations", "reynolds_stress");
    const auto& sec = s.sections.at("fluctuations");
    if (f.constants.reynolds_stress && !(f.constants.c_u * f.constants.c_w >= 1.0))
      throw InputError(sec.at("c_u").origin + ": fluctuations.c_u x fluctuations.c_w = " +
                       core::format_double(f.constants.c_u * f.constants.c_w) +
                       " is below 1: no correlation of u'_x and u'_z gives the Reynolds stress u_tau^2 with these "
                       "intensities; raise c_u or c_w, or set fluctuations.reynolds_stress = false");
    if (f.constants.c_t == -1.0 && !(f.constants.c_w > 0.0))
      throw InputError(sec.at("c_w").origin + ": fluctuations.c_w = 0 with fluctuations.c_t = -1 (1/c_w^2); give c_t");
  }
  c.layers.dz = s.real("coupling", "layer_dz");
  c.layers.height = s.real("coupling", "layer_height");
  c.layers.table_dz = std::min(0.01, c.layers.dz);
  c.column.start_depth = s.real("coupling", "start_depth");
  c.column.dz_fraction = s.real("coupling", "dz_fraction");
  c.column.viscous_mesh = s.boolean("coupling", "viscous_mesh");
  c.column.growth = s.real("coupling", "growth");
  c.column.z_top = s.real("coupling", "z_top");
  if (s.has("channel")) {
    // Open channel (issue 35): u_*^2 = g h sin(alpha) (models/channel.hpp)
    // sets Theta = h sin(alpha)/(s - 1) in the paper's units, [physical]
    // derives the same (physical.cpp); the column ends at the free surface.
    c.flow.slope = s.real("channel", "slope");
    c.column.channel_depth = s.real("channel", "water_depth");
    c.column.wall_width = s.real("channel", "wall_width");
    if (s.str("channel", "wall_friction") == "yade") c.column.wall_law = models::WallFrictionLaw{};
    c.grain_walls.mu = s.real("channel", "grain_wall_mu");
    c.grain_walls.k_janssen = s.real("channel", "grain_wall_k");
    if (c.grain_walls.enabled() && s.str("grains", "layout") != "quasi_2d")
      throw InputError(s.sections.at("channel").at("grain_wall_mu").origin + ": channel.grain_wall_mu = " +
                       core::format_double(c.grain_walls.mu) +
                       " needs grains.layout = \"quasi_2d\" (the walls of a box 1 d wide; a 3D box is periodic in y)");
    c.flow.theta = c.column.channel_depth * std::sin(c.flow.slope) / (c.flow.s - 1.0);
    c.flow.validate();
  }
  if (!s.has("channel") && !(c.column.z_top > 2.0 * c.layers.height))
    throw InputError(s.sections.at("coupling").at("z_top").origin + ": coupling.z_top = " +
                     core::format_double(c.column.z_top) + " must exceed 2 x coupling.layer_height = " +
                     core::format_double(2.0 * c.layers.height) + " (the log region lies above the grains)");
  c.bed.layout = s.str("grains", "layout") == "periodic_3d" ? dem::Layout::periodic_3d : dem::Layout::quasi_2d;
  c.bed.length_x = s.real("grains", "length");
  c.bed.width_y = s.real("grains", "width");
  c.bed.n_grains = static_cast<std::size_t>(s.integer("grains", "count"));
  c.bed.polydispersity = s.real("grains", "polydispersity");
  c.bed.seed = static_cast<std::uint64_t>(s.integer("grains", "seed"));
  c.bed.max_time = s.real("grains", "relax_time");
  c.bed.rigid = s.str("grains", "bed") == "rigid";
  c.bed.stock = static_cast<std::size_t>(s.integer("grains", "stock"));
  // The rigid bed is part of the fluid's column (its phi and its drag at
  // rest) and of the measured phi(z), never of the flux.
  c.layers.fixed_in_feedback = c.bed.rigid;
  c.bed.contact = contact_model(s);
  c.bed.contact.validate();
  c.bed.steps_per_contact = static_cast<int>(s.integer("contact", "steps_per_contact"));
  c.bed.threads = c.threads;
  {
    // The fluid column starts coupling.start_depth below the bed surface and
    // needs grains there (paper: the column starts inside the bed). Even at
    // random close packing (phi = 0.64) the grains must make a bed at least
    // that thick, or the run would stop at its first fluid solve.
    const double w = c.bed.layout == dem::Layout::periodic_3d ? c.bed.width_y : 1.0;
    const double h = static_cast<double>(c.bed.n_grains) * (M_PI / 6.0) / (c.bed.length_x * w * 0.64);
    if (h < c.column.start_depth) {
      const auto need = static_cast<long long>(std::ceil(c.column.start_depth * c.bed.length_x * w * 0.64 / (M_PI / 6.0)));
      throw InputError(s.sections.at("grains").at("count").origin + ": grains.count = " +
                       std::to_string(c.bed.n_grains) + " makes a bed at most " + core::format_double(h) +
                       " d thick on grains.length = " + core::format_double(c.bed.length_x) +
                       " d, thinner than coupling.start_depth = " + core::format_double(c.column.start_depth) +
                       " d where the fluid column starts: use grains.count >= " + std::to_string(need) +
                       " or a smaller coupling.start_depth");
    }
  }
  c.diag.duration = c.duration;
  c.diag.sample_interval = s.real("transport", "sample_interval");
  c.diag.blocks = static_cast<int>(s.integer("transport", "blocks"));
  c.diag.batches = static_cast<int>(s.integer("transport", "batches"));
  c.diag.exchange_start = s.real("transport", "exchange_start");
  c.diag.log_z_min = s.real("transport", "log_z_min");
  c.diag.log_z_max = s.real("transport", "log_z_max");
  c.diag.fixed_volume = c.bed.rigid;
  c.start_from = s.str("transport", "start_from");
  c.end_checkpoint = s.boolean("transport", "end_checkpoint");
  c.target_rel_error = s.real("transport", "target_rel_error");
  {
    // the square wave of Theta (ThetaSquareWave): refused where it means nothing
    const auto& keys = s.sections.at("transport");
    // (by value: a resolved scene gives every key, at its default too)
    auto given = [&](const char* k) {
      return std::string(k) == "step_start" ? s.real("transport", k) != 0.0 : s.real("transport", k) != -1.0;
    };
    auto origin = [&](const char* k) { return keys.count(k) ? keys.at(k).origin : s.source; };
    ThetaSquareWave& w = c.theta_wave;
    w.base = c.flow.theta;
    w.other = s.real("transport", "theta_step");
    w.start = s.real("transport", "step_start");
    w.interval = s.real("transport", "step_interval");
    if (!w.on()) {
      for (const char* k : {"step_start", "step_interval"})
        if (given(k))
          throw InputError(origin(k) + ": transport." + k + " = " + core::format_double(s.real("transport", k)) +
                           " without transport.theta_step: give the other Shields number of the steps (theta_step > 0) "
                           "or remove " + k);
    } else {
      const std::string ts = origin("theta_step") + ": transport.theta_step = " + core::format_double(w.other);
      if (w.other == w.base)
        throw InputError(ts + " equals transport.theta: the steps would change nothing; give another Shields number");
      if (!(w.start < c.duration))
        throw InputError(origin("step_start") + ": transport.step_start = " + core::format_double(w.start) +
                         " is not before the end of the run (transport.duration = " + core::format_double(c.duration) +
                         "): no step would happen; lower step_start or raise duration");
      if (w.interval > 0.0 && !(w.interval >= c.diag.sample_interval))
        throw InputError(origin("step_interval") + ": transport.step_interval = " + core::format_double(w.interval) +
                         " is shorter than transport.sample_interval = " + core::format_double(c.diag.sample_interval) +
                         ": the switches fall on the samples, so a plateau lasts at least one sample interval");
      if (c.target_rel_error > 0)
        throw InputError(ts + " with transport.target_rel_error: a run under steps of Theta has no steady state to "
                              "stop in; remove one of them");
      if (s.has("channel"))
        throw InputError(ts + " with [channel]: the channel's Theta follows from its slope and water depth; steps of "
                              "Theta are for the boundary layer");
      if (s.has("inflow"))
        throw InputError(ts + " with [inflow]: the L_sat measurement runs at one Shields number; remove theta_step");
      c.diag.fluid_theta = w.base;  // the fluid profiles: the samples at transport.theta
    }
  }
  if (c.target_rel_error > 0) {
    const auto& keys = s.sections.at("transport");
    auto origin = [&](const char* k) { return keys.count(k) ? keys.at(k).origin : s.source; };
    const std::string list = s.str("transport", "target_quantities");
    std::string bad;
    std::size_t a = 0;
    while (a <= list.size()) {
      std::size_t b = list.find(',', a);
      if (b == std::string::npos) b = list.size();
      std::string name = list.substr(a, b - a);
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      const auto& ok = diagnostics::target_quantity_names();
      if (std::find(ok.begin(), ok.end(), name) == ok.end()) bad += (bad.empty() ? "'" : ", '") + name + "'";
      else if (std::find(c.target_quantities.begin(), c.target_quantities.end(), name) == c.target_quantities.end())
        c.target_quantities.push_back(name);
      a = b + 1;
    }
    if (!bad.empty())
      throw InputError(origin("target_quantities") + ": transport.target_quantities = \"" + list + "\" names " + bad +
                       ", not a time-series scalar of summary.json: use a comma-separated list of q_sat, n, u_bar, w2, "
                       "u_1d");
    const double mx = s.real("transport", "max_duration") > 0 ? s.real("transport", "max_duration") : c.duration;
    const double mn = s.real("transport", "min_duration") > 0 ? s.real("transport", "min_duration") : 0.2 * mx;
    if (mn > mx)
      throw InputError(origin("min_duration") + ": transport.min_duration = " + core::format_double(mn) +
                       " exceeds transport.max_duration = " + core::format_double(mx) +
                       " (the longest run; -1: transport.duration): lower min_duration or raise max_duration");
    c.duration = mx;
    c.min_duration = mn;
    // The time blocks of the profiles: `blocks` of them in min_duration, as
    // many more as fit max_duration, so that a run stopped early still has
    // the block scatter of the profile-derived error bars.
    const double block_len = mn / c.diag.blocks;
    const auto nb = static_cast<int>(std::ceil(mx / block_len * (1.0 - 1e-12)));
    c.diag.blocks = std::max(c.diag.blocks, nb);
    c.diag.duration = block_len * c.diag.blocks;
    // the exchange ensemble must be drawn before the earliest stop
    if (c.diag.exchange_start < 0) c.diag.exchange_start = 0.4 * mn;
  } else {
    for (const char* k : {"min_duration", "max_duration"})
      if (s.sections.at("transport").count(k) && s.real("transport", k) > 0)
        throw InputError(s.sections.at("transport").at(k).origin + ": transport." + k +
                         " applies only with transport.target_rel_error > 0 (a fixed run lasts transport.duration): "
                         "set target_rel_error or remove " + k);
  }
  return c;
}

void set_flow_summary(core::Summary& sum, const TransportCase& c, const dem::System& sys) {
  sum.set("s", c.flow.s);
  sum.set("theta", c.flow.theta);
  sum.set("Re", c.flow.re);
  sum.set("Re_star", c.flow.re_star());
  sum.set("u_star", c.flow.u_star());
  sum.set("nu", c.flow.nu());
  sum.set("grains", static_cast<long long>(sys.particles().mobile_count()));
  sum.set("length", c.bed.length_x);
}

MemoryEstimate transport_memory(const TransportCase& c, double node_cap) {
  MemoryEstimate m;
  const bool is3d = c.bed.layout == dem::Layout::periodic_3d;
  const double n = static_cast<double>(c.bed.n_grains + c.bed.stock);
  // the grains of the rough base too (one row per d of length and width)
  const double base = c.bed.length_x * (is3d ? c.bed.width_y : 1.0);
  m.grains = (n + base) * ((is3d ? 4000.0 : 2500.0) + 64.0 * c.threads);
  // The column mesh as CoupledColumn builds it (coupling/column.cpp), counted
  // without storing it, from z_surface = 0.
  const double lambda_b = fluid::penetration_length(0.6);
  const double dz_lin = c.column.dz_fraction * std::min(lambda_b, c.flow.nu_col());
  const double lin = c.column.start_depth + c.column.z_lin_above;
  double nodes = std::ceil(lin / dz_lin) + 1;
  bool capped = !(nodes < node_cap);
  if (!capped) {
    double z = c.column.z_lin_above, step = lin / (nodes - 1);
    const double top_layers = c.layers.height, z_top = c.column.z_top;
    if (c.column.growth == 1.0 && step <= c.layers.dz) {
      nodes += std::ceil((z_top - z) / step);  // (uniform: counted at once)
    } else {
      while (z < z_top && !capped) {
        step *= c.column.growth;
        if (z < top_layers) step = std::min(step, c.layers.dz);
        z += step;
        ++nodes;
        capped = !(nodes < node_cap);
      }
    }
  }
  m.nodes = nodes;
  m.nodes_capped = capped;
  m.column = nodes * 8.0 * (60.0 + 6.0 * c.diag.blocks);
  m.samples = c.duration / c.diag.sample_interval;
  m.series = m.samples * 400.0;
  const double layers = c.layers.height / c.layers.dz + c.column.start_depth / c.layers.dz + 64;
  m.fixed = 64e6 + layers * 8.0 * 8.0 * c.diag.blocks;
  // checkpoint: grains (records, lists, histories), column, series, layers
  const double ck = 16e6 + (n + base) * (is3d ? 6000.0 : 3000.0) + nodes * 8.0 * (40.0 + 6.0 * c.diag.blocks) +
                    m.samples * 2.0 * 6.0 * 8.0 + layers * 8.0 * 8.0 * c.diag.blocks;
  m.checkpoint_max = ck < 1.8e19 ? static_cast<std::uint64_t>(ck) : ~std::uint64_t{0};
  return m;
}

void check_transport_memory(const TransportCase& c) {
  const double avail = static_cast<double>(core::available_memory_bytes());
  if (!(avail > 0)) return;
  // (the mesh is counted only as far as the memory could hold it)
  const double cap = avail / (8.0 * (60.0 + 6.0 * c.diag.blocks)) + 2;
  const MemoryEstimate m = transport_memory(c, cap);
  if (m.total() <= avail) return;
  using core::format_bytes;
  std::string what = "the run needs about " + format_bytes(m.total()) + " of memory, more than the " +
                     format_bytes(avail) + " available (MemAvailable, cgroup limit or SEDRANS_MEMORY_BYTES): grains " +
                     format_bytes(m.grains) + " (grains.count = " + std::to_string(c.bed.n_grains) +
                     "), fluid column " + format_bytes(m.column) + " (" + core::format_double(std::round(m.nodes)) +
                     (m.nodes_capped ? " or more" : "") +
                     " mesh nodes: coupling.z_top, coupling.growth, coupling.dz_fraction), time series " +
                     format_bytes(m.series) + " (" + core::format_double(std::round(m.samples)) +
                     " samples: transport.duration / transport.sample_interval); ";
  // the keys of the largest share first
  if (m.grains >= m.column && m.grains >= m.series) what += "lower grains.count";
  else if (m.column >= m.series) what += "lower coupling.z_top, raise coupling.growth or coupling.dz_fraction";
  else what += "shorten transport.duration or raise transport.sample_interval";
  throw InputError(what);
}

PreparedBed prepare_transport_bed(const TransportCase& c) {
  const auto t0 = std::chrono::steady_clock::now();
  dem::BedReport rep;
  // (the engine's message names its own field; a scene user sets grains.relax_time)
  auto bed = [&] {
    try {
      return dem::prepare_bed(c.bed, &rep);
    } catch (const NumericalError& e) {
      std::string m = e.what();
      const auto cut = m.find("; the bed needs");
      if (cut != std::string::npos) m.resize(cut);
      throw NumericalError(m + "; raise grains.relax_time (now " + core::format_double(c.bed.max_time) +
                           " sqrt(d/g)) so that the bed can come to rest before the flow starts");
    }
  };
  PreparedBed b{bed(), {}, rep, 0};
  b.sys.set_threads(c.threads);
  b.sys.set_sort_interval(c.sort_interval);
  // (before the stock: the surface of a rigid bed is that of its frozen
  // grains, the heights of the transport layer count from it)
  b.phi0 = dem::measure_phi_profile(b.sys, 0.1);
  if (c.bed.rigid) {
    try {
      const dem::BedReport stock = dem::make_rigid(b.sys, c.bed);
      b.report.settle_time += stock.settle_time;
      b.report.steps += stock.steps;
      b.report.fixed_grains = stock.fixed_grains;
    } catch (const NumericalError& e) {
      throw NumericalError(std::string(e.what()) + " (the stock of grains.bed = \"rigid\": raise grains.relax_time)");
    }
  }
  if (c.flow.slope > 0.0) b.sys.set_gravity(channel_gravity(c.flow.slope));
  b.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

}  // namespace sedrans::scene
