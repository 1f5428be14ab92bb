#include "diagnostics/transport.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

#include "core/errors.hpp"
#include "coupling/dem_access.hpp"
#include "models/fits.hpp"

#include <gsl/gsl_cdf.h>

namespace sedrans::diagnostics {

namespace {

// Batch means of x[from..]: the steadiness tests of detect_steady (their
// critical values are those of the batches' degrees of freedom).
Estimate from_batches(const std::vector<double>& x, std::size_t from, int batches) {
  std::span<const double> s(x.data() + from, x.size() - from);
  if (s.size() < static_cast<std::size_t>(2 * batches)) {
    Estimate e;
    if (!s.empty()) e.value = std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(s.size());
    e.error = NAN;
    return e;
  }
  const auto b = models::batch_means(s, static_cast<std::size_t>(batches));
  Estimate e;
  e.value = b.mean;
  e.error = b.std_error;
  return e;
}

Estimate mean_err(const std::vector<double>& v) {
  Estimate e;
  if (v.empty()) return e;
  const double n = static_cast<double>(v.size());
  e.value = std::accumulate(v.begin(), v.end(), 0.0) / n;
  if (v.size() < 2) { e.error = NAN; return e; }
  double ss = 0;
  for (double x : v) ss += (x - e.value) * (x - e.value);
  e.error = std::sqrt(ss / (n - 1.0) / n);
  return e;
}

// Height where phi falls through phi_b/2, scanning down from the top.
double surface_of(const std::vector<double>& zc, const std::vector<double>& phi, double phi_b) {
  const double lv = 0.5 * phi_b;
  for (std::size_t k = phi.size() - 1; k > 0; --k)
    if (phi[k - 1] >= lv && phi[k] < lv) return zc[k - 1] + (phi[k - 1] - lv) / (phi[k - 1] - phi[k]) * (zc[k] - zc[k - 1]);
  return zc.front();
}

// The steady part starts at least this many tau_int after the flow starts.
constexpr double kTransientTauInt = 4.0;

}  // namespace

Estimate steady_estimate(const std::vector<double>& t, const std::vector<double>& x, std::size_t from, int batches) {
  std::span<const double> s(x.data() + from, x.size() - from);
  Estimate e;
  if (s.size() < static_cast<std::size_t>(2 * batches) || s.size() < 4) {
    if (!s.empty()) e.value = std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(s.size());
    e.error = NAN;
    return e;
  }
  const auto a = models::autocorrelation_mean(s);
  const double dt = (t[x.size() - 1] - t[from]) / static_cast<double>(s.size() - 1);
  e.value = a.mean;
  e.error = a.std_error;
  e.tau_int = a.tau_int * dt;
  e.n_eff = a.n_eff;
  e.dof = a.dof;
  e.window_found = a.window_found;
  e.error_batch_means = models::batch_means(s, static_cast<std::size_t>(batches)).std_error;
  return e;
}

TransportDiagnostics::TransportDiagnostics(const coupling::CoupledSolver& s, const TransportSpec& spec, double phi_b0)
    : spec_(spec), phi_b0_(phi_b0), area_(s.area()), t0_(s.system().time()), grid_(s.feedback().grid()) {
  if (s.segments() > 1)
    throw InputError("transport diagnostics: the profiles are horizontal averages of one fluid column; this solver has " +
                     std::to_string(s.segments()) + " segments (LayerSpec::segments = 1 is required)");
  if (!(spec.duration > 0.0) || !(spec.sample_interval > 0.0) || spec.blocks < 2 || spec.batches < 2)
    throw InputError("transport diagnostics: duration > 0, sample_interval > 0, blocks >= 2, batches >= 2 required");
  block_len_ = spec.duration / spec.blocks;
  blocks_.resize(static_cast<std::size_t>(spec.blocks));
  const std::size_t nl = grid_.n;
  std::size_t nm = s.column().mesh().size();
  if (spec_.fluid_theta > 0.0 && s.flow().theta != spec_.fluid_theta) {
    // (a run resumed under the other Theta of its steps: the fluid sums are on the mesh of fluid_theta)
    coupling::FlowParams f = s.flow();
    f.theta = spec_.fluid_theta;
    nm = coupling::CoupledColumn(f, s.column().spec(), s.z_surface(), grid_).mesh().size();
  }
  for (auto& b : blocks_) {
    for (auto* v : {&b.vol, &b.flux, &b.u2v, &b.w2v}) v->assign(nl, 0.0);
    for (auto* v : {&b.u, &b.l, &b.tau, &b.visc, &b.turb, &b.taup}) v->assign(nm, 0.0);
  }
  if (spec_.exchange_start < 0.0) spec_.exchange_start = 0.4 * spec.duration;
}

void TransportDiagnostics::sample(const coupling::CoupledSolver& s) {
  const auto& p = s.system().particles();
  const double t = s.system().time() - t0_;
  auto bi = static_cast<long>(t / block_len_);
  bi = std::clamp(bi, 0L, static_cast<long>(blocks_.size()) - 1);
  Block& B = blocks_[static_cast<std::size_t>(bi)];
  double su = 0, su2 = 0, sw2 = 0;
  const double norm_theta = 1.0 / phi_b0_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = coupling::dem_access::grain(p, i);
    if (!g.mobile) {
      if (spec_.fixed_volume) {
        const double d = 2.0 * g.r, V = M_PI / 6.0 * d * d * d;
        coupling::for_each_slice(grid_, g.z, g.r, [&](std::size_t k, double w) { B.vol[k] += V * w; });
      }
      continue;
    }
    const double d = 2.0 * g.r, v = d * d * d;
    su += v * g.vx;
    su2 += v * g.vx * g.vx;
    sw2 += v * g.vx * g.vz * g.vz;
    const double V = M_PI / 6.0 * v;
    coupling::for_each_slice(grid_, g.z, g.r, [&](std::size_t k, double w) {
      B.vol[k] += V * w;
      B.flux[k] += V * w * g.vx * norm_theta;
      B.u2v[k] += V * w * g.vx * g.vx;
      B.w2v[k] += V * w * g.vz * g.vz;
    });
  }
  t_.push_back(t);
  q_.push_back(M_PI / 6.0 * su / (area_ * phi_b0_));
  n_.push_back(su2 > 0 ? su * su / (area_ * su2) : 0.0);
  ub_.push_back(su != 0 ? su2 / su : 0.0);
  w2_.push_back(su != 0 ? sw2 / su : 0.0);
  u1_.push_back(s.fluid_u(s.z_surface() + 1.0) / s.flow().u_star());
  // fluid (under steps of Theta only at spec_.fluid_theta, on its mesh)
  if (!(spec_.fluid_theta > 0.0) || s.flow().theta == spec_.fluid_theta) {
    const auto& f = s.fluid();
    const auto taup = s.column().grain_stress(s.averaged_feedback());
    const double nu = s.column().nu();
    for (std::size_t j = 0; j < f.z.size(); ++j) {
      B.u[j] += f.u[j];
      B.l[j] += f.l[j];
      B.tau[j] += f.tau[j];
      B.visc[j] += nu * f.dudz[j];
      B.turb[j] += f.l[j] * f.l[j] * std::fabs(f.dudz[j]) * f.dudz[j];
      B.taup[j] += taup[j];
    }
    ++B.fluid_samples;
  }
  ++B.samples;
  // exchange ensemble (figExt)
  if (!ens_set_ && t >= spec_.exchange_start) {
    ens_set_ = true;
    t_e_ = t;
    std::uint32_t mt = 0;
    for (auto tg : p.tag) mt = std::max(mt, tg);
    in_e_.assign(static_cast<std::size_t>(mt) + 1, 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto g = coupling::dem_access::grain(p, i);
      if (g.mobile && g.vx > spec_.exchange_speed) { in_e_[p.tag[i]] = 1; ++ens_size_; }
    }
  }
  if (ens_set_ && ens_size_ > 0) {
    double a = 0, b = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!in_e_[p.tag[i]]) continue;
      const double u = coupling::dem_access::grain(p, i).vx;
      a += u;
      b += u * u;
    }
    et_.push_back(t - t_e_);
    ent_.push_back(b > 0 ? a * a / (area_ * b) : 0.0);
  }
}

