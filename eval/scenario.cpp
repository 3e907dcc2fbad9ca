#include "eval/scenario.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "common/text_file.h"

namespace tiltwing {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = M_PI / 180.0;

PathSpec readPath(YamlMap m) {
  PathSpec p;
  const std::string type = m.requireString("type", {"level", "segments", "polyline", "cosine_climb", "eased_climb"});
  if (type == "level") {
    p.type = PathSpec::Type::Level;
    p.length_m = m.requireNumber("length_m", 1e-3, 1e6);
  } else if (type == "segments") {
    p.type = PathSpec::Type::Segments;
    auto segs = m.mapList("segments");
    if (segs.empty()) m.fail("segments", "needs at least one segment");
    for (auto& s : segs) {
      PathSpec::Segment seg;
      seg.length_m = s.requireNumber("length_m", 1e-3, 1e6);
      seg.gamma_deg = s.requireNumber("gamma_deg", -85, 85);
      s.finish();
      p.segments.push_back(seg);
    }
  } else if (type == "polyline") {
    p.type = PathSpec::Type::Polyline;
    if (!m.has("waypoints")) m.fail(nullptr, "missing required key 'path.waypoints'");
    const auto pts = m.numberTable("waypoints", 2, -1e6, 1e6);
    if (pts.size() < 2) m.fail("waypoints", "needs at least 2 waypoints [x_m, alt_m]");
    for (size_t i = 0; i < pts.size(); ++i) {
      if (i > 0 && !(pts[i][0] > pts[i - 1][0])) {
        m.fail("waypoints", "waypoint " + std::to_string(i) + " doubles back: x must increase strictly");
      }
      p.way_x.push_back(pts[i][0]);
      p.way_alt.push_back(pts[i][1]);
    }
    if (p.way_x[0] != 0) m.fail("waypoints", "the first waypoint must have x = 0");
    p.smooth = m.boolean("smooth", false);
  } else {
    p.type = type == "eased_climb" ? PathSpec::Type::EasedClimb : PathSpec::Type::CosineClimb;
    p.climb_height_m = m.requireNumber("height_m", -1e5, 1e5);
    p.climb_length_m = m.requireNumber("length_m", 1e-3, 1e6);
  }
  m.finish();
  try {
    Path check(p);  // catches steep legs and the like with the same message the planner would give
  } catch (const PathError& e) {
    m.fail(nullptr, e.what());
  }
  return p;
}

void readMesh(YamlMap m, MeshSettings* s) {
  s->steps = m.integer("steps", s->steps, 2, 2000000);
  s->step_m = m.number("step_m", s->step_m, 0, 1e6);
  if (m.has("steps") && m.has("step_m")) m.fail("step_m", "give either 'steps' or 'step_m', not both");
  s->graded = m.boolean("graded", s->graded);
  s->grade_factor = m.number("grade_factor", s->grade_factor, 1e-3, 10);
  s->grade_energy_factor = m.number("grade_energy_factor", s->grade_energy_factor, 1e-4, 10);
  s->max_points = m.integer("max_points", s->max_points, 3, 10000000);
  m.finish();
}

void readBoundary(YamlMap m, BoundaryConditions* b) {
  b->v0 = m.requireNumber("V0_mps", 0, 1e3);
  b->vf = m.requireNumber("Vf_mps", 0, 1e3);
  b->iw0 = m.requireNumber("iw0_deg", -180, 180) * kDeg;
  b->omega0 = m.number("omega0_dps", 0, -1e3, 1e3) * kDeg;
  b->gamma0 = m.number("gamma0_deg", 0, -90, 90) * kDeg;
  m.finish();
}

void readP1(YamlMap m, SpeedProfileSettings* s, LoopSettings* loop) {
  s->v_min = m.number("V_min_mps", s->v_min, 1e-3, 1e3);
  s->time_weight = m.number("time_weight", s->time_weight, 0, 1e6);
  s->drag_device = m.number("drag_device", s->drag_device, 0, 1e6);
  const std::string solver = m.string("solver", "auto", {"auto", "clp", "glpk", "ipopt", "cutting_plane", "structured"});
  s->solver = solver == "clp"     ? SpeedProfileSettings::Solver::Clp
              : solver == "glpk"  ? SpeedProfileSettings::Solver::Glpk
              : solver == "ipopt" ? SpeedProfileSettings::Solver::Ipopt
              : solver == "cutting_plane" ? SpeedProfileSettings::Solver::CuttingPlane
              : solver == "structured" ? SpeedProfileSettings::Solver::Structured
                                          : SpeedProfileSettings::Solver::Auto;
  s->max_iter = static_cast<int>(m.integer("max_iter", s->max_iter, 1, 1000000));
  s->tol = m.number("tol", s->tol, 1e-14, 1e-2);
  loop->fix_initial_trim = m.boolean("fix_initial_trim", loop->fix_initial_trim);
  s->start_jerk = m.number("start_jerk_mps3", s->start_jerk, 0, 1e3);
  m.finish();
}

void readDc(YamlMap m, DcSettings* s) {
  s->degree = static_cast<int>(m.integer("degree", s->degree, 2, 40));
  if (s->degree % 2) m.fail("degree", "must be even (2n in the paper)");
  const auto range = m.numbers("alpha_fit_deg", {s->alpha_lo / kDeg, s->alpha_hi / kDeg}, 2, -90, 90);
  if (!(range[0] < range[1])) m.fail("alpha_fit_deg", "needs lower < upper");
  s->alpha_lo = range[0] * kDeg;
  s->alpha_hi = range[1] * kDeg;
  s->fit_samples = static_cast<int>(m.integer("fit_samples", s->fit_samples, 3, 100000));
  if (s->fit_samples <= s->degree) m.fail("fit_samples", "must exceed the polynomial degree");
  const auto grid = m.numbers("grid", {double(s->grid_speed), double(s->grid_tau)}, 2, 2, 1000);
  if (grid[0] != std::floor(grid[0]) || grid[1] != std::floor(grid[1])) m.fail("grid", "expected two whole numbers");
  s->grid_speed = static_cast<int>(grid[0]);
  s->grid_tau = static_cast<int>(grid[1]);
  s->weights = m.string("weights", "speed", {"speed", "energy"}) == "energy" ? DcSettings::Weights::Energy
                                                                              : DcSettings::Weights::Speed;
  s->mode = m.string("mode", "table", {"table", "per_step"}) == "per_step" ? DcSettings::Mode::PerStep
                                                                           : DcSettings::Mode::Table;
  s->threads = static_cast<int>(m.integer("threads", s->threads, 0, 64));
  m.finish();
}

void readTube(YamlMap m, TubeSettings* s) {
  s->alpha_e_max = m.number("alpha_e_max_deg", s->alpha_e_max / kDeg, 0.1, 90) * kDeg;
  s->thrust_limit = m.boolean("thrust_limit", s->thrust_limit);
  s->exact_tilt_step = m.string("tilt_step", "paper", {"paper", "exact"}) == "exact";
  s->solver = m.string("solver", "ipopt", {"ipopt", "structured"}) == "structured" ? TubeSolver::Structured
                                                                                      : TubeSolver::Ipopt;
  s->refit_half_width = m.number("refit_half_width_deg", s->refit_half_width / kDeg, 0.01, 90) * kDeg;
  if (m.has("iw_final_deg")) {
    s->has_iw_final = true;
    s->iw_final = m.number("iw_final_deg", 0, -180, 180) * kDeg;
  }
  s->max_iter = static_cast<int>(m.integer("max_iter", s->max_iter, 1, 100000));
  s->tol = m.number("tol", s->tol, 1e-14, 1e-2);
  s->structured_tol = m.number("structured_tol", s->structured_tol, 1e-14, 1e-2);
  s->print_level = static_cast<int>(m.integer("print_level", s->print_level, 0, 12));
  m.finish();
}

void readRefine(YamlMap m, RefineSettings* s) {
  s->enabled = m.boolean("enabled", s->enabled);
  s->path_band_m = m.number("path_band_m", s->path_band_m, 1e-3, 1e4);
  s->path_weight = m.number("path_weight", s->path_weight, 0, 1e6);
  s->input_margin = m.number("input_margin", s->input_margin, 0, 0.9);
  s->alpha_e_margin = m.number("alpha_e_margin_deg", s->alpha_e_margin / kDeg, 0, 89) * kDeg;
  s->gamma_max = m.number("gamma_max_deg", s->gamma_max / kDeg, 0.1, 90) * kDeg;
  s->torque_rate_weight = m.number("torque_rate_weight", s->torque_rate_weight, 0, 1e6);
  s->thrust_rate_weight = m.number("thrust_rate_weight", s->thrust_rate_weight, 0, 1e6);
  s->final_trim = m.boolean("final_trim", s->final_trim);
  s->structured = m.string("solver", s->structured ? "structured" : "ipopt", {"ipopt", "structured"}) == "structured";
  s->max_iter = static_cast<int>(m.integer("max_iter", s->max_iter, 1, 100000));
  s->max_cpu_s = m.number("max_cpu_s", s->max_cpu_s, 0.01, 1e5);
  s->tol = m.number("tol", s->tol, 1e-14, 1e-2);
  s->print_level = static_cast<int>(m.integer("print_level", s->print_level, 0, 12));
  m.finish();
}

void readLoop(YamlMap m, LoopSettings* s) {
  s->outer_max_iter = static_cast<int>(m.integer("outer_max_iter", s->outer_max_iter, 1, 1000));
  s->inner_max_iter = static_cast<int>(m.integer("inner_max_iter", s->inner_max_iter, 1, 1000));
  s->eps_outer = m.number("eps_deg", s->eps_outer / kDeg, 0, 90) * kDeg;
  s->update_energy = m.boolean("update_energy", s->update_energy);
  s->eps_tube = m.number("tube_eps_deg", s->eps_tube / kDeg, 0, 90) * kDeg;
  s->lqr_q_iw = m.number("guess_q_iw", s->lqr_q_iw, 1e-9, 1e9);
  s->lqr_q_rate = m.number("guess_q_rate", s->lqr_q_rate, 1e-9, 1e9);
  m.finish();
}

// the name becomes a folder (out/NAME) and a JUnit suite: letters, digits, '.', '_' and '-' only, not
// starting with '.' (no "..", no hidden folder), so that it cannot climb out of out/ or be empty
std::string nameProblem(const std::string& name) {
  constexpr size_t kMaxName = 100;
  if (name.empty()) return "is empty";
  if (name.size() > kMaxName) return "is " + std::to_string(name.size()) + " characters long; at most " + std::to_string(kMaxName);
  if (name[0] == '.') return "starts with '.'";
  for (unsigned char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    if (!ok) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "0x%02X", c);
      return std::string("holds the character ") + (c >= 0x20 && c < 0x7f ? "'" + std::string(1, char(c)) + "'" : buf);
    }
  }
  return "";
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& file) {
  const YAML::Node root = parseYamlText(text, file);
  YamlMap m(root, file, "");
  Scenario sc;
  sc.file = file;
  sc.includes = m.mergeIncludes("include", fs::path(file).parent_path().string());
  sc.name = m.string("name", fs::path(file).stem().string());
  if (const std::string why = nameProblem(sc.name); !why.empty()) {
    const std::string rule = "letters, digits, '.', '_' and '-', not starting with '.'";
    if (m.has("name")) m.fail("name", "the scenario's name " + why + "; a name is a folder name: " + rule);
    throw ScenarioError(file + ": the scenario has no 'name' and its file name's stem '" + sc.name + "' " + why +
                        "; give a 'name' of " + rule);
  }
  sc.description = m.string("description", "");
  const fs::path base = fs::path(file).parent_path();
  const std::string aircraft = m.requireString("aircraft");
  sc.aircraft = (fs::path(aircraft).is_absolute() ? fs::path(aircraft) : base / aircraft).lexically_normal().string();
  // error codes, not exceptions: a name too long for the OS is bad input, not an internal error;
  // and only a regular file, so that /dev/zero or a FIFO cannot hang the loader
  std::error_code ec;
  if (!fs::is_regular_file(sc.aircraft, ec)) {
    m.fail("aircraft", "model file '" + sc.aircraft + "' " +
                           (fs::exists(sc.aircraft, ec) ? "is not a regular file" : "does not exist"));
  }
  sc.path = readPath(m.requireMap("path"));
  if (auto s = m.map("mesh")) readMesh(*s, &sc.planner.mesh);
  readBoundary(m.requireMap("boundary"), &sc.boundary);
  if (auto s = m.map("p1")) readP1(*s, &sc.planner.p1, &sc.planner.loop);
  if (auto s = m.map("dc")) readDc(*s, &sc.planner.dc);
  if (auto s = m.map("tube")) readTube(*s, &sc.planner.tube);
  if (auto s = m.map("planner")) readLoop(*s, &sc.planner.loop);
  if (auto s = m.map("refine")) readRefine(*s, &sc.planner.refine);
  if (auto s = m.map("output")) {
    sc.output.dir = s->string("dir", "");
    s->finish();
  }
  if (sc.output.dir.empty()) sc.output.dir = "out/" + sc.name;
  parseSimSections(m, &sc);
  parseRunSections(m, &sc);
  parseBatchSections(m, &sc);
  m.finish();
  return sc;
}

Scenario loadScenario(const std::string& file) {
  std::string text;
  const TextFileStatus st = readTextFile(file, kMaxYamlFileBytes, &text);
  if (st != TextFileStatus::Ok) throw ScenarioError(file + ": scenario file " + describe(st, kMaxYamlFileBytes));
  return parseScenario(text, file);
}

}  // namespace tiltwing
