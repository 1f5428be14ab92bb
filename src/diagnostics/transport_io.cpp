// Checkpoint of the transport diagnostics (declared in transport.hpp;
// format: core/checkpoint.hpp): every accumulator, so that a resumed run
// writes the same tables as an uninterrupted one. The spec, grid and block
// length come from the scene and are compared, not restored.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/checkpoint.hpp"
#include "diagnostics/transport.hpp"

namespace sedrans::diagnostics {

void TransportDiagnostics::save(core::CheckpointWriter& w) const {
  w.begin_section("transport_diagnostics");
  w.put("phi_b0", phi_b0_);
  w.put("area", area_);
  w.put("t0", t0_);
  w.put("block_len", block_len_);
  w.put("exchange_start", spec_.exchange_start);
  w.put("blocks", static_cast<std::uint64_t>(blocks_.size()));
  for (const auto& b : blocks_) {
    w.put("samples", static_cast<std::int64_t>(b.samples));
    if (spec_.fluid_theta > 0.0) w.put("fluid_samples", static_cast<std::int64_t>(b.fluid_samples));
    for (const auto* v : {&b.vol, &b.flux, &b.u2v, &b.w2v, &b.u, &b.l, &b.tau, &b.visc, &b.turb, &b.taup})
      w.put("sum", *v);
  }
  w.put("t", t_);
  w.put("q", q_);
  w.put("n", n_);
  w.put("u_bar", ub_);
  w.put("w2", w2_);
  w.put("u1", u1_);
  w.put("ens_set", ens_set_);
  w.put("t_e", t_e_);
  w.put("in_ensemble", in_e_);
  w.put("ens_t", et_);
  w.put("ens_n", ent_);
  w.put("ens_size", static_cast<std::uint64_t>(ens_size_));
  w.end_section();
}

void TransportDiagnostics::load(core::CheckpointReader& r, const coupling::CoupledSolver& solver) {
  r.begin_section("transport_diagnostics");
  const double phi_b0 = r.get<double>("phi_b0"), area = r.get<double>("area"), t0 = r.get<double>("t0");
  const double block_len = r.get<double>("block_len"), t_ex = r.get<double>("exchange_start");
  if (phi_b0 != phi_b0_ || area != area_ || block_len != block_len_ || t_ex != spec_.exchange_start)
    r.fail("scene mismatch: diagnostics (phi_b " + std::to_string(phi_b0) + ", area " + std::to_string(area) +
           ", block length " + std::to_string(block_len) + ", t_E " + std::to_string(t_ex) + ") differ from the scene's");
  if (!std::isfinite(t0)) r.fail("non-finite diagnostics start time");
  const auto nb = r.get<std::uint64_t>("blocks");
  if (nb != blocks_.size())
    r.fail("scene mismatch: " + std::to_string(nb) + " time blocks, the scene has " + std::to_string(blocks_.size()));
  std::vector<Block> blocks(blocks_.size());
  const std::size_t nl = blocks_.front().vol.size(), nm = blocks_.front().u.size();
  for (auto& b : blocks) {
    const auto s = r.get<std::int64_t>("samples");
    if (s < 0) r.fail("negative block sample count");
    b.samples = static_cast<long>(s);
    b.fluid_samples = b.samples;
    if (spec_.fluid_theta > 0.0) {
      const auto fs = r.get<std::int64_t>("fluid_samples");
      if (fs < 0 || fs > s) r.fail("block fluid sample count out of range");
      b.fluid_samples = static_cast<long>(fs);
    }
    for (auto* v : {&b.vol, &b.flux, &b.u2v, &b.w2v}) *v = r.get_vector<double>("sum", nl);
    for (auto* v : {&b.u, &b.l, &b.tau, &b.visc, &b.turb, &b.taup}) *v = r.get_vector<double>("sum", nm);
  }
  auto t = r.get_vector<double>("t");
  const std::size_t ns = t.size();
  auto q = r.get_vector<double>("q", ns), n = r.get_vector<double>("n", ns), ub = r.get_vector<double>("u_bar", ns),
       w2 = r.get_vector<double>("w2", ns), u1 = r.get_vector<double>("u1", ns);
  const bool ens_set = r.get_flag("ens_set");
  const double t_e = r.get<double>("t_e");
  auto in_e = r.get_vector<std::uint8_t>("in_ensemble");
  auto et = r.get_vector<double>("ens_t");
  auto ent = r.get_vector<double>("ens_n", et.size());
  const auto ens_size = r.get<std::uint64_t>("ens_size");
  std::uint64_t members = 0;
  for (auto x : in_e) {
    if (x > 1) r.fail("exchange ensemble flag " + std::to_string(x) + " (allowed 0 or 1)");
    members += x;
  }
  if (members != ens_size || (!ens_set && (!in_e.empty() || !et.empty())))
    r.fail("exchange ensemble of " + std::to_string(ens_size) + " grains does not match its " + std::to_string(members) +
           " flags");
  if (ens_set) {
    std::uint32_t mt = 0;
    for (auto tg : solver.system().particles().tag) mt = std::max(mt, tg);
    if (in_e.size() != static_cast<std::size_t>(mt) + 1)
      r.fail("exchange ensemble flags for " + std::to_string(in_e.size()) + " grains, the system has " +
             std::to_string(static_cast<std::size_t>(mt) + 1));
  }
  r.end_section();
  blocks_ = std::move(blocks);
  t0_ = t0;
  t_ = std::move(t); q_ = std::move(q); n_ = std::move(n); ub_ = std::move(ub); w2_ = std::move(w2); u1_ = std::move(u1);
  ens_set_ = ens_set;
  t_e_ = t_e;
  in_e_ = std::move(in_e);
  et_ = std::move(et);
  ent_ = std::move(ent);
  ens_size_ = static_cast<std::size_t>(ens_size);
}

}  // namespace sedrans::diagnostics
