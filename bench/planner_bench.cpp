// Planner scaling: Algorithm 1 on paper_forward.yaml's settings for N = 250 ... 8000 uniform steps (plus
// graded points). Prints, per N, the mesh size and the wall time of P1, the DC table, each P2 iteration
// and the whole run, and the ratio of each to N = 1000, in one process so the ratios share the machine's
// load. Usage: planner_bench [SCENARIO] [--sizes 250,500,...] [--repeat R]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "eval/scenario.h"
#include "planner/planner.h"
#include "sim/aircraft_loader.h"

namespace {

struct Row {
  long n = 0;
  size_t points = 0;
  double p1 = 0, dc = 0, total = 0;
  std::vector<double> p2;  // per P2 iteration [s]
  std::vector<int> ipopt;  // IPOPT iterations per P2 iteration
  std::string status;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace tiltwing;
  std::string file = std::string(TILTWING_SOURCE_DIR) + "/scenarios/paper_forward.yaml";
  std::vector<long> sizes = {250, 500, 1000, 2000, 4000, 8000};
  int repeat = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sizes" && i + 1 < argc) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      for (std::string tok; std::getline(ss, tok, ',');) sizes.push_back(std::stol(tok));
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a.rfind("--", 0) == 0) {
      std::fprintf(stderr, "usage: planner_bench [SCENARIO] [--sizes 250,500,...] [--repeat R]\n");
      return 2;
    } else {
      file = a;
    }
  }
  const Scenario sc = loadScenario(file);
  const AircraftParams params = loadAircraftParams(sc.aircraft);
  const Path path(sc.path);
  std::printf("planner_bench: %s, %d repeat(s) per size (best of), wall times in seconds\n", sc.name.c_str(), repeat);
  std::vector<Row> rows;
  for (long n : sizes) {
    Row best;
    for (int r = 0; r < repeat; ++r) {
      PlannerSettings s = sc.planner;
      s.mesh.steps = n;
      s.mesh.step_m = 0;
      const PlanResult res = planTransition(params, path, sc.boundary, s);
      Row row;
      row.n = n;
      row.points = res.mesh_points;
      row.p1 = res.time_p1;
      row.dc = res.time_dc;
      row.total = res.time_total;
      for (const auto& it : res.iterations) {
        row.p2.push_back(it.time_s);
        row.ipopt.push_back(it.solver_iterations);
      }
      row.status = toString(res.status);
      if (r == 0 || row.total < best.total) best = row;
    }
    rows.push_back(best);
    std::fflush(stdout);
  }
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