SteadyState detect_steady(const std::vector<double>& t, const std::vector<double>& x1, const std::vector<double>& x2,
                          int batches, double alpha) {
  SteadyState out;
  const std::size_t ns = t.size();
  out.from = ns / 2;
  if (ns < 8 || x1.size() != ns || x2.size() != ns || batches < 4) return out;
  const double T = t.back();
  const int hb = std::max(2, batches / 2);  // batches per half
  const double a = 0.5 * alpha / 6.0;       // two-sided, six tests
  const double crit_halves = gsl_cdf_tdist_Qinv(a, 2.0 * (hb - 1));
  const double crit_trend = gsl_cdf_tdist_Qinv(a, static_cast<double>(batches - 2));
  // the flow is switched on at t = 0, so at least the first tenth is a transient
  for (int c = 1; c <= 6; ++c) {
    const double ts = 0.1 * c * T;
    const auto i0 = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), ts) - t.begin());
    const std::size_t m = i0 + (ns - i0) / 2;
    auto half = [&](const std::vector<double>& x, std::size_t lo, std::size_t hi) {
      std::vector<double> v(x.begin() + static_cast<long>(lo), x.begin() + static_cast<long>(hi));
      return from_batches(v, 0, hb);
    };
    bool ok = true;
    for (const auto* x : {&x1, &x2}) {
      const auto e1 = half(*x, i0, m), e2 = half(*x, m, ns);
      if (!std::isfinite(e1.error) || !std::isfinite(e2.error) ||
          std::fabs(e1.value - e2.value) > crit_halves * std::hypot(e1.error, e2.error))
        ok = false;
      // the first fifth against the second half (Geweke's comparison: an
      // initial transient sits in the first fifth, where the halves dilute it)
      const auto e0 = half(*x, i0, i0 + (ns - i0) / 5);
      if (!std::isfinite(e0.error) || std::fabs(e0.value - e2.value) > crit_halves * std::hypot(e0.error, e2.error))
        ok = false;
      // and no significant linear trend of the batch means over [t_ss, T]
      const auto nb = static_cast<std::size_t>(batches), len = (ns - i0) / nb;
      if (ok && len >= 2) {
        std::vector<double> bt(nb), bm(nb);
        for (std::size_t k = 0; k < nb; ++k) {
          double sa = 0, sb = 0;
          for (std::size_t j = i0 + k * len; j < i0 + (k + 1) * len; ++j) { sa += t[j]; sb += (*x)[j]; }
          bt[k] = sa / static_cast<double>(len);
          bm[k] = sb / static_cast<double>(len);
        }
        try {
          const auto f = models::fit_linear(bt, bm);
          if (std::fabs(f.slope) > crit_trend * f.slope_err) ok = false;
        } catch (const std::exception&) {
        }
      }
    }
    if (ok) {
      // The transient from the start of the flow relaxes as the fluctuations
      // do (their autocorrelation): the steady part begins no earlier than
      // kTransientTauInt integrated autocorrelation times of q_sat or n
      // (the longer) after the start, and no later than the half. A tau_int
      // whose window is not found (a part shorter than ~10 tau_int, or a
      // slow drift the tests let through) moves nothing: cutting on it would
      // keep a shorter part whose error bar hides the drift; the error bar
      // of the whole part, large and flagged (window_found false), shows it.
      double tau = 0;
      const double dt = (t.back() - t[i0]) / static_cast<double>(ns - 1 - i0);
      for (const auto* x : {&x1, &x2})
        if (ns - i0 >= 4) {
          const auto ac = models::autocorrelation_mean(std::span<const double>(x->data() + i0, ns - i0));
          if (ac.window_found) tau = std::max(tau, ac.tau_int * dt);
        }
      const auto ig = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), kTransientTauInt * tau) - t.begin());
      out.from = std::max(i0, std::min(ig, ns / 2));
      out.steady = true;
      return out;
    }
  }
  return out;
}

