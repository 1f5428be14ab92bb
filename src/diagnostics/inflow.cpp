#include "diagnostics/inflow.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "coupling/dem_access.hpp"
#include "models/fits.hpp"

namespace sedrans::diagnostics {

InflowSampler::InflowSampler(double span, double bin, int batches, double duration)
    : span_(span), bin_(bin), duration_(duration) {
  if (!(bin > 0.0) || !(span >= bin) || batches < 2 || !(duration > 0.0))
    throw std::invalid_argument("InflowSampler: needs bin > 0, span >= bin, batches >= 2, duration > 0");
  nb_ = static_cast<std::size_t>(std::floor(span / bin));
  acc_.assign(static_cast<std::size_t>(batches), std::vector<double>(nb_, 0.0));
  ns_.assign(static_cast<std::size_t>(batches), 0);
}

void InflowSampler::sample(const dem::Particles& p, const coupling::InflowStrip& strip, double t) {
  const std::size_t nbatch = acc_.size();
  const auto b = std::min<std::size_t>(nbatch - 1, static_cast<std::size_t>(t / duration_ * static_cast<double>(nbatch)));
  double far = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = coupling::dem_access::grain(p, i);
    const double x = strip.downstream(g.x);
    if (!g.mobile || x >= span_) continue;
    const auto k = static_cast<std::size_t>(x / bin_);
    if (k < nb_) {
      acc_[b][k] += 8.0 * g.r * g.r * g.r * g.vx;
      if (k >= nb_ / 2) far += 8.0 * g.r * g.r * g.r * g.vx;
    }
  }
  ++ns_[b];
  t_.push_back(t);
  far_.push_back(far);
}

