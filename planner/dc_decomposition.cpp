#include "planner/dc_decomposition.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

#include "planner/aerodynamics.h"
#include "common/cancellation.h"
#include "planner/polynomial.h"

namespace tiltwing {

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr int kCheckPoints = 201;  // grid on which convexity and inflation are checked
}  // namespace

Eigen::MatrixXd gramMatrix(const Eigen::VectorXd& p) {
  const int deg = static_cast<int>(p.size()) - 1;
  if (deg < 0 || deg % 2) throw std::invalid_argument("gramMatrix: degree must be even");
  const int n = deg / 2;
  Eigen::MatrixXd g(n + 1, n + 1);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const int s = i + j;
      // number of pairs (a, b) in [0, n]^2 with a + b = s (docs/paper-notes.md reading of (28))
      const int count = s <= n ? s + 1 : 2 * n + 1 - s;
      g(i, j) = p[s] / count;
    }
  }
  return g;
}

Eigen::MatrixXd hessianGram(const Eigen::MatrixXd& gram) {
  const Eigen::Index m = gram.rows();
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(m, m);  // dy/du = D y for y = [1 u ... u^n]
  for (Eigen::Index i = 1; i < m; ++i) d(i, i - 1) = static_cast<double>(i);
  const Eigen::MatrixXd d2 = d * d;
  return d2.transpose() * gram + gram * d2 + 2.0 * d.transpose() * gram * d;
}

Eigen::MatrixXd sdpPositivePart(const Eigen::MatrixXd& a) {
  // tr X >= sum_i max(lambda_i(A), 0) for any X >= 0, X >= A (Weyl), with equality at A_+
  const Eigen::MatrixXd sym = 0.5 * (a + a.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(sym);
  const Eigen::VectorXd lam = es.eigenvalues().cwiseMax(0.0);
  return es.eigenvectors() * lam.asDiagonal() * es.eigenvectors().transpose();
}

Eigen::VectorXd gramToPoly(const Eigen::MatrixXd& h) {
  const Eigen::Index m = h.rows();
  Eigen::VectorXd c = Eigen::VectorXd::Zero(2 * m - 1);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) c[i + j] += h(i, j);
  }
  return c;
}

Eigen::VectorXd integrateTwice(const Eigen::VectorXd& c) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(c.size() + 2);
  for (Eigen::Index j = 0; j < c.size(); ++j) r[j + 2] = c[j] / static_cast<double>((j + 1) * (j + 2));
  return r;
}

DcPair dcSplitPolynomial(const Eigen::VectorXd& f) {
  const Eigen::MatrixXd hf = hessianGram(gramMatrix(f));
  const Eigen::MatrixXd hg = sdpPositivePart(hf);
  DcPair pair;
  Eigen::VectorXd g = integrateTwice(gramToPoly(hg));
  // g'' = y'(H_f)_+ y has degree <= 2n-2 (the last row of H_f is zero), so g has f's degree
  const Eigen::Index len = std::max<Eigen::Index>(g.size(), f.size());
  pair.g = Eigen::VectorXd::Zero(len);
  pair.g.head(g.size()) = g;
  Eigen::VectorXd fp = Eigen::VectorXd::Zero(len);
  fp.head(f.size()) = f;
  pair.h = pair.g - fp;  // g - h = f exactly; h'' = y'(H_g - H_f) y >= 0
  return pair;
}

DcDecomposition::DcDecomposition(const AircraftParams& p, const DcSettings& s) : p_(p), s_(s) {
  double pole_lo = 0, pole_hi = 0;
  thrustPoles(p, &pole_lo, &pole_hi);
  const double margin = 0.5 * kDeg;
  if (!(s.alpha_lo > pole_lo + margin) || !(s.alpha_hi < pole_hi - margin)) {
    throw std::invalid_argument("dc.alpha_fit_deg: the fit range [" + std::to_string(s.alpha_lo / kDeg) + ", " +
                                std::to_string(s.alpha_hi / kDeg) + "] deg must stay inside the poles of T(tau, alpha) at " +
                                std::to_string(pole_lo / kDeg) + " and " + std::to_string(pole_hi / kDeg) + " deg");
  }
  if (s.degree < 2 || s.degree % 2) throw std::invalid_argument("dc.degree must be even and >= 2");
  if (s.fit_samples <= s.degree) throw std::invalid_argument("dc.fit_samples must exceed dc.degree");
  centre_ = 0.5 * (s.alpha_lo + s.alpha_hi);
  half_ = 0.5 * (s.alpha_hi - s.alpha_lo);
  const int ns = s.fit_samples, nc = s.degree + 1;
  sample_u_.resize(ns);
  Eigen::MatrixXd vand(ns, nc);
  for (int i = 0; i < ns; ++i) {
    // Chebyshev-Lobatto samples: least squares on them is well conditioned at degree 12-26
    const double u = -std::cos(M_PI * i / (ns - 1));
    sample_u_[i] = u;
    double pw = 1;
    for (int j = 0; j < nc; ++j, pw *= u) vand(i, j) = pw;
  }
  fit_ = vand.colPivHouseholderQr().solve(Eigen::MatrixXd::Identity(ns, ns));
}

