// Block-tridiagonal symmetric LDL^T (diagonal pivoting inside each block only), for quasi-definite KKT
// matrices ordered by stage.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/StdVector>

namespace tiltwing {

/// A symmetric matrix of K x K blocks of size NB, nonzero only on the block diagonal and the first block
/// sub- and super-diagonals:
///
///   K = [ A_0  B_0^T                ]
///       [ B_0  A_1    B_1^T         ]
///       [      B_1    A_2    ...    ]
///
/// factorised by the block recursion S_0 = A_0, S_{k+1} = A_{k+1} - B_k S_k^{-1} B_k^T, each S_k by a dense
/// LDL^T with diagonal pivoting inside the block. That exists and is stable for quasi-definite matrices (a positive definite
/// block for the primal slots, a negative definite one for the dual slots, in any interleaving), which is
/// what the regularised interior-point KKT system is. Stage-wise programs couple a stage to the previous one
/// through a few of its slots only: setCoupledRows(c) declares that only the first c rows of every B_k are
/// nonzero, and the recursion then works on c x NB couplings instead of NB x NB. Each block also keeps
/// L^{-1} P explicitly, so that a solve is dense products instead of triangular sweeps, chains of dependent
/// updates (on P2 at NB = 8: a solve ~1.5x faster for a factorisation 1.2x slower). Cost per block: about
/// NB^3 / 3 + NB^2 (NB - 1) + c NB^2 + c^2 NB flops to factorise and 4 NB^2 + 4 c NB to solve; memory
/// 4 NB^2 + NB doubles.
/// Nothing is allocated after resize().
template <int NB>
class BlockTridiagonalLdlt {
 public:
  using Block = Eigen::Matrix<double, NB, NB>;
  // row-major: the first rows are contiguous, so that a block of which only the coupled rows are used
  // (B_k, F_k) occupies only their cache lines; and M_k's substitution combines whole rows
  using RowBlock = Eigen::Matrix<double, NB, NB, NB == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
  using Vec = Eigen::Matrix<double, NB, 1>;
  using Blocks = std::vector<Block, Eigen::aligned_allocator<Block>>;
  using Vecs = std::vector<Vec, Eigen::aligned_allocator<Vec>>;
  using Perm = std::array<int, NB>;

  void resize(int blocks) {
    a_.assign(blocks, Block::Zero());
    b_.assign(blocks > 0 ? blocks - 1 : 0, RowBlock::Zero());
    l_.assign(blocks, RowBlock::Zero());
    c_.assign(blocks > 0 ? blocks - 1 : 0, RowBlock::Zero());
    perm_.assign(blocks, Perm{});
    dinv_.assign(blocks, Vec::Zero());
  }
  int blocks() const { return static_cast<int>(a_.size()); }
  /// Zeroes the diagonal blocks and the coupled rows of the sub-diagonal blocks (the others stay zero).
  void setZero() {
    for (auto& m : a_) m.setZero();
    // at least one row: with no coupling the recursions still read row 0 (as the one-row case)
    for (auto& m : b_) m.topRows(std::max(coupled_, 1)).setZero();
  }
  /// Copies the strict lower triangle of every diagonal block onto its upper one, for an assembly that
  /// writes the lower triangle only.
  void mirrorLower() {
    for (auto& a : a_) {
      for (int j = 1; j < NB; ++j)
        for (int i = 0; i < j; ++i) a(i, j) = a(j, i);
    }
  }
  /// Diagonal block A_k (both triangles are used: an assembly into the lower one calls mirrorLower() before
  /// factorize() or multiply()) and sub-diagonal block B_k = K(k+1, k).
  Block& diag(int k) { return a_[k]; }
  RowBlock& sub(int k) { return b_[k]; }
  const Block& diag(int k) const { return a_[k]; }
  const RowBlock& sub(int k) const { return b_[k]; }

  /// Promises that rows c .. NB-1 of every sub-diagonal block are zero (default c = NB: none is).
  void setCoupledRows(int c) { coupled_ = std::clamp(c, 0, NB); }
  int coupledRows() const { return coupled_; }