std::vector<double> target_check_times(double min_duration, double max_duration) {
  std::vector<double> out;
  for (double t = min_duration; t < max_duration * (1.0 - 1e-12) && out.size() < 1000; t *= 1.25) out.push_back(t);
  return out;
}

const std::vector<std::string>& target_quantity_names() {
  static const std::vector<std::string> names{"q_sat", "n", "u_bar", "w2", "u_1d"};
  return names;
}

Precision steady_precision(const std::vector<double>& t, const std::vector<double>& q, const std::vector<double>& n,
                          const std::vector<std::pair<std::string, const std::vector<double>*>>& quantities,
                          int batches, double alpha, double target, double t_end) {
  if (!t.empty() && t.back() > t_end) {
    const auto m = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t_end) - t.begin());
    auto head = [m](const std::vector<double>& x) { return std::vector<double>(x.begin(), x.begin() + static_cast<long>(m)); };
    const auto tt = head(t), qq = head(q), nn = head(n);
    std::vector<std::vector<double>> xs;
    xs.reserve(quantities.size());
    for (const auto& qv : quantities) xs.push_back(head(*qv.second));
    std::vector<std::pair<std::string, const std::vector<double>*>> cut;
    for (std::size_t i = 0; i < quantities.size(); ++i) cut.emplace_back(quantities[i].first, &xs[i]);
    return steady_precision(tt, qq, nn, cut, batches, alpha, target);
  }
  Precision p;
  if (t.size() < 8) {
    p.worst_rel_error = INFINITY;
    return p;
  }
  const SteadyState ss = detect_steady(t, q, n, batches, alpha);
  p.steady = ss.steady;
  p.t_steady = t[ss.from];
  for (const auto& [name, x] : quantities) {
    double rel = INFINITY;
    const Estimate e = steady_estimate(t, *x, ss.from, batches);
    if (std::isfinite(e.error)) {
      if (e.value != 0.0) rel = std::fabs(e.error / e.value);
      if (!e.window_found) p.window_not_found = true;
    }
    if (p.worst.empty() || !(rel <= p.worst_rel_error)) {
      p.worst_rel_error = rel;
      p.worst = name;
    }
  }
  p.met = p.steady && !p.window_not_found && !quantities.empty() && p.worst_rel_error <= target;
  return p;
}

