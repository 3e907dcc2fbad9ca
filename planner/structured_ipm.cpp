#include "planner/structured_ipm.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Cholesky>

#include "planner/block_tridiagonal.h"

namespace tiltwing {

namespace {

constexpr double kNoBound = 1e19;  // as IPOPT: |bound| >= 1e19 is no bound

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// largest alpha in (0, 1] keeping v + alpha dv >= (1 - tau) v, for v > 0
inline double stepTo(double v, double dv, double tau, double alpha) {
  return dv < 0 ? std::min(alpha, -tau * v / dv) : alpha;
}

}  // namespace

template <int NX, int NE>
struct StructuredIpm<NX, NE>::Work {
  static constexpr int NB = NX + NE;
  using Kkt = BlockTridiagonalLdlt<NB>;
  using Vec = typename Kkt::Vec;

  int n = 0, m = 0, stages = 0, nj = 0, nh = 0, ncomp = 0;
  int ng = 0;                         // global (border) variables, at most NB
  std::vector<int> kidx;              // (n) KKT index of variable i: stage * NB + slot; a global's K * NB + g
  std::vector<int> yidx;              // (m) KKT index of an equality row's multiplier, -1 for the others
  std::vector<char> fixed, has_xl, has_xu, eq, has_gl, has_gu, used;  // used: (stages * NB) slots
  std::vector<double> xl, xu, gl, gu;
  std::vector<int> jrow, jcol, hrow, hcol;
  std::vector<double> jval, hval;
  // the Jacobian by rows, in free columns only (a fixed variable's step is zero) and with repeated entries
  // of a row merged: row r holds positions csr_ptr[r] .. csr_ptr[r + 1] - 1; every pass over the rows reads
  // these contiguous arrays instead of the callback's order
  std::vector<int> csr_ptr;   // (m + 1)
  std::vector<int> csr_col;   // (nnz) variable
  std::vector<int> csr_kkt;   // (nnz) its KKT index
  std::vector<int> csr_of;    // (nj) position of callback entry e, -1 in a fixed column
  std::vector<double> csr_val;  // (nnz) the values of the last evaluation
  // the same entries by column, so that the products J^T v are sums per variable, not chains of stores:
  // column i holds csc_ptr[i] .. csc_ptr[i + 1] - 1
  std::vector<int> csc_ptr;     // (n + 1)
  std::vector<int> csc_row;     // (nnz) row
  std::vector<int> csc_of;      // (nnz) CSC position of CSR position p
  std::vector<double> csc_val;  // (nnz)
  // iterate
  std::vector<double> x, s, y, zl, zu, vl, vu;
  std::vector<double> sxl, sxu, ssl, ssu;  // slacks to the bounds, kept apart from x and s
  // residuals and evaluations
  std::vector<double> grad, g, rx, rs, rp, lam;
  // condensation and directions
  std::vector<double> sigx, sigs, q, cr, cl, cu, cvl, cvu, isxl, isxu, issl, issu;
  std::vector<double> dx, ds, dy, dzl, dzu, dvl, dvu;
  typename Kkt::Vecs rhs, sol, res, corr, regd;
  Kkt kkt;
  // the border of the global variables: column g of the KKT matrix over the blocks, its corner (the
  // globals' own rows), U_g = A^{-1} border_g and the Schur complement S = corner - border^T U
  std::vector<typename Kkt::Vecs> border, bsol;  // (ng) x (K) blocks
  Eigen::Matrix<double, NB, NB> corner = Eigen::Matrix<double, NB, NB>::Zero();
  Eigen::MatrixXd schur;                          // (ng x ng)
  Eigen::LLT<Eigen::MatrixXd> schur_llt;
  Eigen::VectorXd gtmp;                           // (ng)
  // where each entry lands in the KKT matrix, resolved once in setup() (the blocks never move). Only the
  // lower triangle of the diagonal blocks and of the corner is assembled, and mirrored before the
  // factorisation, so that every entry has one target. nullptr: not assembled (a fixed variable)
  std::vector<double*> htgt;   // (nh) Hessian entries
  std::vector<double*> jtgt;   // (nnz) entries of equality rows, by CSR position (others: nullptr)
  // an inequality row's sigma_r J_rp J_rq for CSR positions p <= q of the row, in that order
  std::vector<double*> pairs;
  std::vector<double*> xdiag, ydiag;    // (n), (m) diagonal entry of a free variable / an equality's multiplier
  std::vector<std::pair<double*, double>> fixed_diag;  // unused slots and fixed variables: a constant pivot

  // the one assembled entry of the symmetric pair K(i, j), K(j, i)
  double* target(int i, int j) {
    const int kb = stages * NB;
    if (i >= kb && j >= kb) return &corner(std::max(i, j) - kb, std::min(i, j) - kb);
    if (i >= kb) return &border[i - kb][j / NB](j % NB);
    if (j >= kb) return &border[j - kb][i / NB](i % NB);
    const int bi = i / NB, bj = j / NB, si = i % NB, sj = j % NB;
    if (bi == bj) return &kkt.diag(bi)(std::max(si, sj), std::min(si, sj));
    if (bi == bj + 1) return &kkt.sub(bj)(si, sj);
    return &kkt.sub(bi)(sj, si);
  }
  double* flat(typename Kkt::Vecs& v) { return v[0].data(); }

