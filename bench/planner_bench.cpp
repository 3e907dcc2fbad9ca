// Planner scaling: Algorithm 1 on paper_forward.yaml's settings for N = 250 ... 8000 uniform steps (plus
// graded points). Prints, per N, the mesh size and the wall time of P1, the DC table, each P2 iteration
// and the whole run, and the ratio of each to N = 1000, in one process so the ratios share the machine's
// load. First P1 alone, IPOPT against the structured interior point on the same graded meshes; then whole plans
// with the scenario's solvers against plans with P1 and P2 both by the structured interior point.
// Usage: planner_bench [SCENARIO] [--sizes 250,500,...] [--repeat R] [--p1-only]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <random>
#include <vector>

#include <Eigen/SparseCholesky>

#include "eval/scenario.h"
#include "planner/block_tridiagonal.h"
#include "planner/planner.h"
#include "planner/planner_steps.h"
#include "sim/aircraft_loader.h"
#include "tests/support/bench_args.h"
#include "tests/support/meshed_scenario.h"

namespace {

struct Row {
  long n = 0;
  size_t points = 0;
  double p1 = 0, dc = 0, total = 0;
  std::vector<double> p2;  // per P2 iteration [s]
  std::vector<int> ipopt;  // IPOPT iterations per P2 iteration
  std::string status;
  double refine = 0;       // the refinement stage after Algorithm 1 (IPOPT runs only) [s]
  int refine_its = 0;
  std::string refine_status;
};

// one KKT factorisation and solve of the structured solver's shape (8 x 8 blocks: 6 variables and 2
// equality rows per step), against Eigen's SimplicialLDLT on the same matrix in banded order
void kktMicroBenchmark() {
  using namespace tiltwing;
  constexpr int NB = 8, NX = 6;
  std::printf("KKT factorisation + solve (blocks of %d, best of 20):\n%6s %12s %12s %10s %14s\n", NB, "N",
              "block [ms]", "GFlop/s", "Mflop", "SimplicialLDLT");
  for (int n : {1000, 8000}) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> d(-1, 1);
    BlockTridiagonalLdlt<NB> kkt;
    kkt.resize(n + 1);
    std::vector<Eigen::Triplet<double>> trip;
    for (int k = 0; k <= n; ++k) {
      Eigen::Matrix<double, NB, NB> a = Eigen::Matrix<double, NB, NB>::Zero();
      Eigen::Matrix<double, NX, NX> r = Eigen::Matrix<double, NX, NX>::NullaryExpr([&]() { return d(rng); });
      a.topLeftCorner<NX, NX>() = r * r.transpose() + 3 * Eigen::Matrix<double, NX, NX>::Identity();
      a.bottomRightCorner<2, 2>() = -1e-9 * Eigen::Matrix2d::Identity();
      Eigen::Matrix<double, 2, NX> j = Eigen::Matrix<double, 2, NX>::NullaryExpr([&]() { return d(rng); });
      a.bottomLeftCorner<2, NX>() = j;
      a.topRightCorner<NX, 2>() = j.transpose();
      kkt.diag(k) = a;
      for (int i = 0; i < NB; ++i)
        for (int c = 0; c <= i; ++c) trip.emplace_back(NB * k + i, NB * k + c, a(i, c));
      if (k < n) {
        Eigen::Matrix<double, NB, NB> b = Eigen::Matrix<double, NB, NB>::Zero();
        b.topLeftCorner<NX, NX>() = 0.1 * Eigen::Matrix<double, NX, NX>::NullaryExpr([&]() { return d(rng); });
        b.topRightCorner<NX, 2>() = Eigen::Matrix<double, NX, 2>::NullaryExpr([&]() { return d(rng); });
        kkt.sub(k) = b;
        for (int i = 0; i < NB; ++i)
          for (int c = 0; c < NB; ++c)
            if (b(i, c) != 0) trip.emplace_back(NB * (k + 1) + i, NB * k + c, b(i, c));
      }
    }
    BlockTridiagonalLdlt<NB>::Vecs x(n + 1, BlockTridiagonalLdlt<NB>::Vec::Ones());
    double best = 1e9;
    for (int rep = 0; rep < 20; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      if (!kkt.factorize(NX)) std::printf("  factorisation failed\n");
      kkt.solve(x.data());
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    Eigen::SparseMatrix<double> sp(NB * (n + 1), NB * (n + 1));
    sp.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt;
    ldlt.analyzePattern(sp);
    Eigen::VectorXd rhs = Eigen::VectorXd::Ones(NB * (n + 1));
    double best_sp = 1e9;
    for (int rep = 0; rep < 20; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      ldlt.factorize(sp);
      Eigen::VectorXd y = ldlt.solve(rhs);
      best_sp = std::min(best_sp, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const double flops = BlockTridiagonalLdlt<NB>::factorFlops(n + 1) + BlockTridiagonalLdlt<NB>::solveFlops(n + 1);
    std::printf("%6d %12.3f %12.2f %10.2f %11.3f ms\n", n, best * 1e3, flops / best * 1e-9, flops * 1e-6,
                best_sp * 1e3);
  }
}

// P1 on Algorithm 1's graded mesh from N uniform steps (the scenario's own w_t and tol), by IPOPT and by the
// structured interior point, best of `repeat` each, with the ratio and the agreement of the optima
void p1Comparison(const tiltwing::Scenario& sc, const tiltwing::AircraftParams& params, const std::vector<long>& sizes,
                  int repeat) {
  using namespace tiltwing;
  std::printf("\nP1 alone, IPOPT against the structured interior point (same mesh, same tol %g, best of %d):\n",
              sc.planner.p1.tol, repeat);
  std::printf("%6s %7s %10s %5s %10s %5s %8s %10s %10s\n", "N", "points", "IPOPT [s]", "its", "struct [s]", "its",
              "ratio", "d obj", "max dV/V");
  for (long n : sizes) {
    MeshedScenario ms;
    if (!meshScenario(sc, n, &ms)) {
      std::printf("%6ld  P1 failed: %s\n", n, ms.res.diagnosis.c_str());
      continue;
    }
    const PlannerSettings& s = ms.settings;
    const MeshedP1& m = ms.p1;
    const Reference ref{m.ps.gamma, m.ps.gamma_rate};
    SpeedProfileResult out[2];
    double best[2] = {1e300, 1e300};
    for (int rep = 0; rep < repeat; ++rep) {
      for (int solver = 0; solver < 2; ++solver) {
        PlannerSettings ss = s;
        ss.p1.solver = solver == 0 ? SpeedProfileSettings::Solver::Ipopt : SpeedProfileSettings::Solver::Structured;
        const auto t0 = std::chrono::steady_clock::now();
        out[solver] = solveP1({params, sc.boundary, ss, {}}, m.ps, ref);
        best[solver] = std::min(best[solver], std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
    }
    double dv = 0;
    for (size_t k = 0; k < out[0].energy.size() && k < out[1].energy.size(); ++k) {
      const double va = std::sqrt(out[0].energy[k]), vb = std::sqrt(out[1].energy[k]);
      dv = std::max(dv, std::fabs(vb - va) / va);
    }
    const double dobj = std::fabs(out[1].objective - out[0].objective) / std::fabs(out[0].objective);
    std::printf("%6ld %7zu %10.4f %5d %10.4f %5d %8.2f %10.2e %10.2e %s/%s\n", n, m.ps.delta.size(), best[0],
                out[0].iterations, best[1], out[1].iterations, best[1] > 0 ? best[0] / best[1] : 0.0, dobj, dv,
                toString(out[0].status), toString(out[1].status));
    std::fflush(stdout);
  }
  std::printf("(ratio = IPOPT time / structured time)\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tiltwing;
  BenchArgs args;
  if (!args.parse(argc, argv, {"sizes", "repeat"}, {"p1-only"},
                  "planner_bench [SCENARIO] [--sizes 250,500,...] [--repeat R] [--p1-only]"))
    return 2;
  const std::vector<long> sizes = args.numbers("sizes", {250, 500, 1000, 2000, 4000, 8000});
  const int repeat = std::max(1L, args.number("repeat", 1));
  const bool p1_only = args.flag("p1-only");
  const Scenario sc = loadScenario(args.scenario());
  const AircraftParams params = loadAircraftParams(sc.aircraft);
  const Path path(sc.path);
  std::printf("planner_bench: %s, %d repeat(s) per size (best of), wall times in seconds\n", sc.name.c_str(), repeat);
  p1Comparison(sc, params, sizes, std::max(repeat, 3));
  if (p1_only) return 0;
  kktMicroBenchmark();
  std::vector<Row> rows, rows_ipopt;
  for (long n : sizes) {
   for (int solver = 0; solver < 2; ++solver) {
    Row best;
    for (int r = 0; r < repeat; ++r) {
      PlannerSettings s = sc.planner;
      s.mesh.steps = n;
      s.mesh.step_m = 0;
      s.tube.solver = solver == 0 ? TubeSolver::Ipopt : TubeSolver::Structured;
      // the fast planner: P1 by the structured solver too (the IPOPT runs keep the scenario's P1)
      if (solver == 1) s.p1.solver = SpeedProfileSettings::Solver::Structured;
      // both go on into the refinement, timed apart: the IPOPT runs by IPOPT, the structured runs by the
      // structured interior point; with the scenario's refine settings, or the defaults if it refines not
      if (!s.refine.enabled) s.refine = RefineSettings();
      s.refine.enabled = true;
      s.refine.structured = solver == 1;
      const PlanResult res = planTransition(params, path, sc.boundary, s);
      Row row;
      row.n = n;
      row.points = res.mesh_points;
      row.p1 = res.time_p1;
      row.dc = res.time_dc;
      row.refine = res.refinement.time_s;
      row.refine_its = res.refinement.iterations;
      row.refine_status = s.refine.enabled ? toString(res.refinement.status) : "-";
      row.total = res.time_total - row.refine;  // Algorithm 1 alone
      for (const auto& it : res.iterations) {
        row.p2.push_back(it.time_s);
        row.ipopt.push_back(it.solver_iterations);
      }
      row.status = toString(res.status);
      if (r == 0 || row.total < best.total) best = row;
    }
    (solver == 0 ? rows_ipopt : rows).push_back(best);
    std::fflush(stdout);
   }
  }
  // IPOPT against the structured solver, side by side
  std::printf("\nP2 per iteration, IPOPT against the structured interior point (same run, same settings; the structured "
              "plans solve P1 with it too):\n");
  std::printf("%6s %10s %6s %10s %6s %8s %10s %10s\n", "N", "IPOPT [s]", "its", "struct [s]", "its", "ratio",
              "plan IPOPT", "plan struct");
  for (size_t i = 0; i < rows.size() && i < rows_ipopt.size(); ++i) {
    auto mean = [](const std::vector<double>& v) {
      double m = 0;
      for (double t : v) m += t;
      return v.empty() ? 0.0 : m / static_cast<double>(v.size());
    };
    auto its = [](const std::vector<int>& v) {
      std::string o;
      for (size_t j = 0; j < v.size(); ++j) o += (j ? "+" : "") + std::to_string(v[j]);
      return o;
    };
    const double a = mean(rows_ipopt[i].p2), b = mean(rows[i].p2);
    std::printf("%6ld %10.4f %6s %10.4f %6s %8.1f %10.3f %10.3f\n", rows[i].n, a, its(rows_ipopt[i].ipopt).c_str(), b,
                its(rows[i].ipopt).c_str(), b > 0 ? a / b : 0.0, rows_ipopt[i].total, rows[i].total);
  }
  std::printf("\nthe refinement stage after Algorithm 1 (the scenario's refine settings, else the defaults), by IPOPT after the IPOPT "
              "runs and by the structured interior point after the structured runs:\n");
  std::printf("%6s | %10s %10s %5s %10s | %10s %10s %5s %10s | %7s %s\n", "N", "Alg.1 [s]", "IPOPT [s]", "its",
              "plan [s]", "Alg.1 [s]", "struct [s]", "its", "plan [s]", "ratio", "status (IPOPT / structured)");
  for (size_t i = 0; i < rows.size() && i < rows_ipopt.size(); ++i) {
    const Row& a = rows_ipopt[i];
    const Row& b = rows[i];
    std::printf("%6ld | %10.3f %10.3f %5d %10.3f | %10.3f %10.3f %5d %10.3f | %7.1f %s / %s\n", a.n, a.total, a.refine,
                a.refine_its, a.total + a.refine, b.total, b.refine, b.refine_its, b.total + b.refine,
                b.refine > 0 ? a.refine / b.refine : 0.0, a.refine_status.c_str(), b.refine_status.c_str());
  }
  std::printf("targets at N = 1000: refinement <= 1 s, whole plan <= 3 s\n");
  std::printf("(the tables below are the structured runs)\n");
  const Row* ref = nullptr;
  for (const auto& r : rows) {
    if (r.n == 1000) ref = &r;
  }
  std::printf("\n%6s %7s %8s %8s %-34s %8s %8s %s\n", "N", "points", "P1", "DC", "P2 per iteration (IPOPT its)",
              "P2 mean", "total", "status");
  for (const auto& r : rows) {
    std::string its;
    double mean = 0;
    for (size_t i = 0; i < r.p2.size(); ++i) {
      char b[48];
      std::snprintf(b, sizeof(b), "%s%.3f(%d)", i ? " " : "", r.p2[i], r.ipopt[i]);
      its += b;
      mean += r.p2[i];
    }
    if (!r.p2.empty()) mean /= static_cast<double>(r.p2.size());
    std::printf("%6ld %7zu %8.3f %8.3f %-34s %8.3f %8.3f %s\n", r.n, r.points, r.p1, r.dc, its.c_str(), mean, r.total,
                r.status.c_str());
  }
  if (ref) {
    double ref_mean = 0;
    for (double t : ref->p2) ref_mean += t;
    ref_mean /= std::max<size_t>(1, ref->p2.size());
    std::printf("\nratios to N = 1000 (linear scaling would give N / 1000):\n%6s %8s %8s %8s %8s\n", "N", "N/1000",
                "P1", "P2 mean", "total");
    for (const auto& r : rows) {
      double mean = 0;
      for (double t : r.p2) mean += t;
      mean /= std::max<size_t>(1, r.p2.size());
      std::printf("%6ld %8.2f %8.2f %8.2f %8.2f\n", r.n, r.n / 1000.0, r.p1 / ref->p1, mean / ref_mean,
                  r.total / ref->total);
    }
    std::printf("\ntargets at N = 1000: one P2 iteration <= 0.5 s (mean here %.3f s), Algorithm 1 <= 2 s (%.3f s)\n",
                ref_mean, ref->total);
  }
  return 0;
}
