// Checkpoint of dem::System (declared in system.hpp; format: core/checkpoint.hpp).
// Everything a step reads is saved as it lies in memory: the particle arrays
// (load[] too: when the forces are current the next step starts from them),
// the neighbour list exactly (its order fixes the order of the force sums,
// so a rebuilt list would give a different, if equally valid, trajectory),
// the floor history, time, step count and the ready flag, and the inner
// level with its build schedule (a threaded pass's work units follow it).
// The per-thread force buffers and the work units (System::RowSplit, a
// function of the inner list and the unit count) are scratch and are not
// saved.
#include <cmath>
#include <string>

#include "core/checkpoint.hpp"
#include "dem/system.hpp"

namespace sedrans::dem {

void System::save(core::CheckpointWriter& w) const {
  finish_kick();  // velocities at the full step
  w.begin_section("dem");
  w.put("layout", static_cast<std::uint8_t>(dom_.is_3d() ? 1 : 0));
  w.put("length_x", dom_.length_x);
  w.put("width_y", dom_.width_y);
  w.put("dt", dt_);
  w.put("skin", nl_.skin);
  w.put("pos", p_.pos);
  w.put("mot", p_.mot);
  w.put("load", p_.load);
  w.put("mass", p_.mass);
  w.put("fixed", p_.fixed);
  w.put("tag", p_.tag);
  w.put("nl_hist_dim", static_cast<std::int64_t>(nl_.hist_dim));
  w.put("nl_start", nl_.start);
  w.put("nl_nbr", nl_.nbr);
  {
    std::vector<double> hist;  // (the passes keep the history in inner order)
    nl_.synced_hist(hist);
    w.put("nl_hist", hist);
  }
  w.put("nl_x0", nl_.x0);
  w.put("nl_y0", nl_.y0);
  w.put("nl_z0", nl_.z0);
  w.put("nl_inv_s2", nl_.inv_s2);
  w.put("nl_builds", static_cast<std::int64_t>(nl_.builds));
  // The inner level and its schedule (format 5): a threaded pass cuts its
  // work units at equal numbers of inner entries, so a resume that built the
  // inner list again (other entries, other build steps) summed the forces of
  // 2 or more threads in another order than the run it continued.
  const bool has_inner = nl_.istart.size() == p_.size() + 1 && !nl_.start.empty();
  w.put("nl_has_inner", has_inner);
  w.put("nl_inner_ik", has_inner ? nl_.ik : std::vector<std::uint32_t>{});
  const std::vector<double> none;
  w.put("nl_xi0", has_inner ? nl_.xi0 : none);
  w.put("nl_yi0", has_inner ? nl_.yi0 : none);
  w.put("nl_zi0", has_inner ? nl_.zi0 : none);
  w.put("nl_inv_q2", has_inner ? nl_.inv_q2 : none);
  w.put("nl_s_out", has_inner ? nl_.s_out : none);
  w.put("nl_inner_builds", static_cast<std::int64_t>(nl_.inner_builds));
  w.put("nl_inner_active", nl_.inner_active);
  w.put("nl_inner_stale", nl_.inner_stale);
  w.put("last_inner_step", static_cast<std::int64_t>(last_inner_step_));
  w.put("inner_off_builds", static_cast<std::int64_t>(inner_off_builds_));
  w.put("floor_hist", floor_hist_);
  w.put("time", time_);
  w.put("step", static_cast<std::int64_t>(step_));
  w.put("ready", ready_);
  w.put("sort_interval", static_cast<std::int64_t>(sort_interval_));
  w.put("last_sort_step", static_cast<std::int64_t>(last_sort_step_));
  w.put("sorts", static_cast<std::int64_t>(sorts_));
  w.end_section();
}

namespace {
template <class T>
bool all_finite(const std::vector<T>& v) {
  for (const auto& x : v) {
    const double* d = reinterpret_cast<const double*>(&x);
    for (std::size_t k = 0; k < sizeof(T) / sizeof(double); ++k)
      if (!std::isfinite(d[k])) return false;
  }
  return true;
}
}  // namespace

void System::load(core::CheckpointReader& r) {
  r.begin_section("dem");
  auto mismatch = [&](const std::string& what, double got, double want) {
    r.fail("scene mismatch: " + what + " = " + std::to_string(got) + " in the checkpoint, " + std::to_string(want) +
           " in the scene");
  };
  const auto layout = r.get<std::uint8_t>("layout");
  if (layout != (dom_.is_3d() ? 1 : 0)) mismatch("layout (1: periodic_3d)", layout, dom_.is_3d() ? 1 : 0);
  if (const double v = r.get<double>("length_x"); v != dom_.length_x) mismatch("grains.length", v, dom_.length_x);
  if (const double v = r.get<double>("width_y"); v != dom_.width_y) mismatch("grains.width", v, dom_.width_y);
  if (const double v = r.get<double>("dt"); v != dt_) mismatch("DEM time step", v, dt_);
  if (const double v = r.get<double>("skin"); v != nl_.skin) mismatch("neighbour skin", v, nl_.skin);
  Particles p;
  p.pos = r.get_vector<PosRad>("pos");
  const std::size_t n = p.pos.size();
  if (n > Particles::max_grains)
    r.fail(std::to_string(n) + " grains (allowed: at most " + std::to_string(Particles::max_grains) + ")");
  p.mot = r.get_vector<Motion>("mot", n);
  p.load = r.get_vector<Load>("load", n);
  p.mass = r.get_vector<double>("mass", n);
  p.fixed = r.get_vector<std::uint8_t>("fixed", n);
  p.tag = r.get_vector<std::uint32_t>("tag", n);
  if (!all_finite(p.pos) || !all_finite(p.mot) || !all_finite(p.load) || !all_finite(p.mass))
    r.fail("a grain has a non-finite position, velocity, force or mass (a checkpoint is only written from a healthy state)");
  for (std::size_t i = 0; i < n; ++i)
    if (!(p.pos[i].r > 0.0) || p.tag[i] >= n)
      r.fail("grain " + std::to_string(i) + " has radius " + std::to_string(p.pos[i].r) + " and tag " +
             std::to_string(p.tag[i]) + " (allowed r > 0, tag < " + std::to_string(n) + ")");
  NeighborList nl;
  nl.skin = nl_.skin;
  const auto hd = r.get<std::int64_t>("nl_hist_dim");
  if (hd != (dom_.is_3d() ? 3 : 1)) r.fail("neighbour list history dimension " + std::to_string(hd) + " does not fit the layout");
  nl.hist_dim = static_cast<int>(hd);
  nl.start = r.get_vector<std::uint32_t>("nl_start");
  if (!nl.start.empty() && nl.start.size() != n + 1)
    r.fail("neighbour list has " + std::to_string(nl.start.size()) + " row starts for " + std::to_string(n) + " grains");
  nl.nbr = r.get_vector<std::uint32_t>("nl_nbr");
  if (!nl.start.empty()) {
    if (nl.start.front() != 0 || nl.start.back() != nl.nbr.size())
      r.fail("neighbour list rows do not cover its " + std::to_string(nl.nbr.size()) + " entries");
    for (std::size_t i = 0; i < n; ++i)  // all rows first: a later row must not be read past the list
      if (nl.start[i + 1] < nl.start[i]) r.fail("neighbour list row " + std::to_string(i) + " has a negative length");
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t k = nl.start[i]; k < nl.start[i + 1]; ++k)
        if (nl.nbr[k] <= i || nl.nbr[k] >= n)
          r.fail("neighbour list entry " + std::to_string(k) + " of grain " + std::to_string(i) + " names grain " +
                 std::to_string(nl.nbr[k]) + " (allowed " + std::to_string(i + 1) + ".." + std::to_string(n - 1) + ")");
    }
  } else if (!nl.nbr.empty()) {
    r.fail("neighbour list has entries but no rows");
  }
  nl.hist = r.get_vector<double>("nl_hist", nl.nbr.size() * static_cast<std::size_t>(nl.hist_dim));
  const std::size_t nx0 = nl.start.empty() ? 0 : n;
  nl.x0 = r.get_vector<double>("nl_x0", nx0);
  nl.y0 = r.get_vector<double>("nl_y0", nx0);
  nl.z0 = r.get_vector<double>("nl_z0", nx0);
  nl.inv_s2 = r.get_vector<double>("nl_inv_s2", nx0);
  for (std::size_t i = 0; i < nl.inv_s2.size(); ++i)
    if (!(nl.inv_s2[i] > 0.0) || !std::isfinite(nl.inv_s2[i]))
      r.fail("neighbour skin of grain " + std::to_string(i) + " is not positive and finite");
  nl.fast_time = nl_.fast_time;
  nl.max_skin = nl_.max_skin;
  nl.inner_skin = nl_.inner_skin;
  nl.inner_time = nl_.inner_time;
  nl.builds = static_cast<long>(r.get<std::int64_t>("nl_builds"));
  const bool has_inner = r.get_flag("nl_has_inner");
  if (has_inner && nl.start.empty()) r.fail("inner neighbour list without an outer one");
  const std::size_t ni = has_inner ? n : 0;
  const auto ik = r.get_vector<std::uint32_t>("nl_inner_ik");
  auto xi0 = r.get_vector<double>("nl_xi0", ni);
  auto yi0 = r.get_vector<double>("nl_yi0", ni);
  auto zi0 = r.get_vector<double>("nl_zi0", ni);
  auto iq2 = r.get_vector<double>("nl_inv_q2", ni);
  auto s_out = r.get_vector<double>("nl_s_out", ni);
  if (!has_inner && !ik.empty()) r.fail("inner neighbour list entries without an inner level");
  const auto inner_builds = r.get<std::int64_t>("nl_inner_builds");
  nl.inner_active = r.get_flag("nl_inner_active");
  const bool inner_stale = r.get_flag("nl_inner_stale");
  const auto last_inner = r.get<std::int64_t>("last_inner_step");
  const auto off_builds = r.get<std::int64_t>("inner_off_builds");
  if (inner_builds < 0 || last_inner < 0 || off_builds < 0 || off_builds > inner_retry_builds)
    r.fail("inner-list state (builds " + std::to_string(inner_builds) + ", last at step " + std::to_string(last_inner) +
           ", off for " + std::to_string(off_builds) + " builds) out of range");
  nl.inner_builds = static_cast<long>(inner_builds);
  auto fh = r.get_vector<double>("floor_hist", 2 * n);
  const double t = r.get<double>("time");
  const auto st = r.get<std::int64_t>("step");
  const bool ready = r.get_flag("ready");
  const auto sort_interval = r.get<std::int64_t>("sort_interval");
  const auto last_sort = r.get<std::int64_t>("last_sort_step");
  const auto sorts = r.get<std::int64_t>("sorts");
  if (sort_interval < 0 || last_sort < 0 || last_sort > st || sorts < 0)
    r.fail("spatial-sort state (interval " + std::to_string(sort_interval) + ", last at step " +
           std::to_string(last_sort) + ", count " + std::to_string(sorts) + ") out of range");
  if (!std::isfinite(t) || st < 0) r.fail("time " + std::to_string(t) + " or step " + std::to_string(st) + " out of range");
  if (ready && nl.start.empty() && n > 0) r.fail("forces marked current but no neighbour list");
  if (last_inner > st) r.fail("last inner-list build at step " + std::to_string(last_inner) + " after step " + std::to_string(st));
  if (has_inner) {
    if (!all_finite(xi0) || !all_finite(yi0) || !all_finite(zi0) || !all_finite(iq2) ||
        !nl.restore_inner(ik, std::move(xi0), std::move(yi0), std::move(zi0), std::move(iq2), std::move(s_out)))
      r.fail("inner neighbour list (" + std::to_string(ik.size()) + " entries) does not fit the outer list of " +
             std::to_string(nl.nbr.size()) + " entries, or its skins are not positive and finite");
    nl.inner_stale = inner_stale;
  }
  r.end_section();
  p_ = std::move(p);
  count_fixed();
  nl_ = std::move(nl);
  split_ = RowSplit{};
  floor_hist_ = std::move(fh);
  time_ = t;
  step_ = static_cast<long>(st);
  ready_ = ready;
  kick_pending_ = false;  // the saved velocities are at the full step
  sort_interval_ = static_cast<long>(sort_interval);
  last_sort_step_ = static_cast<long>(last_sort);
  sorts_ = static_cast<long>(sorts);
  last_inner_step_ = static_cast<long>(last_inner);
  inner_off_builds_ = static_cast<int>(off_builds);
  // Without a saved inner level (no outer list yet) it is built here from
  // the outer list (rebuild_inner_level: marked stale where that does not fit it).
  if (!has_inner) rebuild_inner_level();
}

}  // namespace sedrans::dem