DcSplitResult DcDecomposition::split(double energy, double tau) const {
  const int ns = s_.fit_samples;
  Eigen::VectorXd samples(ns);
  for (int i = 0; i < ns; ++i) samples[i] = normalForce(p_, centre_ + half_ * sample_u_[i], energy, tau);
  DcSplitResult r;
  r.f = fit_ * samples;
  double ss = 0;
  for (int i = 0; i < ns; ++i) {
    const double e = polyEval(r.f, sample_u_[i]) - samples[i];
    ss += e * e;
    r.fit_max = std::max(r.fit_max, std::fabs(e));
  }
  r.fit_rms = std::sqrt(ss / ns);
  r.pair = dcSplitPolynomial(r.f);
  double f2max = 0, g2max = 0;
  r.min_g2 = r.min_h2 = 1e300;
  for (int i = 0; i < kCheckPoints; ++i) {
    const double u = -1 + 2.0 * i / (kCheckPoints - 1);
    const double f2 = polyDeriv2(r.f, u), g2 = polyDeriv2(r.pair.g, u), h2 = polyDeriv2(r.pair.h, u);
    f2max = std::max(f2max, std::fabs(f2));
    g2max = std::max(g2max, std::fabs(g2));
    // second derivatives in alpha: d^2/dalpha^2 = (du/dalpha)^2 d^2/du^2
    r.min_g2 = std::min(r.min_g2, g2 / (half_ * half_));
    r.min_h2 = std::min(r.min_h2, h2 / (half_ * half_));
  }
  r.inflation = f2max > 0 ? g2max / f2max : 1.0;
  return r;
}