bool target_reached(const std::vector<double>& t, const std::vector<double>& q, const std::vector<double>& n,
                    const std::vector<std::pair<std::string, const std::vector<double>*>>& quantities, int batches,
                    double alpha, double target, double t_look, double t_previous_look) {
  return steady_precision(t, q, n, quantities, batches, alpha, target, t_look).met &&
         steady_precision(t, q, n, quantities, batches, alpha, target, t_previous_look).met;
}

bool TransportDiagnostics::target_reached(const std::vector<std::string>& quantities, double target, double t_look,
                                          double t_previous_look) const {
  return precision(quantities, target, t_look).met && precision(quantities, target, t_previous_look).met;
}

Precision TransportDiagnostics::precision(const std::vector<std::string>& quantities, double target, double t_end) const {
  std::vector<std::pair<std::string, const std::vector<double>*>> xs;
  for (const auto& name : quantities) {
    const std::vector<double>* x = name == "q_sat" ? &q_ : name == "n" ? &n_ : name == "u_bar" ? &ub_
                                 : name == "w2"    ? &w2_ : name == "u_1d" ? &u1_ : nullptr;
    if (!x) throw InputError("transport diagnostics: no time series '" + name + "' for a target error (allowed: q_sat, n, "
                             "u_bar, w2, u_1d)");
    xs.emplace_back(name, x);
  }
  return steady_precision(t_, q_, n_, xs, spec_.batches, spec_.steady_alpha, target, t_end);
}

