// DC decomposition: Gram matrices against direct polynomial algebra, the closed-form SDP against an
// independent SDP solve (CSDP) and its optimality conditions, convexity of g and h, g - h = f within the
// fit error, and the lookup table against the exact f.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <unistd.h>

extern "C" {
#include <csdp/declarations.h>
}

#include "planner/aerodynamics.h"
#include "planner/dc_decomposition.h"
#include "planner/polynomial.h"

namespace tiltwing {
namespace {

constexpr double kDeg = M_PI / 180;

Eigen::VectorXd monomials(double u, int n) {
  Eigen::VectorXd y(n + 1);
  double pw = 1;
  for (int i = 0; i <= n; ++i, pw *= u) y[i] = pw;
  return y;
}

TEST(DcDecomposition, GramMatricesReproducePolynomialAndSecondDerivative) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  Eigen::VectorXd f(13);
  for (int j = 0; j < 13; ++j) f[j] = d(rng);
  const Eigen::MatrixXd p = gramMatrix(f);
  const Eigen::MatrixXd h = hessianGram(p);
  for (double u : {-0.9, -0.3, 0.0, 0.4, 0.95}) {
    const Eigen::VectorXd y = monomials(u, 6);
    EXPECT_NEAR(y.dot(p * y), polyEval(f, u), 1e-12);
    EXPECT_NEAR(y.dot(h * y), polyDeriv2(f, u), 1e-10);
  }
  // the (28) averaging: p_{i+j} spread evenly over the pairs with that sum
  EXPECT_NEAR(p(0, 6), f[6] / 7, 1e-15);
  EXPECT_NEAR(p(6, 6), f[12], 1e-15);
  EXPECT_NEAR(p(3, 5), f[8] / 5, 1e-15);
}

// ---- an independent SDP solve with CSDP: max -tr X1 s.t. X1 - X2 = A, X1, X2 >= 0 ----
double csdpMinTrace(const Eigen::MatrixXd& a) {
  const int m = static_cast<int>(a.rows());
  // CSDP reads its parameters (and print level) from ./param.csdp
  const std::string dir = ::testing::TempDir() + "csdp_run";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/param.csdp")
      << "axtol=1.0e-9\natytol=1.0e-9\nobjtol=1.0e-9\npinftol=1.0e8\ndinftol=1.0e8\nmaxiter=200\n"
         "minstepfrac=0.90\nmaxstepfrac=0.97\nminstepp=1.0e-8\nminstepd=1.0e-8\nusexzgap=1\ntweakgap=0\n"
         "affine=0\nprintlevel=0\nperturbobj=1\nfastmode=0\n";
  char old[4096];
  if (!getcwd(old, sizeof(old))) return NAN;
  if (chdir(dir.c_str()) != 0) return NAN;

  blockmatrix c;
  c.nblocks = 2;
  c.blocks = static_cast<blockrec*>(std::malloc(3 * sizeof(blockrec)));
  for (int b = 1; b <= 2; ++b) {
    c.blocks[b].blockcategory = MATRIX;
    c.blocks[b].blocksize = m;
    c.blocks[b].data.mat = static_cast<double*>(std::calloc(static_cast<size_t>(m) * m, sizeof(double)));
  }
  for (int i = 1; i <= m; ++i) c.blocks[1].data.mat[ijtok(i, i, m)] = -1.0;
  const int k = m * (m + 1) / 2;
  double* rhs = static_cast<double*>(std::malloc((k + 1) * sizeof(double)));
  constraintmatrix* cons = static_cast<constraintmatrix*>(std::malloc((k + 1) * sizeof(constraintmatrix)));
  int idx = 0;
  for (int i = 1; i <= m; ++i) {
    for (int j = i; j <= m; ++j) {
      ++idx;
      rhs[idx] = a(i - 1, j - 1);
      cons[idx].blocks = nullptr;
      // symmetric entries: an off-diagonal 0.5 contributes X_ij + X_ji = 2 * 0.5 X_ij
      const double w = i == j ? 1.0 : 0.5;
      for (int b = 2; b >= 1; --b) {
        sparseblock* sb = static_cast<sparseblock*>(std::malloc(sizeof(sparseblock)));
        sb->blocknum = b;
        sb->blocksize = m;
        sb->constraintnum = idx;
        sb->next = cons[idx].blocks;
        sb->nextbyblock = nullptr;
        sb->numentries = 1;
        sb->entries = static_cast<double*>(std::malloc(2 * sizeof(double)));
        sb->iindices = static_cast<int*>(std::malloc(2 * sizeof(int)));
        sb->jindices = static_cast<int*>(std::malloc(2 * sizeof(int)));
        sb->entries[1] = b == 1 ? w : -w;
        sb->iindices[1] = i;
        sb->jindices[1] = j;
        sb->issparse = 1;
        cons[idx].blocks = sb;
      }
    }
  }
  blockmatrix x, z;
  double* y = nullptr;
  double pobj = 0, dobj = 0;
  initsoln(2 * m, k, c, rhs, cons, &x, &y, &z);
  const int ret = easy_sdp(2 * m, k, c, rhs, cons, 0.0, &x, &y, &z, &pobj, &dobj);
  free_prob(2 * m, k, c, rhs, cons, x, y, z);
  if (chdir(old) != 0) return NAN;
  return ret == 0 ? -pobj : NAN;
}

TEST(DcDecomposition, ClosedFormSdpMatchesCsdpAndOptimalityConditions) {
  const AircraftParams params;
  DcSettings s;
  DcDecomposition dc(params, s);
  for (const auto& [v, tau] : std::vector<std::pair<double, double>>{{0.5, 1539.6}, {12, 2500}, {35, 600}}) {
    const DcSplitResult r = dc.split(v * v, tau);
    // the SDP data A = H_f, built from the fitted f, normalised so the solver's tolerances are relative
    Eigen::MatrixXd a = hessianGram(gramMatrix(r.f));
    const int m = s.degree / 2;  // the last row/column of H_f is zero; CSDP gets the active block
    Eigen::MatrixXd act = a.topLeftCorner(m, m);
    const double scale = act.norm();
    act /= scale;
    const Eigen::MatrixXd xs = sdpPositivePart(act);
    const double csdp = csdpMinTrace(act);
    ASSERT_TRUE(std::isfinite(csdp));
    EXPECT_NEAR(xs.trace(), csdp, 1e-6 * std::max(1.0, csdp)) << "V = " << v << " tau = " << tau;
    // KKT: dual Z1 = P_-, Z2 = P_+ (projectors), Z1 + Z2 = I, Z1 X = 0, Z2 (X - A) = 0
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(act);
    Eigen::MatrixXd pp = Eigen::MatrixXd::Zero(m, m), pn = Eigen::MatrixXd::Zero(m, m);
    for (int i = 0; i < m; ++i) {
      const Eigen::VectorXd q = es.eigenvectors().col(i);
      (es.eigenvalues()[i] > 0 ? pp : pn) += q * q.transpose();
    }
    EXPECT_LT((pp + pn - Eigen::MatrixXd::Identity(m, m)).norm(), 1e-10);
    EXPECT_LT((pn * xs).norm(), 1e-10);
    EXPECT_LT((pp * (xs - act)).norm(), 1e-10);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ex(xs), exa(xs - act);
    EXPECT_GT(ex.eigenvalues().minCoeff(), -1e-12);
    EXPECT_GT(exa.eigenvalues().minCoeff(), -1e-12);
  }
}

TEST(DcDecomposition, SplitIsConvexAndReproducesF) {
  const AircraftParams params;
  DcSettings s;  // degree 12 on [-30, 80] deg (docs/paper-notes.md)
  DcDecomposition dc(params, s);
  double worst_fit = 0, worst_infl = 0;
  for (double v : {0.5, 2.0, 8.0, 20.0, 40.0}) {
    for (double tau : {0.0, 300.0, 1500.0, 4000.0, 8855.0}) {
      const DcSplitResult r = dc.split(v * v, tau);
      worst_fit = std::max(worst_fit, r.fit_max);
      worst_infl = std::max(worst_infl, r.inflation);
      for (int i = 0; i <= 400; ++i) {
        const double a = s.alpha_lo + (s.alpha_hi - s.alpha_lo) * i / 400;
        const double u = dc.toU(a);
        EXPECT_GE(polyDeriv2(r.pair.g, u), -1e-6 * (1 + std::fabs(polyDeriv2(r.f, u))));
        EXPECT_GE(polyDeriv2(r.pair.h, u), -1e-6 * (1 + std::fabs(polyDeriv2(r.f, u))));
        // g - h is the fitted polynomial exactly, and close to the exact f
        EXPECT_NEAR(polyEval(r.pair.g, u) - polyEval(r.pair.h, u), polyEval(r.f, u), 1e-7 * (1 + std::fabs(polyEval(r.f, u))));
        EXPECT_NEAR(polyEval(r.f, u), normalForce(params, a, v * v, tau), 2.0 * r.fit_max + 1e-9);
      }
    }
  }
  // docs/paper-notes.md: degree 12 over about [-30, 80] deg fits within 25 N with inflation of at most about 50
  EXPECT_LT(worst_fit, 30.0);
  EXPECT_LT(worst_infl, 80.0);
  std::printf("degree 12: worst fit %.3g N, worst curvature inflation %.3g\n", worst_fit, worst_infl);
}

TEST(DcDecomposition, RangeReachingAPoleIsRejected) {
  const AircraftParams params;
  DcSettings s;
  s.alpha_hi = 92 * kDeg;
  EXPECT_THROW(DcDecomposition(params, s), std::invalid_argument);
}

TEST(DcDecomposition, TableInterpolationIsConvexAndCloseToExact) {
  const AircraftParams params;
  DcSettings s;
  DcDecomposition dc(params, s);
  dc.buildTable(0.5, 40, params.thrust_max);
  EXPECT_TRUE(dc.report().convex);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> dv(0.5, 40), dt(200, 8000), da(0, 1);
  double worst_rel = 0;
  for (int t = 0; t < 200; ++t) {
    const double v = dv(rng), tau = dt(rng);
    const DcPair pr = dc.at(v * v, tau);
    for (int i = 0; i <= 50; ++i) {
      const double a = s.alpha_lo + (s.alpha_hi - s.alpha_lo) * i / 50;
      const double u = dc.toU(a);
      EXPECT_GE(polyDeriv2(pr.g, u), -1e-6 * (1 + std::fabs(polyDeriv2(pr.g, u))));
      EXPECT_GE(polyDeriv2(pr.h, u), -1e-6 * (1 + std::fabs(polyDeriv2(pr.h, u))));
      // interpolation error relative to the weight the wing and rotors carry
      const double err = std::fabs(polyEval(pr.g, u) - polyEval(pr.h, u) - normalForce(params, a, v * v, tau));
      worst_rel = std::max(worst_rel, err / (params.mass * params.gravity));
    }
  }
  std::printf("32x32 table, V weights: worst |f_interp - f| = %.3g m g\n", worst_rel);
  EXPECT_LT(worst_rel, 0.02);
}

// The table's nodes are built on several threads; the table and its report must not depend on how many,
// and each node must be the direct split at its (E, tau)
TEST(DcDecomposition, TableIsTheSameOnAnyNumberOfThreads) {
  const AircraftParams params;
  DcSettings s;
  s.grid_speed = 7;  // rows that three threads share unevenly
  s.grid_tau = 5;
  s.threads = 1;
  DcDecomposition one(params, s);
  one.buildTable(0.5, 40, params.thrust_max);
  s.threads = 3;
  DcDecomposition three(params, s);
  three.buildTable(0.5, 40, params.thrust_max);
  EXPECT_EQ(one.report().nodes, 35);
  EXPECT_EQ(three.report().nodes, 35);
  EXPECT_EQ(one.report().fit_max, three.report().fit_max);
  EXPECT_EQ(one.report().inflation_max, three.report().inflation_max);
  EXPECT_EQ(one.report().min_g2, three.report().min_g2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> dv(0.5, 40), dt(0, params.thrust_max);
  for (int t = 0; t < 50; ++t) {
    const double v = dv(rng), tau = dt(rng);
    const DcPair a = one.at(v * v, tau), b = three.at(v * v, tau);
    ASSERT_EQ(a.g.size(), b.g.size());
    for (Eigen::Index i = 0; i < a.g.size(); ++i) {
      EXPECT_EQ(a.g[i], b.g[i]);
      EXPECT_EQ(a.h[i], b.h[i]);
    }
  }
  // a node: V = 0.5 + 3 (39.5 / 6), tau = 2 T_bar / 4
  const double v = 0.5 + 3 * 39.5 / 6, tau = params.thrust_max / 2;
  const DcPair node = three.at(v * v, tau), direct = three.split(v * v, tau).pair;
  for (Eigen::Index i = 0; i < node.g.size(); ++i) {
    EXPECT_NEAR(node.g[i], direct.g[i], 1e-9 * (1 + std::fabs(direct.g[i])));
    EXPECT_NEAR(node.h[i], direct.h[i], 1e-9 * (1 + std::fabs(direct.h[i])));
  }
}

TEST(DcDecomposition, QuadraticRefitIsConvexAndConvergesToTaylor) {
  const AircraftParams params;
  DcSettings s;
  DcDecomposition dc(params, s);
  const DcPair pr = dc.split(100, 2000).pair;
  for (double a0 : {-10 * kDeg, 20 * kDeg, 60 * kDeg}) {
    const double u0 = dc.toU(a0), k = dc.dudAlpha();
    const double taylor[3] = {polyEval(pr.h, u0), polyDeriv1(pr.h, u0) * k, 0.5 * polyDeriv2(pr.h, u0) * k * k};
    double err_prev[3] = {0, 0, 0};
    for (double w : {4 * kDeg, 0.4 * kDeg}) {
      Quadratic g, h;
      quadraticRefit(dc, pr, a0, w, &g, &h);
      EXPECT_GE(g.c2, 0);
      EXPECT_GE(h.c2, 0);
      // on the narrow window the least-squares fit is close to the polynomial everywhere on it
      for (int i = -4; i <= 4 && w < 1 * kDeg; ++i) {
        const double a = a0 + w * i / 4;
        EXPECT_NEAR(g.value(a), polyEval(pr.g, dc.toU(a)), 0.05);  // [N], against forces of ~7 kN
      }
      // and tends to the Taylor expansion: errors shrink like w^2 when the window shrinks tenfold
      const double err[3] = {std::fabs(h.c0 - taylor[0]), std::fabs(h.c1 - taylor[1]), std::fabs(h.c2 - taylor[2])};
      if (w < 1 * kDeg) {
        for (int j = 0; j < 3; ++j) EXPECT_LT(err[j], 0.05 * err_prev[j] + 1e-9 * (1 + std::fabs(taylor[j])));
      }
      std::copy(err, err + 3, err_prev);
    }
  }
}

}  // namespace
}  // namespace tiltwing