void DcDecomposition::buildTable(double v_lo, double v_hi, double tau_hi) {
  if (!(v_lo > 0) || !(v_hi > v_lo) || !(tau_hi > 0)) {
    throw std::invalid_argument("DC table: needs 0 < v_lo < v_hi and tau_hi > 0");
  }
  const int nv = s_.grid_speed, nt = s_.grid_tau;
  grid_x_.resize(nv);
  grid_tau_.resize(nt);
  for (int i = 0; i < nv; ++i) {
    const double t = static_cast<double>(i) / (nv - 1);
    grid_x_[i] = s_.weights == DcSettings::Weights::Speed ? v_lo + t * (v_hi - v_lo)
                                                          : v_lo * v_lo + t * (v_hi * v_hi - v_lo * v_lo);
  }
  for (int j = 0; j < nt; ++j) grid_tau_[j] = tau_hi * j / (nt - 1);
  table_.assign(static_cast<size_t>(nv) * nt, DcPair{});
  report_ = TableReport{};
  // each node is one split, independent of the others: rows of the grid go to the threads in turn, and the
  // report takes the nodes in order afterwards, so that neither depends on the number of threads. A worker
  // keeps only the pair and the diagnostics of its nodes (not the fit), and its first exception
  std::vector<DcSplitResult> nodes(static_cast<size_t>(nv) * nt);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int workers = std::clamp(s_.threads > 0 ? s_.threads : static_cast<int>(std::min(cores, 8u)), 1, nv);
  std::vector<std::exception_ptr> failed(workers);
  auto rows = [&](int first) {
    try {
      for (int i = first; i < nv && !cancelRequested(); i += workers) {
        const double e = s_.weights == DcSettings::Weights::Speed ? grid_x_[i] * grid_x_[i] : grid_x_[i];
        for (int j = 0; j < nt; ++j) {
          const size_t k = static_cast<size_t>(i) * nt + j;
          DcSplitResult r = split(e, grid_tau_[j]);
          table_[k] = std::move(r.pair);
          r.f.resize(0);
          nodes[k] = std::move(r);
        }
      }
    } catch (...) {
      failed[first] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers);
  for (int t = 1; t < workers; ++t) {
    try {
      pool.emplace_back(rows, t);
    } catch (const std::system_error&) {
      rows(t);  // no thread to be had: its rows on this one
    }
  }
  rows(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : failed) {
    if (e) std::rethrow_exception(e);
  }
  throwIfCancelled("the DC table");  // a 1000 x 1000 grid takes minutes
  for (const DcSplitResult& r : nodes) report_.add(r);
}

void DcDecomposition::TableReport::add(const DcSplitResult& r) {
  if (nodes == 0) min_g2 = min_h2 = 1e300;
  ++nodes;
  fit_max = std::max(fit_max, r.fit_max);
  fit_rms_max = std::max(fit_rms_max, r.fit_rms);
  inflation_max = std::max(inflation_max, r.inflation);
  min_g2 = std::min(min_g2, r.min_g2);
  min_h2 = std::min(min_h2, r.min_h2);
  // rounding in the eigen-decomposition may leave -1e-9-level curvature; anything larger is a failure
  const double tol = -1e-6 * std::max(1.0, std::fabs(min_g2));
  convex = min_g2 >= tol && min_h2 >= tol;
}

DcPair DcDecomposition::at(double energy, double tau) const {
  if (s_.mode == DcSettings::Mode::PerStep || table_.empty()) return split(energy, tau).pair;
  const double x = s_.weights == DcSettings::Weights::Speed ? std::sqrt(std::max(energy, 0.0)) : energy;
  auto cell = [](const std::vector<double>& g, double v, size_t* i, double* w) {
    // clamp to the table: P1 keeps E in [V_min^2, V_bar^2] and tau in [0, T_bar], which it covers
    const double vc = std::clamp(v, g.front(), g.back());
    auto it = std::upper_bound(g.begin(), g.end(), vc);
    size_t k = it == g.begin() ? 0 : static_cast<size_t>(it - g.begin()) - 1;
    k = std::min(k, g.size() - 2);
    *i = k;
    *w = (vc - g[k]) / (g[k + 1] - g[k]);
  };
  size_t i = 0, j = 0;
  double wi = 0, wj = 0;
  cell(grid_x_, x, &i, &wi);
  cell(grid_tau_, tau, &j, &wj);
  const size_t nt = grid_tau_.size();
  const DcPair& a = table_[i * nt + j];
  const DcPair& b = table_[i * nt + j + 1];
  const DcPair& c = table_[(i + 1) * nt + j];
  const DcPair& d = table_[(i + 1) * nt + j + 1];
  // a convex combination of convex pairs is a convex pair
  DcPair r;
  r.g = (1 - wi) * ((1 - wj) * a.g + wj * b.g) + wi * ((1 - wj) * c.g + wj * d.g);
  r.h = (1 - wi) * ((1 - wj) * a.h + wj * b.h) + wi * ((1 - wj) * c.h + wj * d.h);
  return r;
}

void quadraticRefit(const DcDecomposition& dc, const DcPair& pair, double a0, double half_width, Quadratic* g,
                    Quadratic* h) {
  constexpr int kPts = 21;
  // normal equations of the fit in t = (alpha - a0)/w on symmetric equispaced points, solved once
  static const Eigen::Matrix<double, 3, kPts> op = [] {
    Eigen::Matrix<double, kPts, 3> v;
    for (int i = 0; i < kPts; ++i) {
      const double t = -1 + 2.0 * i / (kPts - 1);
      v(i, 0) = 1;
      v(i, 1) = t;
      v(i, 2) = t * t;
    }
    return Eigen::Matrix<double, 3, kPts>((v.transpose() * v).inverse() * v.transpose());
  }();
  Eigen::Matrix<double, kPts, 1> yg, yh;
  for (int i = 0; i < kPts; ++i) {
    const double u = dc.toU(a0 + half_width * (-1 + 2.0 * i / (kPts - 1)));
    yg[i] = polyEval(pair.g, u);
    yh[i] = polyEval(pair.h, u);
  }
  const Eigen::Vector3d cg = op * yg, ch = op * yh;
  g->a0 = h->a0 = a0;
  g->c0 = cg[0];
  g->c1 = cg[1] / half_width;
  g->c2 = std::max(0.0, cg[2]) / (half_width * half_width);
  h->c0 = ch[0];
  h->c1 = ch[1] / half_width;
  h->c2 = std::max(0.0, ch[2]) / (half_width * half_width);
}

}  // namespace tiltwing
