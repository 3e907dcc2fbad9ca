// Block-tridiagonal symmetric LDL^T without pivoting, for quasi-definite KKT matrices ordered by stage.
#pragma once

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
/// what the regularised interior-point KKT system is. Cost per block: about (7/3) NB^3 flops to factorise and
/// 6 NB^2 to solve; memory 4 NB^2 doubles. Nothing is allocated after resize().
template <int NB>
class BlockTridiagonalLdlt {
 public:
  using Block = Eigen::Matrix<double, NB, NB>;
  using Vec = Eigen::Matrix<double, NB, 1>;
  using Blocks = std::vector<Block, Eigen::aligned_allocator<Block>>;
  using Vecs = std::vector<Vec, Eigen::aligned_allocator<Vec>>;
  using Perm = std::array<int, NB>;

  void resize(int blocks) {
    a_.assign(blocks, Block::Zero());
    b_.assign(blocks > 0 ? blocks - 1 : 0, Block::Zero());
    l_.assign(blocks, Block::Zero());
    c_.assign(blocks > 0 ? blocks - 1 : 0, Block::Zero());
    perm_.assign(blocks, Perm{});
  }
  int blocks() const { return static_cast<int>(a_.size()); }
  void setZero() {
    for (auto& m : a_) m.setZero();
    for (auto& m : b_) m.setZero();
  }
  /// Diagonal block A_k (both triangles are used) and sub-diagonal block B_k = K(k+1, k).
  Block& diag(int k) { return a_[k]; }
  Block& sub(int k) { return b_[k]; }
  const Block& diag(int k) const { return a_[k]; }
  const Block& sub(int k) const { return b_[k]; }

  /// Factorises K. The first `positive` slots of every block must give positive pivots and the rest
  /// negative ones (the inertia of a quasi-definite matrix). A pivot of the wrong sign but below
  /// kPivotTolerance times its diagonal entry (rounding) is perturbed; a larger one, or a non-finite pivot,
  /// returns false, so that the caller can raise its regularisation.
  bool factorize(int positive) {
    const int nb = blocks();
    perturbed_ = 0;
    Block s = a_[0];
    for (int k = 0; k < nb; ++k) {
      if (!ldlInPlace(&s, &perm_[k], positive)) return false;
      l_[k] = s;
      if (k + 1 == nb) break;
      // c_k = B_k S_k^{-1}; S_{k+1} = A_{k+1} - c_k B_k^T
      Block t = b_[k].transpose();
      ldlSolveInPlace(l_[k], perm_[k], &t);
      c_[k] = t.transpose();
      s.noalias() = a_[k + 1] - b_[k] * t;
    }
    return true;
  }

  /// Pivots of the last factorize() that were perturbed to kPivotTolerance times their diagonal entry.
  int perturbedPivots() const { return perturbed_; }
  static constexpr double kPivotTolerance = 1e-14;

  /// Solves K x = r in place (`x` holds r on entry, one vector per block).
  void solve(Vec* x) const {
    const int nb = blocks();
    for (int k = 0; k + 1 < nb; ++k) x[k + 1].noalias() -= c_[k] * x[k];
    for (int k = 0; k < nb; ++k) ldlSolveInPlace(l_[k], perm_[k], &x[k]);
    for (int k = nb - 2; k >= 0; --k) x[k].noalias() -= c_[k].transpose() * x[k + 1];
  }

  /// y = K x with the stored (unfactorised) blocks; for iterative refinement.
  void multiply(const Vec* x, Vec* y) const {
    const int nb = blocks();
    for (int k = 0; k < nb; ++k) {
      y[k].noalias() = a_[k] * x[k];
      if (k > 0) y[k].noalias() += b_[k - 1] * x[k - 1];
      if (k + 1 < nb) y[k].noalias() += b_[k].transpose() * x[k + 1];
    }
  }

  /// Floating-point operations of one factorize() and one solve() for `blocks` blocks (leading terms).
  static double factorFlops(int blocks) {
    const double n = NB;
    // LDL^T n^3/3, S^{-1} B^T with n right-hand sides 2 n^3, the product B_k t 2 n^3
    return blocks * (n * n * n / 3 + 2 * n * n * n + 2 * n * n * n);
  }
  static double solveFlops(int blocks) {
    const double n = NB;
    // two products with c_k (2 n^2 each) and one LDL^T solve (2 n^2)
    return blocks * 6 * n * n;
  }

 private:
  // dense LDL^T with symmetric diagonal pivoting (largest remaining diagonal first, so that the huge
  // entries of active constraints are eliminated before the small ones they would swamp): P S P^T = L D L^T,
  // L unit lower in the strict lower part, D on the diagonal, the permutation in `perm`
  bool ldlInPlace(Block* sp, Perm* perm, int positive) {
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
      for (int i = t + 1; i < NB; ++i) s(i, t) /= d;
      for (int j = t + 1; j < NB; ++j) {
        const double ljd = s(j, t) * d;
        for (int i = j; i < NB; ++i) s(i, j) -= s(i, t) * ljd;
      }
      for (int j = t + 1; j < NB; ++j) {
        for (int i = j + 1; i < NB; ++i) s(j, i) = s(i, j);
      }
    }
    return true;
  }
  template <typename M>
  static void ldlSolveInPlace(const Block& ldl, const Perm& perm, M* x) {
    M y;
    for (int i = 0; i < NB; ++i) y.row(i) = x->row(perm[i]);
    ldl.template triangularView<Eigen::UnitLower>().solveInPlace(y);
    for (int j = 0; j < NB; ++j) y.row(j) /= ldl(j, j);
    ldl.transpose().template triangularView<Eigen::UnitUpper>().solveInPlace(y);
    for (int i = 0; i < NB; ++i) x->row(perm[i]) = y.row(i);
  }

  Blocks a_, b_, l_, c_;
  std::vector<Perm> perm_;
  int perturbed_ = 0;
};

}  // namespace tiltwing