TransportResults TransportDiagnostics::finish(const coupling::CoupledSolver& s) const {
  TransportResults r;
  r.t = t_; r.q = q_; r.nn = n_; r.ub = ub_; r.ww = w2_; r.u1 = u1_;
  r.et = et_; r.ent = ent_;
  if (t_.size() < 8) throw NumericalError("transport diagnostics: fewer than 8 samples; run longer");
  const SteadyState ss = detect_steady(t_, q_, n_, spec_.batches, spec_.steady_alpha);
  const std::size_t from = ss.from;
  r.steady = ss.steady;
  r.t_steady = t_[from];
  r.q_sat = steady_estimate(t_, q_, from, spec_.batches);
  r.n = steady_estimate(t_, n_, from, spec_.batches);
  r.u_bar = steady_estimate(t_, ub_, from, spec_.batches);
  r.w2 = steady_estimate(t_, w2_, from, spec_.batches);
  r.u_1 = steady_estimate(t_, u1_, from, spec_.batches);
  {
    double ss = 0;
    for (std::size_t i = from; i < u1_.size(); ++i) ss += (u1_[i] - r.u_1.value) * (u1_[i] - r.u_1.value);
    r.u_1_sd = std::sqrt(ss / static_cast<double>(std::max<std::size_t>(1, u1_.size() - from)));
  }

  // profiles over the steady blocks (a block counts if it starts after t_ss)
  const std::size_t nl = grid_.n, nm = s.column().mesh().size();
  std::vector<std::size_t> use;
  for (std::size_t b = 0; b < blocks_.size(); ++b)
    if (blocks_[b].samples > 0 && static_cast<double>(b) * block_len_ >= r.t_steady - 1e-9) use.push_back(b);
  if (use.empty()) use.push_back(blocks_.size() - 1);
  std::vector<double> zc(nl);
  for (std::size_t k = 0; k < nl; ++k) zc[k] = grid_.centre(k);
  auto layer_profiles = [&](const std::vector<std::size_t>& bl, std::vector<double>& phi, std::vector<double>& th,
                            std::vector<double>& up, std::vector<double>& w2) {
    long ns = 0;
    phi.assign(nl, 0); th.assign(nl, 0); up.assign(nl, 0); w2.assign(nl, 0);
    std::vector<double> u2(nl, 0);
    for (auto b : bl) {
      ns += blocks_[b].samples;
      for (std::size_t k = 0; k < nl; ++k) {
        phi[k] += blocks_[b].vol[k]; th[k] += blocks_[b].flux[k];
        u2[k] += blocks_[b].u2v[k]; w2[k] += blocks_[b].w2v[k];
      }
    }
    const double norm = 1.0 / (static_cast<double>(ns) * area_ * grid_.dz);
    for (std::size_t k = 0; k < nl; ++k) {
      const double vol = phi[k];
      up[k] = vol > 0 ? th[k] * phi_b0_ / vol : 0.0;   // volume-weighted mean u_p
      w2[k] = vol > 0 ? w2[k] / vol : 0.0;
      phi[k] *= norm; th[k] *= norm;
    }
  };
  layer_profiles(use, r.phi, r.theta, r.u_p, r.w2_z);
  // phi_b: bulk mean 2.5 d to 1.5 d below the initial surface (above the fluid start)
  double sb = 0; int cb = 0;
  for (std::size_t k = 0; k < nl; ++k)
    if (zc[k] > s.z_surface() - 2.5 && zc[k] < s.z_surface() - 1.5) { sb += r.phi[k]; ++cb; }
  r.phi_b = cb ? sb / cb : phi_b0_;
  r.z_surface = surface_of(zc, r.phi, r.phi_b);
  r.pz.resize(nl);
  for (std::size_t k = 0; k < nl; ++k) r.pz[k] = zc[k] - r.z_surface;

  // transport layer per block and overall (theta above z = 0)
  auto layer = [&](const std::vector<double>& th) {
    return models::transport_layer(r.pz, th, 0.0);
  };
  models::TransportLayer tl{};
  try {
    tl = layer(r.theta);
  } catch (const std::invalid_argument&) {
    tl = {0, 0, 0, 0, NAN, NAN, NAN};  // no flux above the surface: no transport layer
  }
  std::vector<double> lam, zb, qp;
  for (auto b : use) {
    std::vector<double> ph, th, up, w2;
    layer_profiles({b}, ph, th, up, w2);
    try {
      const auto x = layer(th);
      lam.push_back(x.lambda); zb.push_back(x.z_bar); qp.push_back(x.q_sat);
    } catch (const std::exception&) {
    }
  }
  r.lambda = {tl.lambda, mean_err(lam).error};
  r.z_bar = {tl.z_bar, mean_err(zb).error};
  r.q_profile = {tl.q_sat, mean_err(qp).error};
  // top of the transport layer: 99.9 % of the flux below
  {
    double tot = 0, acc = 0;
    for (std::size_t k = 0; k < nl; ++k) if (r.pz[k] > 0) tot += r.theta[k];
    r.z_grains = r.pz.back();
    for (std::size_t k = 0; k < nl; ++k) {
      if (r.pz[k] <= 0) continue;
      acc += r.theta[k];
      if (acc >= 0.999 * tot) { r.z_grains = r.pz[k]; break; }
    }
  }

  // fluid profiles
  const auto& mesh = s.column().mesh();
  auto fluid_avg = [&](const std::vector<std::size_t>& bl, std::vector<double>& u, std::vector<double>& l,
                       std::vector<double>& tau, std::vector<double>& vi, std::vector<double>& tu,
                       std::vector<double>& tp) {
    long ns = 0;
    for (auto* v : {&u, &l, &tau, &vi, &tu, &tp}) v->assign(nm, 0.0);
    for (auto b : bl) {
      const Block& B = blocks_[b];
      ns += B.fluid_samples;
      for (std::size_t j = 0; j < nm; ++j) {
        u[j] += B.u[j]; l[j] += B.l[j]; tau[j] += B.tau[j];
        vi[j] += B.visc[j]; tu[j] += B.turb[j]; tp[j] += B.taup[j];
      }
    }
    for (auto* v : {&u, &l, &tau, &vi, &tu, &tp}) for (auto& x : *v) x /= static_cast<double>(ns);
  };
  fluid_avg(use, r.fu, r.fl, r.ftau, r.fvisc, r.fturb, r.ftaup);
  r.fz.resize(nm);
  for (std::size_t j = 0; j < nm; ++j) r.fz[j] = mesh[j] - r.z_surface;
  // momentum check on [0, z_grains]
  {
    double mx = 0, ss = 0; int c = 0;
    for (std::size_t j = 0; j < nm; ++j) {
      if (r.fz[j] < 0 || r.fz[j] > r.z_grains) continue;
      // (open channel: the weight of the fluid above z less the walls' share,
      // CoupledColumn::driving_stress, the walls' from the last solve)
      const auto& tw = s.fluid().tau_wall;
      const double ref = s.column().driving_stress(mesh[j]) - (tw.size() == nm ? tw[j] : 0.0);
      const double e = std::fabs(r.ftau[j] + r.ftaup[j] - ref);
      mx = std::max(mx, e); ss += e * e; ++c;
    }
    r.momentum_residual_max = mx;
    r.momentum_residual_rms = c ? std::sqrt(ss / c) : 0.0;
  }
  // z0 on the log region above the grains: ln z0 = <ln z - kappa u/u_*>
  const double kappa = s.flow().closure.kappa;
  r.log_z_min = spec_.log_z_min > 0 ? spec_.log_z_min : std::max(20.0, 3.0 * r.z_grains);
  r.log_z_max = spec_.log_z_max > 0 ? spec_.log_z_max : std::min(10.0 * r.log_z_min, 0.5 * r.fz.back());
  auto z0_of = [&](const std::vector<double>& u) {
    double sum = 0; int c = 0;
    for (std::size_t j = 0; j < nm; ++j)
      if (r.fz[j] >= r.log_z_min && r.fz[j] <= r.log_z_max) { sum += std::log(r.fz[j]) - kappa * u[j]; ++c; }
    return c ? std::exp(sum / c) : NAN;
  };
  std::vector<double> z0b;
  for (auto b : use) {
    if (blocks_[b].fluid_samples == 0) continue;  // (under steps of Theta: a block at the other Theta)
    std::vector<double> u, l, tau, vi, tu, tp;
    fluid_avg({b}, u, l, tau, vi, tu, tp);
    z0b.push_back(z0_of(u));
  }
  r.z0 = {z0_of(r.fu), mean_err(z0b).error};
  if (!std::isfinite(r.z0.value))
    r.z0_note = "no column point in the log window z = " + core::format_double(r.log_z_min) + " .. " +
                core::format_double(r.log_z_max) + " d (3 x the top of the transport layer, " +
                core::format_double(r.z_grains) + " d, up to half the column profile): set transport.log_z_min/max "
                "or a higher coupling.layer_height";

  // exchange time
  r.ensemble_size = static_cast<double>(ens_size_);
  if (et_.size() >= 8 && ens_size_ >= 5) {
    try {
      const auto fit = models::fit_expo_decay_nt(et_, ent_);
      r.exchange_fitted = true;
      r.t_ex = fit.t_ex; r.t_ex_err = fit.t_ex_err; r.n0 = fit.n0; r.n_inf = fit.n_inf;
    } catch (const std::exception& e) {
      r.exchange_note = e.what();
    }
  } else {
    r.exchange_note = "ensemble too small or too few samples after t_E";
  }
  return r;
}