  void setZero() {
    kkt.setZero();
    for (auto& b : border)
      for (auto& v : b) v.setZero();
    corner.setZero();
  }
  // A's factor, then the globals' Schur complement, which must be positive definite (they are primal)
  bool factorize() {
    kkt.mirrorLower();
    for (int j = 1; j < ng; ++j)
      for (int i = 0; i < j; ++i) corner(i, j) = corner(j, i);
    if (!kkt.factorize(NX)) return false;
    if (ng == 0) return true;
    for (int g = 0; g < ng; ++g) {
      bsol[g] = border[g];
      kkt.solve(bsol[g].data());
    }
    for (int g = 0; g < ng; ++g) {
      for (int h = 0; h <= g; ++h) {
        double d = 0;
        for (int k = 0; k < stages; ++k) d += border[g][k].dot(bsol[h][k]);
        schur(g, h) = schur(h, g) = corner(g, h) - d;
      }
    }
    if (!schur.allFinite()) return false;
    schur_llt.compute(schur);
    return schur_llt.info() == Eigen::Success;
  }
  // solves in place; x has stages + 1 blocks, the last holding the globals
  void solve(Vec* x) {
    kkt.solve(x);
    if (ng == 0) return;
    for (int g = 0; g < ng; ++g) {
      double d = 0;
      for (int k = 0; k < stages; ++k) d += border[g][k].dot(x[k]);
      gtmp(g) = x[stages](g) - d;
    }
    schur_llt.solveInPlace(gtmp);
    for (int g = 0; g < ng; ++g) {
      for (int k = 0; k < stages; ++k) x[k] -= gtmp(g) * bsol[g][k];
      x[stages](g) = gtmp(g);
    }
  }
  // y = K x over the blocks and the border
  void multiply(const Vec* x, Vec* y) {
    kkt.multiply(x, y);
    y[stages].setZero();
    for (int g = 0; g < ng; ++g) {
      double d = 0;
      for (int k = 0; k < stages; ++k) {
        y[k] += x[stages](g) * border[g][k];
        d += border[g][k].dot(x[k]);
      }
      y[stages](g) = d + corner.row(g).head(ng).transpose().dot(x[stages].head(ng));
    }
  }
  static_assert(sizeof(Vec) == NB * sizeof(double), "KKT vectors are indexed as one flat array");
};

template <int NX, int NE>
StructuredIpm<NX, NE>::StructuredIpm(StructuredIpmSettings s) : s_(s), w_(new Work) {}

template <int NX, int NE>
StructuredIpm<NX, NE>::~StructuredIpm() = default;

template <int NX, int NE>
bool StructuredIpm<NX, NE>::setup(StageProgram& prog, std::string* error) {
  Work& w = *w_;
  constexpr int NB = Work::NB;
  auto fail = [&](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  w.n = prog.numVars();
  w.m = prog.numRows();
  w.stages = prog.numStages();
  if (w.n <= 0 || w.stages <= 0) return fail("empty program");
  const int n = w.n, m = w.m, K = w.stages;
  w.kidx.assign(n, 0);
  w.used.assign(static_cast<size_t>(K) * NB, 0);
  std::vector<int> vst(n), vsl(n);
  w.ng = 0;
  std::vector<char> gused(NB, 0);
  for (int i = 0; i < n; ++i) {
    vst[i] = prog.varStage(i);
    vsl[i] = prog.varSlot(i);
    if (vst[i] == -1) {
      // a global variable: its slot is its index in the border
      if (vsl[i] < 0 || vsl[i] >= NB || gused[vsl[i]]) return fail("global variable " + std::to_string(i) + " has a bad or repeated index");
      gused[vsl[i]] = 1;
      w.ng = std::max(w.ng, vsl[i] + 1);
      continue;
    }
    if (vst[i] < 0 || vst[i] >= K || vsl[i] < 0 || vsl[i] >= NX) return fail("variable " + std::to_string(i) + " outside the stages");
  }
  for (int g = 0; g < w.ng; ++g) {
    if (!gused[g]) return fail("the global variables' indices have a gap");
  }
  auto global = [&](int i) { return vst[i] == -1; };
  w.nj = prog.jacobianNonzeros();
  w.nh = prog.hessianNonzeros();
  w.jrow.resize(w.nj);
  w.jcol.resize(w.nj);
  w.jval.resize(w.nj);
  w.hrow.resize(w.nh);
  w.hcol.resize(w.nh);
  w.hval.resize(w.nh);
  if (!prog.jacobianStructure(w.jrow.data(), w.jcol.data())) return fail("Jacobian structure callback failed");
  if (!prog.hessianStructure(w.hrow.data(), w.hcol.data())) return fail("Hessian structure callback failed");
  // the slots through which a stage couples to the previous one (variables in a row of the previous stage
  // or in a Hessian entry with one of its variables) go first in the KKT block: the factorisation then
  // carries only those rows of the sub-diagonal blocks
  std::array<char, NX> coupled{};
  for (int e = 0; e < w.nj; ++e) {
    const int r = w.jrow[e], c = w.jcol[e];
    if (r < 0 || r >= m || c < 0 || c >= n) return fail("Jacobian entry out of range");
    if (!global(c) && vst[c] == prog.rowStage(r) + 1) coupled[vsl[c]] = 1;
  }
  for (int e = 0; e < w.nh; ++e) {
    const int a = w.hrow[e], b = w.hcol[e];
    if (a < 0 || a >= n || b < 0 || b >= n) return fail("Hessian entry out of range");
    if (!global(a) && !global(b) && vst[a] != vst[b]) coupled[vst[a] > vst[b] ? vsl[a] : vsl[b]] = 1;
  }
  std::array<int, NX> slot_of{};
  int nc = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (int sl = 0; sl < NX; ++sl) {
      if (coupled[sl] == (pass == 0)) slot_of[sl] = nc++;
    }
  }
  nc = 0;
  for (int sl = 0; sl < NX; ++sl) nc += coupled[sl];
  w.kkt.setCoupledRows(nc);
  for (int i = 0; i < n; ++i) {
    const int st = vst[i], sl = vsl[i];
    if (global(i)) {
      w.kidx[i] = K * NB + sl;
      continue;
    }
    w.kidx[i] = st * NB + slot_of[sl];
    if (w.used[w.kidx[i]]) return fail("two variables share stage " + std::to_string(st) + " slot " + std::to_string(sl));
    w.used[w.kidx[i]] = 1;
  }
  w.xl.resize(n);
  w.xu.resize(n);
  w.gl.resize(m);
  w.gu.resize(m);
  if (!prog.bounds(w.xl.data(), w.xu.data(), w.gl.data(), w.gu.data())) return fail("bounds callback failed");
  w.fixed.assign(n, 0);
  w.has_xl.assign(n, 0);
  w.has_xu.assign(n, 0);
  w.ncomp = 0;
  for (int i = 0; i < n; ++i) {
    if (w.xl[i] > w.xu[i]) return fail("variable " + std::to_string(i) + " has empty bounds");
    if (w.xl[i] == w.xu[i]) {
      w.fixed[i] = 1;
      continue;
    }
    w.has_xl[i] = w.xl[i] > -kNoBound;
    w.has_xu[i] = w.xu[i] < kNoBound;
    w.ncomp += w.has_xl[i] + w.has_xu[i];
  }
  w.eq.assign(m, 0);
  w.has_gl.assign(m, 0);
  w.has_gu.assign(m, 0);
  w.yidx.assign(m, -1);
  std::vector<int> eq_count(K, 0);
  for (int r = 0; r < m; ++r) {
    const int st = prog.rowStage(r);
    if (st < 0 || st >= K) return fail("row " + std::to_string(r) + " outside the stages");
    if (w.gl[r] > w.gu[r]) return fail("row " + std::to_string(r) + " has empty bounds");
    if (w.gl[r] == w.gu[r]) {
      w.eq[r] = 1;
      if (eq_count[st] >= NE) return fail("more than NE equality rows in stage " + std::to_string(st));
      w.yidx[r] = st * NB + NX + eq_count[st]++;
      w.used[w.yidx[r]] = 1;
      continue;
    }
    w.has_gl[r] = w.gl[r] > -kNoBound;
    w.has_gu[r] = w.gu[r] < kNoBound;
    w.ncomp += w.has_gl[r] + w.has_gu[r];
  }
  // rows may only reach their own stage and the next; the Hessian only neighbouring stages
  std::vector<int> row_count(m + 1, 0);
  for (int e = 0; e < w.nj; ++e) {
    const int r = w.jrow[e], c = w.jcol[e];
    const int d = global(c) ? 0 : vst[c] - prog.rowStage(r);
    if (d < 0 || d > 1) return fail("row " + std::to_string(r) + " reaches beyond its stage and the next");
    ++row_count[r + 1];
  }
  for (int r = 0; r < m; ++r) row_count[r + 1] += row_count[r];
  {
    // the callback's entries by row, then each row's free columns once, in the order they first appear
    std::vector<int> by_row(w.nj), fill(row_count.begin(), row_count.end() - 1);
    for (int e = 0; e < w.nj; ++e) by_row[fill[w.jrow[e]]++] = e;
    std::vector<int> seen(n, -1);  // CSR position of a column in the current row
    w.csr_ptr.assign(m + 1, 0);
    w.csr_col.clear();
    w.csr_of.assign(w.nj, -1);
    for (int r = 0; r < m; ++r) {
      const int row_start = static_cast<int>(w.csr_col.size());
      for (int p = row_count[r]; p < row_count[r + 1]; ++p) {
        const int e = by_row[p], c = w.jcol[e];
        if (w.fixed[c]) continue;
        if (seen[c] < row_start) {
          seen[c] = static_cast<int>(w.csr_col.size());
          w.csr_col.push_back(c);
        }
        w.csr_of[e] = seen[c];
      }
      w.csr_ptr[r + 1] = static_cast<int>(w.csr_col.size());
    }
    w.csr_kkt.resize(w.csr_col.size());
    for (size_t p = 0; p < w.csr_col.size(); ++p) w.csr_kkt[p] = w.kidx[w.csr_col[p]];
    w.csr_val.assign(w.csr_col.size(), 0.0);
    const int nnz = static_cast<int>(w.csr_col.size());
    w.csc_ptr.assign(n + 1, 0);
    for (int c : w.csr_col) ++w.csc_ptr[c + 1];
    for (int i = 0; i < n; ++i) w.csc_ptr[i + 1] += w.csc_ptr[i];
    std::vector<int> next(w.csc_ptr.begin(), w.csc_ptr.end() - 1);
    w.csc_row.resize(nnz);
    w.csc_of.resize(nnz);
    for (int r = 0; r < m; ++r) {
      for (int p = w.csr_ptr[r]; p < w.csr_ptr[r + 1]; ++p) {
        const int at = next[w.csr_col[p]]++;
        w.csc_row[at] = r;
        w.csc_of[p] = at;
      }
    }
    w.csc_val.assign(nnz, 0.0);
  }
  for (int e = 0; e < w.nh; ++e) {
    if (!global(w.hrow[e]) && !global(w.hcol[e]) && std::abs(vst[w.hrow[e]] - vst[w.hcol[e]]) > 1) return fail("Hessian couples stages that are not neighbours");
  }
  for (auto* v : {&w.x, &w.sxl, &w.sxu, &w.zl, &w.zu, &w.grad, &w.rx, &w.sigx, &w.cl, &w.cu, &w.isxl, &w.isxu, &w.dx, &w.dzl, &w.dzu})
    v->assign(n, 0.0);
  for (auto* v : {&w.s, &w.ssl, &w.ssu, &w.y, &w.vl, &w.vu, &w.g, &w.rs, &w.rp, &w.lam, &w.sigs, &w.q, &w.cr, &w.issl, &w.issu, &w.cvl, &w.cvu, &w.ds, &w.dy,
                  &w.dvl, &w.dvu})
    v->assign(m, 0.0);
  w.kkt.resize(K);
  // one block more than the stages: the globals' part of every KKT vector
  for (auto* v : {&w.rhs, &w.sol, &w.res, &w.corr, &w.regd}) v->assign(K + 1, Work::Vec::Zero());
  w.border.assign(w.ng, typename Work::Kkt::Vecs(K, Work::Vec::Zero()));
  w.bsol.assign(w.ng, typename Work::Kkt::Vecs(K, Work::Vec::Zero()));
  w.schur.setZero(w.ng, w.ng);
  w.schur_llt = Eigen::LLT<Eigen::MatrixXd>(w.ng);  // sized here: the solve allocates nothing
  w.gtmp.setZero(w.ng);
  // the KKT targets of every entry
  w.fixed_diag.clear();
  for (int b = 0; b < K * NB; ++b) {
    if (!w.used[b]) w.fixed_diag.emplace_back(&w.kkt.diag(b / NB)(b % NB, b % NB), (b % NB) < NX ? 1.0 : -1.0);
  }
  w.xdiag.assign(n, nullptr);
  for (int i = 0; i < n; ++i) {
    const int I = w.kidx[i];
    double* d = I >= K * NB ? &w.corner(I - K * NB, I - K * NB) : &w.kkt.diag(I / NB)(I % NB, I % NB);
    if (w.fixed[i]) {
      w.fixed_diag.emplace_back(d, 1.0);
    } else {
      w.xdiag[i] = d;
    }
  }
  w.htgt.assign(w.nh, nullptr);
  for (int e = 0; e < w.nh; ++e) {
    const int a = w.hrow[e], b = w.hcol[e];
    if (!w.fixed[a] && !w.fixed[b]) w.htgt[e] = w.target(w.kidx[a], w.kidx[b]);
  }
  w.jtgt.assign(w.csr_col.size(), nullptr);
  w.ydiag.assign(m, nullptr);
  w.pairs.clear();
  for (int r = 0; r < m; ++r) {
    const int p0 = w.csr_ptr[r], p1 = w.csr_ptr[r + 1];
    if (w.eq[r]) {
      const int Y = w.yidx[r];
      w.ydiag[r] = &w.kkt.diag(Y / NB)(Y % NB, Y % NB);
      for (int p = p0; p < p1; ++p) w.jtgt[p] = w.target(Y, w.csr_kkt[p]);
      continue;
    }
    for (int p = p0; p < p1; ++p) {
      for (int q = p; q < p1; ++q) w.pairs.push_back(w.target(w.csr_kkt[p], w.csr_kkt[q]));
    }
  }
  return true;
}

template <int NX, int NE>
bool StructuredIpm<NX, NE>::refreshBounds(StageProgram& prog, std::string* error) {
  Work& w = *w_;
  auto fail = [&](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (w.xl.empty() && w.gl.empty()) return fail("refreshBounds before setup");
  if (!prog.bounds(w.xl.data(), w.xu.data(), w.gl.data(), w.gu.data())) return fail("bounds callback failed");
  // the KKT layout depends on which bounds exist and which rows are equalities: those must not change
  for (int i = 0; i < w.n; ++i) {
    const bool fixed = w.xl[i] == w.xu[i];
    if (w.xl[i] > w.xu[i]) return fail("variable " + std::to_string(i) + " has empty bounds");
    if (fixed != static_cast<bool>(w.fixed[i]) ||
        (!fixed && ((w.xl[i] > -kNoBound) != static_cast<bool>(w.has_xl[i]) ||
                    (w.xu[i] < kNoBound) != static_cast<bool>(w.has_xu[i])))) {
      return fail("variable " + std::to_string(i) + " changed the kind of its bounds");
    }
  }
  for (int r = 0; r < w.m; ++r) {
    const bool eq = w.gl[r] == w.gu[r];
    if (w.gl[r] > w.gu[r]) return fail("row " + std::to_string(r) + " has empty bounds");
    if (eq != static_cast<bool>(w.eq[r]) ||
        (!eq && ((w.gl[r] > -kNoBound) != static_cast<bool>(w.has_gl[r]) ||
                 (w.gu[r] < kNoBound) != static_cast<bool>(w.has_gu[r])))) {
      return fail("row " + std::to_string(r) + " changed the kind of its bounds");
    }
  }
  return true;
}

template <int NX, int NE>
StructuredIpmResult StructuredIpm<NX, NE>::solve(StageProgram& prog, IpmPoint* point, bool warm_start) {
  using clock = std::chrono::steady_clock;
  Work& w = *w_;
  constexpr int NB = Work::NB;
  const int n = w.n, m = w.m, K = w.stages;
  StructuredIpmResult res;
  timing_ = StructuredIpmTiming{};
  auto numerical = [&](const char* what) {
    res.status = SolveStatus::NumericalError;
    res.message = what;
  };

  // ---- starting point
  const bool warm = warm_start && point && point->valid() && static_cast<int>(point->x.size()) == n &&
                    static_cast<int>(point->lambda.size()) == m && static_cast<int>(point->z_lower.size()) == n &&
                    static_cast<int>(point->z_upper.size()) == n;
  const double push = warm ? s_.warm_push : s_.bound_push;
  if (warm) {
    std::copy(point->x.begin(), point->x.end(), w.x.begin());
  } else if (!prog.startingPoint(w.x.data())) {
    numerical("starting point callback failed");
    return res;
  }
  auto interior = [&](double v, double lo, double hi, bool hl, bool hu) {
    const double range = hl && hu ? hi - lo : 1e300;
    const double pl = hl ? std::min(push * std::max(1.0, std::fabs(lo)), 0.5 * range) : 0;
    const double pu = hu ? std::min(push * std::max(1.0, std::fabs(hi)), 0.5 * range) : 0;
    if (hl) v = std::max(v, lo + pl);
    if (hu) v = std::min(v, hi - pu);
    return v;
  };
  for (int i = 0; i < n; ++i) {
    if (w.fixed[i]) {
      w.x[i] = w.xl[i];
      w.zl[i] = w.zu[i] = 0;
      continue;
    }
    w.x[i] = interior(w.x[i], w.xl[i], w.xu[i], w.has_xl[i], w.has_xu[i]);
    w.zl[i] = w.has_xl[i] ? (warm ? std::max(point->z_lower[i], 0.0) : 1.0) : 0;
    w.zu[i] = w.has_xu[i] ? (warm ? std::max(point->z_upper[i], 0.0) : 1.0) : 0;
  }
  if (!prog.rows(w.x.data(), w.g.data())) {
    numerical("row evaluation failed at the starting point");
    return res;
  }
  for (int r = 0; r < m; ++r) {
    if (w.eq[r]) {
      w.s[r] = w.gl[r];
      w.y[r] = warm ? -point->lambda[r] : 0;
      w.vl[r] = w.vu[r] = 0;
      continue;
    }
    w.s[r] = interior(w.g[r], w.gl[r], w.gu[r], w.has_gl[r], w.has_gu[r]);
    const double yr = warm ? -point->lambda[r] : 0;
    w.vl[r] = w.has_gl[r] ? (warm ? std::max(yr, 0.0) : 1.0) : 0;
    w.vu[r] = w.has_gu[r] ? (warm ? std::max(-yr, 0.0) : 1.0) : 0;
    w.y[r] = w.vl[r] - w.vu[r];
  }
  if (warm) {
    // keep every complementarity product at warm_mu or above, so that the barrier can still move the point:
    // of a bound's slack and multiplier the larger stays and the smaller rises (both to sqrt(warm_mu) when
    // both are small), so that neither residual moves by more than that smaller one. Raising the multiplier
    // of an active bound instead (slack pushed to warm_push) put 0.1 into the dual residual on P2.
    // Inactive bounds and rows (slack at least warm_inactive_slack) also get their multiplier raised to
    // warm_mu_inactive / slack: with multipliers of ~warm_mu / slack the primal block is nearly flat where
    // nothing is active, and the dual residual that the new program leaves at the old point (P2's refit of
    // the DC rows) turned into steps of ~100 rad in a tube vertex there, which the fraction to the boundary
    // cut to ~1e-3 for the first iterations
    const double mu_w = s_.warm_mu, sq = std::sqrt(mu_w);
    const double mu_i = s_.nonconvex ? 0.0 : s_.warm_mu_inactive, t_i = s_.warm_inactive_slack;
    auto centre = [&](double* t, double* z) {
      if (*t * *z < mu_w) {
        if (*z >= sq) {
          *t = mu_w / *z;
        } else if (*t >= sq) {
          *z = mu_w / *t;
        } else {
          *t = std::max(*t, sq);
          *z = std::max(*z, sq);
        }
      }
      if (mu_i > 0 && *t >= t_i) *z = std::max(*z, mu_i / *t);
    };
    for (int i = 0; i < n; ++i) {
      if (w.fixed[i]) continue;
      double t;
      if (w.has_xl[i]) {
        t = w.x[i] - w.xl[i];
        centre(&t, &w.zl[i]);
        w.x[i] = w.xl[i] + t;
      }
      if (w.has_xu[i]) {
        t = w.xu[i] - w.x[i];
        centre(&t, &w.zu[i]);
        w.x[i] = w.xu[i] - t;
      }
      w.x[i] = interior(w.x[i], w.xl[i], w.xu[i], w.has_xl[i], w.has_xu[i]);
    }
    for (int r = 0; r < m; ++r) {
      if (w.eq[r]) continue;
      double t;
      if (w.has_gl[r]) {
        t = w.s[r] - w.gl[r];
        centre(&t, &w.vl[r]);
        w.s[r] = w.gl[r] + t;
      }
      if (w.has_gu[r]) {
        t = w.gu[r] - w.s[r];
        centre(&t, &w.vu[r]);
        w.s[r] = w.gu[r] - t;
      }
      w.s[r] = interior(w.s[r], w.gl[r], w.gu[r], w.has_gl[r], w.has_gu[r]);
      w.y[r] = w.vl[r] - w.vu[r];
    }
  }

  for (int i = 0; i < n; ++i) {
    w.sxl[i] = w.x[i] - w.xl[i];
    w.sxu[i] = w.xu[i] - w.x[i];
  }
  for (int r = 0; r < m; ++r) {
    w.ssl[r] = w.s[r] - w.gl[r];
    w.ssu[r] = w.gu[r] - w.s[r];
  }
  double reg_p = s_.reg_primal, reg_d = s_.reg_dual;
  double reg_p_last = 0;  // nonconvex: the last iteration's inertia correction
  double mu_b = 0.1;      // nonconvex: the barrier parameter (IPOPT's mu_init)
  const double ncomp = std::max(1, w.ncomp);
  double pinf = 0, dinf = 0, cinf = 0, mu = 0;
  double pinf_hist[6] = {0, 0, 0, 0, 0, 0};
  double pinf_best = 1e300, pinf_best_before = 1e300;
  double ap_hist[6] = {1, 1, 1, 1, 1, 1};  // primal step lengths of the last six iterations
  int it = 0;
  for (;; ++it) {
    // ---- evaluate
    auto t0 = clock::now();
    for (int r = 0; r < m; ++r) w.lam[r] = w.eq[r] ? -w.y[r] : -(w.vl[r] - w.vu[r]);
    if (!prog.gradient(w.x.data(), w.grad.data()) || !prog.rows(w.x.data(), w.g.data()) ||
        !prog.jacobianValues(w.x.data(), w.jval.data()) ||
        !prog.hessianValues(w.x.data(), 1.0, w.lam.data(), w.hval.data())) {
      numerical("function evaluation failed");
      break;
    }
    // the Jacobian's values in row order, repeated entries merged
    std::fill(w.csr_val.begin(), w.csr_val.end(), 0.0);
    for (int e = 0; e < w.nj; ++e) {
      if (w.csr_of[e] >= 0) w.csr_val[w.csr_of[e]] += w.jval[e];
    }
    for (size_t p = 0; p < w.csr_val.size(); ++p) w.csc_val[w.csc_of[p]] = w.csr_val[p];
    timing_.eval_s += seconds(t0, clock::now());
    // slack reset: an inequality row's slack is only an auxiliary, so where g(x) itself lies inside the
    // row's bounds and no nearer to them than slack_reset times the slack's own distance, the slack moves
    // to g(x) and the row's residual vanishes. On P2 the residual of inactive rows (36)-(37), kept up by
    // the rows' curvature along long damped steps, otherwise outlived the complementarity by ~10 iterations.
    // Not where the complementarity product would rise above both its old value and 10 mu: an active row
    // that g(x) left by curvature would undo the barrier's progress
    if (s_.slack_reset > 0 && !s_.nonconvex && it > 0) {
      const double kr = s_.slack_reset, cap = 10 * mu;
      for (int r = 0; r < m; ++r) {
        if (w.eq[r] || (!w.has_gl[r] && !w.has_gu[r])) continue;
        const double g = w.g[r];
        const double dl = w.has_gl[r] ? g - w.gl[r] : 0, du = w.has_gu[r] ? w.gu[r] - g : 0;
        if ((w.has_gl[r] && !(dl >= kr * w.ssl[r] && w.vl[r] * dl <= std::max(cap, w.vl[r] * w.ssl[r]))) ||
            (w.has_gu[r] && !(du >= kr * w.ssu[r] && w.vu[r] * du <= std::max(cap, w.vu[r] * w.ssu[r])))) {
          continue;
        }
        w.s[r] = g;
        if (w.has_gl[r]) w.ssl[r] = dl;
        if (w.has_gu[r]) w.ssu[r] = du;
      }
    }
    // ---- residuals; in the same passes the condensation (reciprocal slacks, sigma = z / slack) and the
    // complementarity products, the predictor's right-hand sides (cl, cu, cvl, cvu)
    for (int i = 0; i < n; ++i) {
      double v = w.fixed[i] ? 0 : w.grad[i] - w.zl[i] + w.zu[i];
      for (int j = w.csc_ptr[i]; j < w.csc_ptr[i + 1]; ++j) v -= w.csc_val[j] * w.y[w.csc_row[j]];
      w.rx[i] = v;
    }
    pinf = dinf = cinf = 0;
    double comp_sum = 0, dual_sum = 0, nu = 0, gmax = 1;
    // one bound's complementarity s z, into the sums and the worst product; its reciprocal slack
    const auto complementarity = [&](double slack, double mult, double* c, double* inv) {
      *c = slack * mult;
      *inv = 1 / slack;
      comp_sum += *c;
      cinf = std::max(cinf, *c);
      dual_sum += mult;
    };
    for (int i = 0; i < n; ++i) {
      dinf = std::max(dinf, std::fabs(w.rx[i]));
      nu = std::max({nu, w.zl[i], w.zu[i]});
      gmax = std::max(gmax, std::fabs(w.grad[i]));
      double sg = 0;
      w.cl[i] = w.cu[i] = w.isxl[i] = w.isxu[i] = 0;
      if (w.has_xl[i]) {
        complementarity(w.sxl[i], w.zl[i], &w.cl[i], &w.isxl[i]);
        sg += w.zl[i] * w.isxl[i];
      }
      if (w.has_xu[i]) {
        complementarity(w.sxu[i], w.zu[i], &w.cu[i], &w.isxu[i]);
        sg += w.zu[i] * w.isxu[i];
      }
      w.sigx[i] = sg;
    }
    for (int r = 0; r < m; ++r) {
      double sg = 0;
      nu = std::max({nu, std::fabs(w.y[r]), w.vl[r], w.vu[r]});
      w.cvl[r] = w.cvu[r] = w.issl[r] = w.issu[r] = 0;
      if (w.eq[r]) {
        w.rs[r] = 0;
        w.rp[r] = w.g[r] - w.gl[r];
        dual_sum += std::fabs(w.y[r]);
      } else {
        w.rs[r] = w.y[r] - w.vl[r] + w.vu[r];
        // against the slack kept apart from its bound (a slack below the bound's ulp would vanish in s - g_l)
        w.rp[r] = w.has_gl[r] ? (w.g[r] - w.gl[r]) - w.ssl[r] : w.has_gu[r] ? (w.g[r] - w.gu[r]) + w.ssu[r] : 0;
        dinf = std::max(dinf, std::fabs(w.rs[r]));
        if (w.has_gl[r]) {
          complementarity(w.ssl[r], w.vl[r], &w.cvl[r], &w.issl[r]);
          sg += w.vl[r] * w.issl[r];
        }
        if (w.has_gu[r]) {
          complementarity(w.ssu[r], w.vu[r], &w.cvu[r], &w.issu[r]);
          sg += w.vu[r] * w.issu[r];
        }
      }
      w.sigs[r] = sg;
      pinf = std::max(pinf, std::fabs(w.rp[r]));
    }
    mu = comp_sum / ncomp;
    if (!std::isfinite(pinf) || !std::isfinite(dinf) || !std::isfinite(mu)) {
      numerical("non-finite iterate");
      break;
    }
    const double sd = std::max(100.0, dual_sum / std::max(1, w.ncomp + m)) / 100;
    const double sc = std::max(100.0, dual_sum / ncomp) / 100;
    res.primal_infeasibility = pinf;
    res.dual_infeasibility = dinf / sd;
    res.complementarity = cinf / sc;
    if (pinf <= s_.feas_tol && dinf <= s_.tol * sd && cinf <= s_.tol * sc) {
      res.status = SolveStatus::Solved;
      break;
    }
    // a stalled primal residual while the barrier has vanished and the primal steps are short, never close
    // to feasible: a point of least infeasibility. Long steps with a stalled residual are no such point: on
    // P2 the active set of the tube rows still moves along the path a few stages per iteration after the
    // complementarity has converged, and the curvature of the concave rows (36)-(37) along those steps keeps
    // the residual at ~1e-3 until the front reaches the start
    pinf_hist[it % 6] = pinf;
    pinf_best = std::min(pinf_best, pinf);
    if (it >= 6) {
      const double before = pinf_hist[(it + 1) % 6];
      pinf_best_before = std::min(pinf_best_before, before);
      const double recent = *std::min_element(pinf_hist, pinf_hist + 6);
      const double ap_recent = *std::max_element(ap_hist, ap_hist + 6);
      if (ap_recent < 0.1 && cinf <= s_.tol * sc && pinf_best > s_.feas_tol * s_.acceptable_factor && recent > 0.9 * pinf_best_before) {
        res.status = SolveStatus::Infeasible;
        res.message = "the row residual stalls at " + std::to_string(pinf) + " while complementarity has converged";
        break;
      }
    }
    bool weak_certificate = false;
    // ---- infeasibility: diverging multipliers that certify (Farkas) the linearised rows empty
    {
      // nu, the largest multiplier, and gmax, the largest gradient entry (at least 1), came with the residuals
      if (nu > s_.infeasible_dual * gmax) {
        // A = J^T (v_l - v_u + y_E) + z_l - z_u and c0 = sum of multipliers times the rows' slack; A ~ 0
        // with c0 < 0 proves that no point satisfies the linearised rows, a superset of the feasible set
        std::fill(w.dx.begin(), w.dx.end(), 0.0);
        for (int r = 0; r < m; ++r) {
          const double mult = w.eq[r] ? w.y[r] : w.vl[r] - w.vu[r];
          for (int p = w.csr_ptr[r]; p < w.csr_ptr[r + 1]; ++p) w.dx[w.csr_col[p]] += w.csr_val[p] * mult;
        }
        double amax = 0, c0 = 0;
        for (int i = 0; i < n; ++i) {
          if (w.fixed[i]) continue;
          amax = std::max(amax, std::fabs(w.dx[i] + w.zl[i] - w.zu[i]));
          if (w.has_xl[i]) c0 += w.zl[i] * w.sxl[i];
          if (w.has_xu[i]) c0 += w.zu[i] * w.sxu[i];
        }
        for (int r = 0; r < m; ++r) {
          if (w.eq[r]) c0 += w.y[r] * (w.g[r] - w.gl[r]);
          if (w.has_gl[r]) c0 += w.vl[r] * (w.g[r] - w.gl[r]);
          if (w.has_gu[r]) c0 += w.vu[r] * (w.gu[r] - w.g[r]);
        }
        amax /= nu;
        c0 /= nu;
        weak_certificate = c0 < -1e-9 && amax <= 1e-1 * -c0;
        if (c0 < -1e-9 && amax <= 1e-3 * -c0) {
          res.status = SolveStatus::Infeasible;
          // of a nonconvex program's linearisation only: no feasible point near this one, not a proof
          res.message = s_.nonconvex ? "the multipliers diverge: the rows linearised here cannot be satisfied (a local "
                                       "certificate: the program is nonconvex)"
                                     : "the multipliers diverge and certify that the rows cannot be satisfied";
          break;
        }
      }
    }
    if (it >= s_.max_iter) {
      const double f = s_.acceptable_factor;
      const bool acceptable = pinf <= s_.feas_tol * f && dinf <= s_.tol * f * sd && cinf <= s_.tol * f * sc;
      res.status = acceptable ? SolveStatus::Inaccurate : SolveStatus::IterationLimit;
      break;
    }
    if (prog.stopRequested()) {
      res.cancelled = true;
      res.status = SolveStatus::IterationLimit;
      res.message = "stopped on request";
      break;
    }

    // ---- condensed KKT matrix
    t0 = clock::now();
    bool factored = false;
    const int attempts = s_.nonconvex ? 40 : 8;
    for (int attempt = 0; attempt < attempts && !factored; ++attempt) {
      w.setZero();
      double* regd = w.flat(w.regd);
      std::fill(regd, regd + (K + 1) * NB, 0.0);
      for (const auto& [ptr, v] : w.fixed_diag) *ptr = v;
      for (int i = 0; i < n; ++i) {
        if (!w.xdiag[i]) continue;
        *w.xdiag[i] += w.sigx[i] + reg_p;
        regd[w.kidx[i]] = reg_p;
      }
      for (int e = 0; e < w.nh; ++e) {
        if (w.htgt[e]) *w.htgt[e] += w.hval[e];
      }
      double* const* t = w.pairs.data();
      for (int r = 0; r < m; ++r) {
        const int p0 = w.csr_ptr[r], p1 = w.csr_ptr[r + 1];
        if (w.eq[r]) {
          *w.ydiag[r] -= reg_d;
          regd[w.yidx[r]] = -reg_d;
          for (int p = p0; p < p1; ++p) *w.jtgt[p] += w.csr_val[p];
          continue;
        }
        const double sg = w.sigs[r];
        if (sg == 0) {
          t += (p1 - p0) * (p1 - p0 + 1) / 2;
          continue;
        }
        for (int p = p0; p < p1; ++p) {
          const double jp = sg * w.csr_val[p];
          for (int qq = p; qq < p1; ++qq) **t++ += jp * w.csr_val[qq];
        }
      }
      auto t1 = clock::now();
      timing_.assemble_s += seconds(t0, t1);
      factored = w.factorize();
      timing_.factor_s += seconds(t1, clock::now());
      ++timing_.factorizations;
      t0 = clock::now();
      // a pivot of the wrong sign: rounding in a nearly singular block; regularise both blocks more
      if (!factored && !s_.nonconvex) {
        reg_p = std::max(reg_p * 100, 1e-8);
        reg_d = std::max(reg_d * 100, 1e-8);
      } else if (!factored) {
        // a nonconvex program: wrong inertia is negative curvature of the Lagrangian. Convexify the primal
        // block, as IPOPT does: start at a third of the last correction (1e-4 without one), but always above
        // the trial that failed, then x8 (x100 the first time). The block LDL^T asks each stage's primal
        // pivots to be positive, a little stricter than IPOPT's inertia count, so it may regularise more.
        // From the fourth failure on the dual block grows too (rank-deficient rows, IPOPT's delta_c)
        if (reg_p <= s_.reg_primal) {
          reg_p = reg_p_last > 0 ? std::max(100 * s_.reg_primal, reg_p_last / 3) : 1e-4;
        } else {
          reg_p *= reg_p_last > 0 ? 8 : 100;
        }
        if (attempt >= 3) reg_d = std::max(reg_d * 100, 1e-8);
        if (reg_p > 1e20) reg_p = 1e20;
      }
    }
    if (!factored) {
      // at the end of a solve, rounding can leave the last digits of the dual residual out of reach while
      // the matrix degenerates; the point is still good to the acceptable tolerance
      const double f = s_.acceptable_factor;
      if (pinf <= s_.feas_tol * f && dinf <= s_.tol * f * sd && cinf <= s_.tol * f * sc) {
        res.status = SolveStatus::Inaccurate;
        res.message = "stopped at the acceptable tolerance: the KKT matrix became too ill-conditioned";
      } else if (weak_certificate || (pinf > s_.feas_tol * f && cinf <= s_.tol * f * sc)) {
        res.status = SolveStatus::Infeasible;
        res.message = "the multipliers diverge (and nearly certify that the rows cannot be satisfied)";
      } else {
        numerical("the KKT matrix could not be factorised (regularisation exhausted)");
      }
      break;
    }

    // ---- one direction for the complementarity right-hand sides (cl, cu, cvl, cvu) less `shift` (the
    // centring target), with the longest steps that keep the fraction `tau` to the boundary
    auto direction = [&](bool refine, double shift, double tau, double* ap, double* ad) {
      auto ts = clock::now();
      double* rhs = w.flat(w.rhs);
      std::fill(rhs, rhs + (K + 1) * NB, 0.0);
      for (int r = 0; r < m; ++r) {
        if (w.eq[r]) {
          rhs[w.yidx[r]] = -w.rp[r];
          w.cr[r] = 0;  // an equality's row is in the KKT matrix, not condensed
          continue;
        }
        double qr = -w.rs[r];
        if (w.has_gl[r]) qr -= (w.cvl[r] - shift) * w.issl[r];
        if (w.has_gu[r]) qr += (w.cvu[r] - shift) * w.issu[r];
        w.q[r] = qr;
        w.cr[r] = qr - w.sigs[r] * w.rp[r];
      }
      for (int i = 0; i < n; ++i) {
        if (w.fixed[i]) continue;
        double v = -w.rx[i];
        if (w.has_xl[i]) v -= (w.cl[i] - shift) * w.isxl[i];
        if (w.has_xu[i]) v += (w.cu[i] - shift) * w.isxu[i];
        for (int j = w.csc_ptr[i]; j < w.csc_ptr[i + 1]; ++j) v += w.csc_val[j] * w.cr[w.csc_row[j]];
        rhs[w.kidx[i]] = v;
      }
      for (int k = 0; k <= K; ++k) w.sol[k] = w.rhs[k];
      w.solve(w.sol.data());
      ++timing_.solves;
      // iterative refinement against the matrix without its static regularisation, while the residual is
      // not yet small against the right-hand side (the predictor only steers the centring: none)
      double rhs_norm = 0;
      for (int k = 0; refine && k <= K; ++k) rhs_norm = std::max(rhs_norm, w.rhs[k].template lpNorm<Eigen::Infinity>());
      for (int rf = 0; refine && rf < s_.refinement_steps; ++rf) {
        w.multiply(w.sol.data(), w.res.data());
        double res_norm = 0;
        for (int k = 0; k <= K; ++k) {
          w.corr[k] = w.rhs[k] - w.res[k] + w.regd[k].cwiseProduct(w.sol[k]);
          res_norm = std::max(res_norm, w.corr[k].template lpNorm<Eigen::Infinity>());
        }
        if (res_norm <= s_.refinement_tol * rhs_norm) break;
        w.solve(w.corr.data());
        ++timing_.solves;
        for (int k = 0; k <= K; ++k) w.sol[k] += w.corr[k];
      }
      // the rest of the direction, row by row and variable by variable, with the step lengths
      const double* sol = w.flat(w.sol);
      double a = 1, b = 1;
      for (int r = 0; r < m; ++r) {
        if (w.eq[r]) {
          w.ds[r] = 0;
          w.dy[r] = -sol[w.yidx[r]];
          w.dvl[r] = w.dvu[r] = 0;
          continue;
        }
        double dsr = w.rp[r];
        for (int p = w.csr_ptr[r]; p < w.csr_ptr[r + 1]; ++p) dsr += w.csr_val[p] * sol[w.csr_kkt[p]];
        w.ds[r] = dsr;
        w.dy[r] = w.q[r] - w.sigs[r] * dsr;
        w.dvl[r] = w.dvu[r] = 0;
        if (w.has_gl[r]) {
          w.dvl[r] = -((w.cvl[r] - shift) + w.vl[r] * dsr) * w.issl[r];
          a = stepTo(w.ssl[r], dsr, tau, a);
          b = stepTo(w.vl[r], w.dvl[r], tau, b);
        }
        if (w.has_gu[r]) {
          w.dvu[r] = -((w.cvu[r] - shift) - w.vu[r] * dsr) * w.issu[r];
          a = stepTo(w.ssu[r], -dsr, tau, a);
          b = stepTo(w.vu[r], w.dvu[r], tau, b);
        }
      }
      for (int i = 0; i < n; ++i) {
        const double dxi = w.fixed[i] ? 0 : sol[w.kidx[i]];
        w.dx[i] = dxi;
        w.dzl[i] = w.dzu[i] = 0;
        if (w.has_xl[i]) {
          w.dzl[i] = -((w.cl[i] - shift) + w.zl[i] * dxi) * w.isxl[i];
          a = stepTo(w.sxl[i], dxi, tau, a);
          b = stepTo(w.zl[i], w.dzl[i], tau, b);
        }
        if (w.has_xu[i]) {
          w.dzu[i] = -((w.cu[i] - shift) - w.zu[i] * dxi) * w.isxu[i];
          a = stepTo(w.sxu[i], -dxi, tau, a);
          b = stepTo(w.zu[i], w.dzu[i], tau, b);
        }
      }
      *ap = a;
      *ad = b;
      timing_.solve_s += seconds(ts, clock::now());
    };

    double ap = 1, ad = 1, sigma = 0;
    if (s_.nonconvex) {
      // ---- a nonconvex program: IPOPT's monotone barrier (Fiacco-McCormick). mu_b falls once the barrier
      // problem is solved to 10 mu_b; one Newton step per iteration towards s z = mu_b. The Mehrotra
      // predictor's estimate of mu from a linearisation misleads far from a solution of a nonconvex program
      auto barrierError = [&]() {
        double e = 0;
        for (int i = 0; i < n; ++i) {
          if (w.has_xl[i]) e = std::max(e, std::fabs(w.cl[i] - mu_b));
          if (w.has_xu[i]) e = std::max(e, std::fabs(w.cu[i] - mu_b));
        }
        for (int r = 0; r < m; ++r) {
          if (w.has_gl[r]) e = std::max(e, std::fabs(w.cvl[r] - mu_b));
          if (w.has_gu[r]) e = std::max(e, std::fabs(w.cvu[r] - mu_b));
        }
        return std::max({res.dual_infeasibility, pinf, e / sc});
      };
      const double mu_min = 0.1 * s_.tol;
      while (mu_b > mu_min && barrierError() <= 10 * mu_b) mu_b = std::max(mu_min, std::min(0.2 * mu_b, std::pow(mu_b, 1.5)));
      sigma = mu_b;
      direction(true, mu_b, std::min(std::max(0.99, 1 - mu_b), 1 - 1e-10), &ap, &ad);
    } else {
      // ---- predictor (affine scaling), on the products themselves
      direction(false, 0.0, 1.0, &ap, &ad);
      // mu after the predictor's step; the corrector's right-hand sides gain its second-order terms
      double mu_aff = 0;
      for (int i = 0; i < n; ++i) {
        if (w.has_xl[i]) {
          mu_aff += (w.sxl[i] + ap * w.dx[i]) * (w.zl[i] + ad * w.dzl[i]);
          w.cl[i] += w.dx[i] * w.dzl[i];
        }
        if (w.has_xu[i]) {
          mu_aff += (w.sxu[i] - ap * w.dx[i]) * (w.zu[i] + ad * w.dzu[i]);
          w.cu[i] -= w.dx[i] * w.dzu[i];
        }
      }
      for (int r = 0; r < m; ++r) {
        if (w.has_gl[r]) {
          mu_aff += (w.ssl[r] + ap * w.ds[r]) * (w.vl[r] + ad * w.dvl[r]);
          w.cvl[r] += w.ds[r] * w.dvl[r];
        }
        if (w.has_gu[r]) {
          mu_aff += (w.ssu[r] - ap * w.ds[r]) * (w.vu[r] + ad * w.dvu[r]);
          w.cvu[r] -= w.ds[r] * w.dvu[r];
        }
      }
      mu_aff /= ncomp;
      sigma = std::clamp(std::pow(mu_aff / std::max(mu, 1e-300), 3), 0.0, 1.0);
      // no closer to the boundary than the tolerance asks for: the KKT matrix degenerates as mu -> 0
      const double target = std::max(sigma * mu, 1e-3 * s_.tol);
      // ---- corrector: centring plus the second-order term of the predictor; fraction to the boundary as
      // IPOPT's max(0.99, 1 - mu), but never onto it
      direction(true, target, std::min(std::max(0.99, 1 - mu), 1 - 1e-10), &ap, &ad);
    }
    ap_hist[it % 6] = ap;
    if (s_.print_level > 0) {
      // sigma: the centring target (Mehrotra) or the barrier parameter (nonconvex)
      std::fprintf(stderr, "%4d  pinf %.2e  dinf %.2e  comp %.2e  mu %.2e  sigma %.2e  reg %.1e  ap %.3f  ad %.3f\n", it,
                   pinf, res.dual_infeasibility, res.complementarity, mu, sigma, reg_p, ap, ad);
    }
    for (int i = 0; i < n; ++i) {
      w.x[i] += ap * w.dx[i];
      w.sxl[i] += ap * w.dx[i];
      w.sxu[i] -= ap * w.dx[i];
      w.zl[i] += ad * w.dzl[i];
      w.zu[i] += ad * w.dzu[i];
    }
    for (int r = 0; r < m; ++r) {
      if (!w.eq[r]) {
        w.s[r] += ap * w.ds[r];
        w.ssl[r] += ap * w.ds[r];
        w.ssu[r] -= ap * w.ds[r];
      }
      // a nonconvex program's equality multipliers move with the primal step, as IPOPT's
      w.y[r] += (s_.nonconvex && w.eq[r] ? ap : ad) * w.dy[r];
      w.vl[r] += ad * w.dvl[r];
      w.vu[r] += ad * w.dvu[r];
    }
    if (s_.nonconvex) {
      // the correction of this iteration is the next one's first guess; each iteration starts without one
      if (reg_p > s_.reg_primal) reg_p_last = reg_p;
      reg_p = s_.reg_primal;
      reg_d = std::max(s_.reg_dual, reg_d * 0.1);
    } else {
      reg_p = std::max(s_.reg_primal, reg_p * 0.1);
      reg_d = std::max(s_.reg_dual, reg_d * 0.1);
    }
  }
  res.iterations = it;
  if (!prog.objective(w.x.data(), &res.objective)) res.objective = NAN;
  if (res.status != SolveStatus::Solved) {
    // the most violated row at the last point
    if (prog.rows(w.x.data(), w.g.data())) {
      for (int r = 0; r < m; ++r) {
        const double v = std::max(w.gl[r] - w.g[r], w.g[r] - w.gu[r]);
        if (v > res.worst_violation) {
          res.worst_violation = v;
          res.worst_row = r;
        }
      }
    }
  }
  if (point) {
    point->x = w.x;
    point->z_lower = w.zl;
    point->z_upper = w.zu;
    point->lambda.resize(m);
    for (int r = 0; r < m; ++r) point->lambda[r] = -w.y[r];
  }
  return res;
}

template class StructuredIpm<6, 2>;
template class StructuredIpm<2, 2>;
template class StructuredIpm<2, 1>;  // P1: (tau_k, E_k) and the dynamics row per stage
template class StructuredIpm<14, 10>;  // the MPC horizon: 10 states and 4 inputs, 10 dynamics rows per stage
template class StructuredIpm<8, 6>;    // the refinement: one node's 8 variables, one step's 6 defects, t_f global

}  // namespace tiltwing