  /// Factorises K. The first `positive` slots of every block must give positive pivots and the rest
  /// negative ones (the inertia of a quasi-definite matrix). A pivot of the wrong sign but below
  /// kPivotTolerance times its diagonal entry (rounding) is perturbed; a larger one, or a non-finite pivot,
  /// returns false, so that the caller can raise its regularisation.
  bool factorize(int positive) { return factorizeAs<NB>(positive); }

  /// Pivots of the last factorize() that were perturbed to kPivotTolerance times their diagonal entry.
  int perturbedPivots() const { return perturbed_; }
  static constexpr double kPivotTolerance = 1e-14;

  /// Solves K x = r in place (`x` holds r on entry, one vector per block).
  void solve(Vec* x) const { solveAs<NB>(x); }

  /// y = K x with the stored (unfactorised) blocks; for iterative refinement.
  void multiply(const Vec* x, Vec* y) const { multiplyAs<NB>(x, y); }

  /// Floating-point operations of one factorize() and one solve() for `blocks` blocks (leading terms),
  /// with `coupled` rows per sub-diagonal block.
  static double factorFlops(int blocks, int coupled = NB) {
    const double n = NB, c = coupled;
    // LDL^T n^3/3, L^{-1} P n^2 (n - 1), W = L^{-1} P B^T with c right-hand sides c n^2, the update
    // W D^{-1} W^T c^2 n
    return blocks * (n * n * n / 3 + n * n * (n - 1) + c * n * n + c * c * n);
  }
  static double solveFlops(int blocks, int coupled = NB) {
    const double n = NB, c = coupled;
    // the two products with L^{-1} P and its transpose (2 n^2 each), two with the coupling (2 c n each)
    return blocks * (4 * n * n + 4 * c * n);
  }

 private:
  // The factor is K = G diag(D) G^T with G unit lower and banded: its diagonal blocks P_k^T L_k and its
  // sub-diagonal blocks F_k = B_k P_k^T L_k^{-T} D_k^{-1}, of which only the first C rows are nonzero.
  // l_ holds M_k = L_k^{-1} P_k, so that the solve's triangular sweeps inside a block become two dense
  // products (no chain of dependent updates), dinv_ holds D_k^{-1}, c_ holds F_k in its first C rows.
  template <int C>
  bool factorizeAs(int positive) {
    if (C > 1 && C > coupled_) return factorizeAs<(C > 1 ? C - 1 : 1)>(positive);
    const int nb = blocks();
    perturbed_ = 0;
    Block s = a_[0];
    for (int k = 0; k < nb; ++k) {
      if (!ldlInPlace(&s, &perm_[k], &dinv_[k], positive)) return false;
      // one forward substitution on the rows of [P  P B^T] (row i: e_perm(i)^T and column perm(i) of B)
      // gives M = L^{-1} P and W^T = L^{-1} P B^T (NB x C), F = W D^{-1}, S_{k+1} = A_{k+1} - W D^{-1} W^T
      // on the first C slots; row-major, so that the substitution combines whole rows
      const bool coupled_next = k + 1 < nb;  // the last block has no B_k
      Eigen::Matrix<double, NB, NB + C, Eigen::RowMajor> aug;
      aug.setZero();
      for (int i = 0; i < NB; ++i) {
        aug(i, perm_[k][i]) = 1;
        if (coupled_next) aug.row(i).template tail<C>() = b_[k].template topRows<C>().col(perm_[k][i]).transpose();
      }
      for (int j = 0; j < NB; ++j) {
        for (int i = j + 1; i < NB; ++i) aug.row(i) -= s(i, j) * aug.row(j);
      }
      l_[k] = aug.template leftCols<NB>();
      if (k + 1 == nb) break;
      using Coupling = Eigen::Matrix<double, NB, C, C == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
      const Coupling wt = aug.template rightCols<C>();
      Coupling ft;
      for (int i = 0; i < NB; ++i) ft.row(i) = wt.row(i) * dinv_[k](i);
      c_[k].template topRows<C>() = ft.transpose();
      s = a_[k + 1];
      s.template topLeftCorner<C, C>() -= ft.transpose().lazyProduct(wt);
    }
    return true;
  }