void TransportDiagnostics::write(const std::filesystem::path& dir, const TransportResults& r,
                                 const coupling::CoupledSolver& s, core::Summary& sum) {
  const auto& fl = s.flow();
  const std::string par = "s = " + core::format_double(fl.s) + ", Theta = " + core::format_double(fl.theta) +
                          ", Re = " + core::format_double(fl.re) + "; box length L = " +
                          core::format_double(s.system().domain().length_x) + " d, width W = " +
                          core::format_double(s.system().domain().width_y) + " d, area L W = " +
                          core::format_double(s.area()) + " d^2";
  {
    core::Table t;
    t.title = "time series of the transport (defqsatnum, defnumn, defnumup)";
    t.comments = {par, "steady from t = " + core::format_double(r.t_steady) + (r.steady ? "" : " (NOT detected: last half used)")};
    t.comments.push_back("t: time since the flow started (bed preparation not counted), the clock of the VTK series");
    t.comments.push_back("u_1d: fluid velocity 1 d above the initial bed surface z_s0");
    t.columns = {"t[sqrt(d/g)]", "q[d*sqrt(g*d)]", "n[1/d^2]", "u_bar[sqrt(g*d)]", "w2[g*d]", "u_1d[u_*]"};
    const bool stepped = r.theta_imposed.size() == r.t.size() && !r.t.empty();
    if (stepped) {
      t.columns.push_back("theta[-]");
      t.comments.push_back("theta: the Shields number imposed during the step that ends at the sample (transport.theta_step); "
                           "u_1d is in the u_* of that Theta");
    }
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      t.rows.push_back({r.t[i], r.q[i], r.nn[i], r.ub[i], r.ww[i], r.u1[i]});
      if (stepped) t.rows.back().push_back(r.theta_imposed[i]);
    }
    core::write_file_atomic(dir / "timeseries.dat", t.to_string());
  }
  {
    core::Table t;
    t.title = "transport profiles (fig1, figQZ), steady-state average";
    t.comments = {par, "z = 0 where phi = phi_b/2; phi_b = " + core::format_double(r.phi_b)};
    t.comments.push_back("vartheta: flux density (flux per unit height, paper's vartheta(z); q_sat = integral dz)");
    t.columns = {"z[d]", "phi[-]", "phi_over_phi_b[-]", "vartheta[sqrt(g*d)]", "u_p[sqrt(g*d)]", "w2[g*d]"};
    for (std::size_t k = 0; k < r.pz.size(); ++k)
      t.rows.push_back({r.pz[k], r.phi[k], r.phi[k] / r.phi_b, r.theta[k], r.u_p[k], r.w2_z[k]});
    core::write_file_atomic(dir / "transport_profile.dat", t.to_string());
  }
  {
    core::Table t;
    t.title = "fluid profiles (fig_hydro, figTauZ, figUZ), steady-state average";
    t.comments = {par, "z = 0 where phi = phi_b/2; momentum check: tau_f + tau_p = 1 above the bed"};
    t.comments.push_back("u: fluid velocity in u_*; u_dem: the same in sqrt(g d); tau_f = tau_visc + tau_turb; "
                         "tau_total = tau_f + tau_p");
    t.columns = {"z[d]",          "u[u_*]",          "u_dem[sqrt(g*d)]", "l[d]",           "tau_f[rho_f*u_*^2]",
                 "tau_visc[rho_f*u_*^2]", "tau_turb[rho_f*u_*^2]", "tau_p[rho_f*u_*^2]", "tau_total[rho_f*u_*^2]"};
    for (std::size_t j = 0; j < r.fz.size(); ++j)
      t.rows.push_back({r.fz[j], r.fu[j], r.fu[j] * fl.u_star(), r.fl[j], r.ftau[j], r.fvisc[j], r.fturb[j], r.ftaup[j],
                        r.ftau[j] + r.ftaup[j]});
    core::write_file_atomic(dir / "fluid_profile.dat", t.to_string());
  }
  {
    core::Table t;
    t.title = "exchange-time ensemble n_t (figExt), grains with u_p > sqrt(g d)/2 at t_E";
    t.comments = {par, r.exchange_fitted ? "ExpoDecaynt fit: T_ex = " + core::format_double(r.t_ex) + " +- " +
                                               core::format_double(r.t_ex_err)
                                         : "no fit: " + r.exchange_note};
    t.comments.push_back("t_since_t_E: time since t_E; n_t_fit: the ExpoDecaynt fit (0 without a fit)");
    t.columns = {"t_since_t_E[sqrt(d/g)]", "n_t[1/d^2]", "n_t_fit[1/d^2]"};
    for (std::size_t i = 0; i < r.et.size(); ++i)
      t.rows.push_back({r.et[i], r.ent[i], r.exchange_fitted ? models::expo_decay_nt(r.et[i], r.n0, r.n_inf, r.t_ex) : 0.0});
    core::write_file_atomic(dir / "exchange.dat", t.to_string());
  }
  auto put = [&](const std::string& k, const Estimate& e) {
    sum.set(k, e.value);
    if (std::isfinite(e.error)) sum.set(k + "_err", e.error);
  };
  // the time-series scalars: tau_int and n_eff of their error bars
  auto put_series = [&](const std::string& k, const Estimate& e) {
    put(k, e);
    if (std::isfinite(e.tau_int)) sum.set(k + "_tau_int", e.tau_int);
    if (std::isfinite(e.n_eff)) sum.set(k + "_n_eff", e.n_eff);
  };
  sum.set("error_estimator", std::string("autocorrelation_sokal_c5"));
  sum.set("steady", r.steady);
  sum.set("t_steady", r.t_steady);
  put_series("q_sat", r.q_sat);
  if (std::isfinite(r.q_sat.error_batch_means)) sum.set("q_sat_err_batch_means", r.q_sat.error_batch_means);
  sum.set("q_sat_err_window_found", r.q_sat.window_found);
  if (std::isfinite(r.q_sat.dof)) sum.set("q_sat_err_dof", r.q_sat.dof);
  sum.set("q_sat_over_theta_buoyant", r.q_sat.value / (fl.theta * std::sqrt(fl.s - 1.0)));
  put("q_sat_profile", r.q_profile);
  put_series("n", r.n);
  put_series("u_bar", r.u_bar);
  put_series("w2", r.w2);
  put_series("u_1d", r.u_1);
  sum.set("u_1d_sd", r.u_1_sd);
  put("lambda", r.lambda);
  put("z_bar", r.z_bar);
  put("z0", r.z0);
  if (!r.z0_note.empty()) sum.set("z0_note", r.z0_note);
  sum.set("phi_b", r.phi_b);
  sum.set("z_surface", r.z_surface);
  sum.set("z0_fit_z_min", r.log_z_min);
  sum.set("z0_fit_z_max", r.log_z_max);
  sum.set("momentum_residual_max", r.momentum_residual_max);
  sum.set("momentum_residual_rms", r.momentum_residual_rms);
  sum.set("momentum_check_z_max", r.z_grains);
  sum.set("exchange_ensemble", r.ensemble_size);
  if (r.exchange_fitted) {
    sum.set("T_ex", r.t_ex);
    if (std::isfinite(r.t_ex_err)) sum.set("T_ex_err", r.t_ex_err);
    sum.set("n_t0", r.n0);
    sum.set("n_t_inf", r.n_inf);
  }
  const auto& st = s.stats();
  sum.set("fluid_solves", static_cast<long long>(st.fluid_solves));
  sum.set("shoot_solves", static_cast<long long>(st.shoot_solves));
  sum.set("fluid_wall_s", st.fluid_wall_s);
  sum.set("dem_wall_s", st.dem_wall_s);
  const double tot = st.fluid_wall_s + st.dem_wall_s;
  sum.set("fluid_share", tot > 0 ? st.fluid_wall_s / tot : 0.0);
  const double tsim = r.t.empty() ? 0.0 : r.t.back();
  if (tsim > 0) sum.set("wall_s_per_time_unit", tot / tsim);
  sum.set("grain_samples_above_layers", static_cast<long long>(st.grains_above_layers));
}

}  // namespace sedrans::diagnostics
