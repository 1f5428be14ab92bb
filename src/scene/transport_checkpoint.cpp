#include "scene/transport_checkpoint.hpp"

#include <cmath>
#include <filesystem>

#include "core/errors.hpp"
#include "dem/bed.hpp"

namespace sedrans::scene {

std::uint64_t scene_hash(const Scene& s) {
  std::string canon;
  for (const auto& [sec, keys] : s.sections)
    for (const auto& [key, v] : keys) {
      const SectionSpec* spec = find_section(sec);
      const KeySpec* k = spec ? spec->find(key) : nullptr;
      if (k && !k->hashed_at_default && (v.origin == "default" || (!k->form_key && v.literal() == k->default_value)))
        continue;  // (KeySpec::hashed_at_default)
      canon += sec + "." + key + " = " + v.literal() + "\n";
    }
  return core::fnv1a64(canon);
}

std::string transport_checkpoint(std::uint64_t hash, const TransportRunState& st, const coupling::CoupledSolver& solver,
                                 const diagnostics::TransportDiagnostics& diag) {
  core::CheckpointWriter w;
  w.begin_section("runner");
  w.put("source", st.source);
  w.put("steps_done", static_cast<std::int64_t>(st.steps_done));
  w.put("steps_total", static_cast<std::int64_t>(st.steps_total));
  w.put("z_surface", st.z_surface);
  w.put("phi_b", st.phi_b);
  w.put("bed_relax_time", st.bed_relax_time);
  w.put("bed_wall_s", st.bed_wall_s);
  w.put("kicked", static_cast<std::int64_t>(st.kicked));
  w.put("z_min", st.z_min);
  w.put("t_start", st.t_start);
  w.put("next_vtk", st.next_vtk);
  w.put("vtk_index", static_cast<std::int64_t>(st.vtk_index));
  w.end_section();
  solver.system().save(w);
  solver.save(w);
  diag.save(w);
  return w.finish(hash);
}

RestoredTransport restore_transport(const TransportCase& c, core::CheckpointReader& r) {
  RestoredTransport out;
  TransportRunState& st = out.state;
  r.begin_section("runner");
  st.source = r.get_string("source");
  st.steps_done = r.get<std::int64_t>("steps_done");
  st.steps_total = r.get<std::int64_t>("steps_total");
  st.z_surface = r.get<double>("z_surface");
  st.phi_b = r.get<double>("phi_b");
  st.bed_relax_time = r.get<double>("bed_relax_time");
  st.bed_wall_s = r.get<double>("bed_wall_s");
  st.kicked = r.get<std::int64_t>("kicked");
  st.z_min = r.get<double>("z_min");
  st.t_start = r.get<double>("t_start");
  st.next_vtk = r.get<double>("next_vtk");
  st.vtk_index = r.get<std::int64_t>("vtk_index");
  if (st.steps_done < 1 || st.steps_done > st.steps_total)
    r.fail("steps done " + std::to_string(st.steps_done) + " of " + std::to_string(st.steps_total) + " (out of range)");
  if (!(st.phi_b > 0.0 && st.phi_b < 1.0) || !std::isfinite(st.z_surface) || !std::isfinite(st.z_min) ||
      !std::isfinite(st.t_start) || !std::isfinite(st.next_vtk) || st.vtk_index < 0 || st.vtk_index > 99999 ||
      st.kicked < 0)
    r.fail("runner state out of range (phi_b " + std::to_string(st.phi_b) + ", z_surface " + std::to_string(st.z_surface) +
           ", vtk index " + std::to_string(st.vtk_index) + ")");
  r.end_section();
  out.sys = std::make_unique<dem::System>(dem::bed_system(c.bed));
  // The channel's tilt before load(), not after: set_gravity marks the
  // forces stale, and after load() that would discard the checkpoint's
  // ready flag, so the first resumed step would rebuild the neighbour list
  // and recompute the forces (other sums, other round-off) where the
  // uninterrupted run steps on with its list and forces (which were
  // computed under the tilted gravity).
  if (c.flow.slope > 0.0) out.sys->set_gravity(channel_gravity(c.flow.slope));
  out.sys->load(r);
  const long long total = std::llround(c.duration / out.sys->dt());
  if (st.steps_total != total)
    r.fail("scene mismatch: the checkpoint's run has " + std::to_string(st.steps_total) + " steps, the scene's " +
           std::to_string(total));
  // the Theta in force at the saved step (transport.theta_step; load() checks it)
  coupling::FlowParams flow = c.flow;
  flow.theta = c.theta_wave.after(st.steps_done, out.sys->dt(), sample_steps(c, *out.sys));
  out.solver = std::make_unique<coupling::CoupledSolver>(*out.sys, flow, c.column, c.layers, c.schedule, st.z_surface);
  out.solver->set_fluctuations(c.fluctuations);
  out.solver->set_grain_wall_friction(c.grain_walls);
  out.solver->load(r);
  out.diag = std::make_unique<diagnostics::TransportDiagnostics>(*out.solver, c.diag, st.phi_b);
  out.diag->load(r, *out.solver);
  r.expect_end();
  return out;
}

ContinuationStart continuation_start(const TransportCase& c) {
  ContinuationStart out;
  std::filesystem::path f = c.start_from;
  if (std::filesystem::is_directory(f)) f /= "checkpoint.bin";
  out.file = f.string();
  if (!std::filesystem::exists(f))
    throw InputError("transport.start_from = \"" + c.start_from + "\": " + f.string() +
                     " does not exist (a run writes its final state with transport.end_checkpoint = true)");
  core::CheckpointExpect ex;
  ex.check_scene = false;  // another Theta or s: a different scene by design
  ex.max_bytes = transport_memory(c).checkpoint_max;
  auto r = core::CheckpointReader::from_file(f, ex);
  r.begin_section("runner");
  (void)r.get_string("source");
  (void)r.get<std::int64_t>("steps_done");
  (void)r.get<std::int64_t>("steps_total");
  out.z_surface = r.get<double>("z_surface");
  out.phi_b = r.get<double>("phi_b");
  out.bed_relax_time = r.get<double>("bed_relax_time");
  (void)r.get<double>("bed_wall_s");
  (void)r.get<std::int64_t>("kicked");
  out.z_min = r.get<double>("z_min");
  (void)r.get<double>("t_start");
  (void)r.get<double>("next_vtk");
  (void)r.get<std::int64_t>("vtk_index");
  if (!(out.phi_b > 0.0 && out.phi_b < 1.0) || !std::isfinite(out.z_surface) || !std::isfinite(out.z_min))
    r.fail("runner state out of range (phi_b " + std::to_string(out.phi_b) + ", z_surface " +
           std::to_string(out.z_surface) + ")");
  r.end_section();
  out.sys = std::make_unique<dem::System>(dem::bed_system(c.bed));
  out.sys->load(r);  // refuses another box, layout or time step by name
  // gravity is the scene's, not the checkpoint's (a channel's tilt)
  if (c.flow.slope > 0.0) out.sys->set_gravity(channel_gravity(c.flow.slope));
  // (the coupled solver and diagnostics sections are not needed)
  return out;
}

}  // namespace sedrans::scene