BatchCorrelation batch_correlation(const std::vector<double>& t, const std::vector<double>& x, double batch_length) {
  BatchCorrelation c;
  c.batch_length = batch_length;
  if (x.size() < 4 || t.size() != x.size() || !(t.back() > t.front())) return c;
  const auto ac = models::autocorrelation_mean(x);
  c.tau_int = ac.tau_int * (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  c.window_found = ac.window_found;
  c.correlated = !ac.window_found || batch_length < 2.0 * c.tau_int;
  return c;
}

BatchCorrelation InflowSampler::batch_correlation() const {
  // (the normalisation of q_far does not change tau_int)
  return diagnostics::batch_correlation(t_, far_, duration_ / static_cast<double>(acc_.size()));
}

std::vector<std::vector<double>> InflowSampler::batch_profiles(double phi_b, double width) const {
  const double norm = M_PI / 6.0 / (phi_b * bin_ * width);
  std::vector<std::vector<double>> qb(acc_.size(), std::vector<double>(nb_));
  for (std::size_t b = 0; b < qb.size(); ++b)
    for (std::size_t k = 0; k < nb_; ++k) qb[b][k] = ns_[b] ? acc_[b][k] * norm / static_cast<double>(ns_[b]) : 0.0;
  return qb;
}

InflowProfile make_inflow_profile(std::vector<std::vector<double>> batches, double bin) {
  InflowProfile p;
  p.bin = bin;
  p.batches = std::move(batches);
  const std::size_t nb = p.batches.empty() ? 0 : p.batches.front().size();
  p.x.resize(nb);
  p.q.resize(nb);
  p.q_err.resize(nb);
  std::vector<double> v(p.batches.size());
  for (std::size_t k = 0; k < nb; ++k) {
    p.x[k] = (static_cast<double>(k) + 0.5) * bin;
    for (std::size_t b = 0; b < p.batches.size(); ++b) v[b] = p.batches[b][k];
    const auto me = models::mean_err(v);
    p.q[k] = me.mean;
    p.q_err[k] = me.err;
  }
  return p;
}

LsatProfileFit fit_lsat_profile(const InflowProfile& p, bool from_x50) {
  LsatProfileFit r;
  const auto& qb = p.batches;
  const std::size_t nb = p.x.size();
  r.x_max = p.x.empty() ? 0.0 : p.x.back() + 0.5 * p.bin;
  {
    // far-field flux: the downstream-half mean, per time batch and overall
    // (the mean of the batch means is the mean of q over the same bins)
    std::vector<double> fb;
    for (const auto& q : qb) {
      double f = 0;
      for (std::size_t k = nb / 2; k < nb; ++k) f += q[k];
      fb.push_back(nb - nb / 2 ? f / static_cast<double>(nb - nb / 2) : r.nan);
    }
    r.q_far = fb.empty() ? r.nan : std::accumulate(fb.begin(), fb.end(), 0.0) / static_cast<double>(fb.size());
    if (fb.size() >= 4) {
      const std::size_t m = fb.size() / 4;
      r.q_far_err = models::mean_err(fb).err;
      r.far_first = std::accumulate(fb.begin(), fb.begin() + static_cast<long>(m), 0.0) / static_cast<double>(m);
      r.far_last = std::accumulate(fb.end() - static_cast<long>(m), fb.end(), 0.0) / static_cast<double>(m);
    }
    for (std::size_t k = 0; k < nb; ++k)
      if (p.q[k] > 0.1 * r.q_far) {
        r.x10 = p.x[k];
        break;
      }
    for (std::size_t k = 0; k < nb; ++k)
      if (p.q[k] > 0.5 * r.q_far) {
        r.x50 = p.x[k];
        break;
      }
  }
  std::size_t k0 = 0;
  if (from_x50 && std::isfinite(r.x50)) {
    while (k0 < nb && p.x[k0] < r.x50) ++k0;
    r.fit_x0 = r.x50;
  }
  std::vector<double> xf;
  for (std::size_t k = k0; k < nb; ++k) xf.push_back(p.x[k] - r.fit_x0);
  auto part = [&](const std::vector<double>& q) { return std::vector<double>(q.begin() + static_cast<long>(k0), q.end()); };
  auto fit = [&](const std::vector<double>& q, std::optional<models::ExpoDecayGuess> g) {
    return models::fit_expo_decay_nt(xf, part(q), g);
  };
  try {
    if (p.q.empty()) throw std::invalid_argument("no bins downstream of the strip");
    const auto f = fit(p.q, models::ExpoDecayGuess{from_x50 && k0 < nb ? p.q[k0] : 0.0, p.q.back(), 10.0});
    r.l_sat = f.t_ex;
    r.q_sat = f.n_inf;
    r.q0 = f.n0;
    r.chi2_dof = f.chi2_dof;
    // A leave-one-out fit whose length leaves (0, x_max) has run away (1e9 d
    // when the flux saturates within the first bins), and one such value
    // makes the jackknife error of that order: such fits are left out and
    // counted.
    const auto e = models::leave_one_out_error(
        qb.size(),
        [&](std::size_t j) {
          std::vector<double> m(nb, 0.0);
          for (std::size_t b = 0; b < qb.size(); ++b)
            if (b != j)
              for (std::size_t k = 0; k < nb; ++k) m[k] += qb[b][k] / static_cast<double>(qb.size() - 1);
          return fit(m, models::ExpoDecayGuess{f.n0, f.n_inf, f.t_ex}).t_ex;
        },
        f.t_ex_err, [&](double l) { return l > 0.0 && !xf.empty() && l < xf.back(); });
    r.l_err = e.err;
    r.l_err_source = e.source;
    r.loo_rejected = e.rejected;
    r.ok = true;
  } catch (const std::exception& e) {
    r.failure = e.what();
  }
  return r;
}

ScourResult bed_scour(const std::vector<double>& seg_x, const std::vector<double>& before,
                      const std::vector<double>& after, double l_sat) {
  ScourResult r;
  const double reach = std::max(20.0, 3.0 * (std::isfinite(l_sat) ? l_sat : 10.0));
  double mx = 0, far = 0;
  int nf = 0;
  for (std::size_t k = 0; k < seg_x.size(); ++k) {
    const double ch = after[k] - before[k];
    if (seg_x[k] < reach) mx = std::max(mx, -ch);
    if (k >= seg_x.size() / 2) {
      far += ch;
      ++nf;
    }
  }
  r.scour = mx;
  r.far_change = nf ? far / nf : r.far_change;
  return r;
}

}  // namespace sedrans::diagnostics