  // y = K x, reading only the coupled rows of the sub-diagonal blocks
  template <int C>
  void multiplyAs(const Vec* x, Vec* y) const {
    if (C > 1 && C > coupled_) return multiplyAs<(C > 1 ? C - 1 : 1)>(x, y);
    const int nb = blocks();
    // lazyProduct: Eigen would send an 8 x 8 product through its general kernel, at 3x the cost
    for (int k = 0; k < nb; ++k) {
      y[k] = a_[k].lazyProduct(x[k]);
      if (k > 0) y[k].template head<C>() += b_[k - 1].template topRows<C>().lazyProduct(x[k - 1]);
      if (k + 1 < nb) y[k] += b_[k].template topRows<C>().transpose().lazyProduct(x[k + 1].template head<C>());
    }
  }

  template <int C>
  void solveAs(Vec* x) const {
    if (C > 1 && C > coupled_) return solveAs<(C > 1 ? C - 1 : 1)>(x);
    const int nb = blocks();
    // forward: y_k = M_k (r_k - F_{k-1} y_{k-1}), kept in x_k (in pivoted order)
    for (int k = 0; k < nb; ++k) {
      if (k > 0) {
        // x[k - 1] holds y_{k-1} in pivoted order, as F's columns are
        x[k].template head<C>() -= c_[k - 1].template topRows<C>().lazyProduct(x[k - 1]);
      }
      const Vec y = l_[k].lazyProduct(x[k]);
      x[k] = y;
    }
    // diagonal and backward: x_k = M_k^T (D_k^{-1} y_k - F_k^T x_{k+1})
    for (int k = nb - 1; k >= 0; --k) {
      Vec y = x[k].cwiseProduct(dinv_[k]);
      if (k + 1 < nb) y -= c_[k].template topRows<C>().transpose().lazyProduct(x[k + 1].template head<C>());
      x[k] = l_[k].transpose().lazyProduct(y);
    }
  }

  // dense LDL^T with symmetric diagonal pivoting (largest remaining diagonal first, so that the huge
  // entries of active constraints are eliminated before the small ones they would swamp): P S P^T = L D L^T,
  // L unit lower in the strict lower part, D on the diagonal, the permutation in `perm`
  bool ldlInPlace(Block* sp, Perm* perm, Vec* dinv_out, int positive) {
    Block& s = *sp;
    for (int i = 0; i < NB; ++i) (*perm)[i] = i;
    for (int t = 0; t < NB; ++t) {
      int p = t;
      for (int q = t + 1; q < NB; ++q) {
        if (std::fabs(s(q, q)) > std::fabs(s(p, p))) p = q;
      }
      if (p != t) {
        s.row(t).swap(s.row(p));
        s.col(t).swap(s.col(p));
        std::swap((*perm)[t], (*perm)[p]);
      }
      double d = s(t, t);
      if (!std::isfinite(d)) return false;
      const bool want_positive = (*perm)[t] < positive;
      if (want_positive ? !(d > 0) : !(d < 0)) {
        // a pivot of rounding size and either sign in a nearly singular block: perturb it (static
        // pivoting; iterative refinement recovers the accuracy). A large one is true indefiniteness.
        const double small = kPivotTolerance * std::max(1.0, std::fabs(s(0, 0)));
        if (std::fabs(d) > small) return false;
        d = want_positive ? small : -small;
        s(t, t) = d;
        ++perturbed_;
      }
      // the trailing block in both triangles (the next swaps read rows and columns); column t becomes L.
      // One division per pivot: a division costs as much as a dozen multiplications
      const double dinv = 1 / d;
      (*dinv_out)(t) = dinv;
      for (int j = t + 1; j < NB; ++j) {
        const double ljd = s(t, j) * dinv;
        for (int i = t + 1; i < NB; ++i) s(i, j) -= s(i, t) * ljd;
      }
      for (int i = t + 1; i < NB; ++i) s(i, t) *= dinv;
    }
    return true;
  }

  using RowBlocks = std::vector<RowBlock, Eigen::aligned_allocator<RowBlock>>;
  Blocks a_;
  RowBlocks b_, l_, c_;  // B_k, M_k, F_k
  std::vector<Perm> perm_;
  Vecs dinv_;  // 1 / D_k
  int coupled_ = NB;
  int perturbed_ = 0;
};

}  // namespace tiltwing
