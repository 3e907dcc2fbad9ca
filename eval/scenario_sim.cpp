// The simulator's scenario sections. Every key is optional; the defaults are those of the settings
// structs in sim/ (documented there and in scenarios/forward_gust.yaml):
//
//   sim:        {log_hz, timestep_s, extra_time_s, blend_speed_mps, max_airspeed_mps, max_deviation_m,
//                alpha_e_min_dynamic_pressure_pa, final_speed_window_s}
//   controller: {type: open_loop | tvlqr | plugin | mpc, rate_hz, linearise_every,
//                weights: {along_m, cross_m, speed_mps, normal_speed_mps, iw_deg, iw_rate_dps,
//                          theta_deg, theta_rate_dps, thrust_N, torque_Nm},
//                mpc: {horizon_s, update_hz, thrust_rate_Nps, torque_rate_Nmps, alpha_e_max_deg,
//                      speed_margin_mps, soft_weight, soft_linear, solver, max_iter, time_budget_ms, warm_start,
//                      prestabilised, ancillary_feedback}
//                     (read for any type, so that a batch's --controllers can add mpc),
//                library: path.so (plugin only; relative to the file's folder),
//                settings: {key: number or string, ...} (plugin only)}
//   wind:       a list of components, each with a `model`:
//               - {model: constant, velocity_mps: [x, z]}
//               - {model: one_minus_cosine, amplitude_mps, gradient_length_m, start_m, direction_deg}
//               - {model: dryden, intensity: light | moderate | severe (or w20_mps), seed,
//                  height_agl_m, sample_hz, min_speed_mps}
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "common/decimal_number.h"
#include "eval/scenario.h"
#include "sim/controller_registry.h"
#include "sim/plugin_controller.h"

namespace tiltwing {

namespace {

void readSim(YamlMap m, SimSettings* s) {
  s->log_hz = m.number("log_hz", s->log_hz, 0.1, 10000);
  s->timestep_s = m.number("timestep_s", s->timestep_s, 0, 0.1);
  s->extra_time_s = m.number("extra_time_s", s->extra_time_s, 0, 3600);
  s->blend_speed_mps = m.number("blend_speed_mps", s->blend_speed_mps, 1e-6, 10);
  s->max_airspeed_mps = m.number("max_airspeed_mps", s->max_airspeed_mps, 1, 1e4);
  s->max_deviation_m = m.number("max_deviation_m", s->max_deviation_m, 1, 1e7);
  // the judging of the tracking metrics (sim/tracking_metrics.h, docs/evaluation.md)
  s->metrics.alpha_e_min_q_pa =
      m.number("alpha_e_min_dynamic_pressure_pa", s->metrics.alpha_e_min_q_pa, 0, 1e5);
  s->metrics.final_speed_window_s = m.number("final_speed_window_s", s->metrics.final_speed_window_s, 0, 60);
  m.finish();
}

void readWeights(YamlMap m, TrackingWeights* w) {
  // Bryson maxima: strictly positive
  w->along_m = m.number("along_m", w->along_m, 1e-6, 1e6);
  w->cross_m = m.number("cross_m", w->cross_m, 1e-6, 1e6);
  w->speed_mps = m.number("speed_mps", w->speed_mps, 1e-6, 1e6);
  w->normal_speed_mps = m.number("normal_speed_mps", w->normal_speed_mps, 1e-6, 1e6);
  w->iw_deg = m.number("iw_deg", w->iw_deg, 1e-6, 1e6);
  w->iw_rate_dps = m.number("iw_rate_dps", w->iw_rate_dps, 1e-6, 1e6);
  w->theta_deg = m.number("theta_deg", w->theta_deg, 1e-6, 1e6);
  w->theta_rate_dps = m.number("theta_rate_dps", w->theta_rate_dps, 1e-6, 1e6);
  w->thrust_N = m.number("thrust_N", w->thrust_N, 1e-6, 1e7);
  w->torque_Nm = m.number("torque_Nm", w->torque_Nm, 1e-6, 1e7);
  m.finish();
}

void readMpc(YamlMap m, MpcSettings* s) {
  s->horizon_s = m.number("horizon_s", s->horizon_s, 0.01, 60);
  s->update_hz = m.number("update_hz", s->update_hz, 0.1, 10000);
  s->thrust_rate_Nps = m.number("thrust_rate_Nps", s->thrust_rate_Nps, 1e-6, 1e9);
  s->torque_rate_Nmps = m.number("torque_rate_Nmps", s->torque_rate_Nmps, 1e-6, 1e9);
  s->alpha_e_max_deg = m.number("alpha_e_max_deg", s->alpha_e_max_deg, 0.1, 90);
  s->speed_margin_mps = m.number("speed_margin_mps", s->speed_margin_mps, 0, 1000);
  s->soft_weight = m.number("soft_weight", s->soft_weight, 1e-6, 1e9);
  s->soft_linear = m.number("soft_linear", s->soft_linear, 0, 1e9);
  const std::string solver =
      m.string("solver", s->solver == MpcSolver::Riccati ? "riccati" : "structured", {"structured", "riccati"});
  s->solver = solver == "riccati" ? MpcSolver::Riccati : MpcSolver::Structured;
  s->max_iter = static_cast<int>(m.integer("max_iter", s->max_iter, 0, 1000));
  s->time_budget_ms = m.number("time_budget_ms", s->time_budget_ms, 0, 60000);
  s->warm_start = m.boolean("warm_start", s->warm_start);
  s->prestabilised = m.boolean("prestabilised", s->prestabilised);
  s->ancillary_feedback = m.boolean("ancillary_feedback", s->ancillary_feedback);
  if (s->prestabilised && s->ancillary_feedback) {
    m.fail("ancillary_feedback", "cannot be true with prestabilised: true, which flies tvlqr's feedback at every tick already");
  }
  m.finish();
}

// a plugin's flat settings map: each value a decimal number or else a string
void readPluginSettings(YamlMap m, std::vector<PluginSetting>* out) {
  const std::vector<std::string> keys = m.keys();
  if (keys.size() > kMaxPluginSettings) {
    m.fail(nullptr, std::to_string(keys.size()) + " settings, at most " + std::to_string(kMaxPluginSettings));
  }
  out->clear();
  for (const std::string& k : keys) {
    if (k.empty()) m.fail(nullptr, "a setting's key must be a plain string");
    if (m.isMap(k.c_str())) m.fail(k.c_str(), "expected a number or a string, not a mapping");
    PluginSetting e;
    e.key = k;
    e.text = m.string(k.c_str(), "");  // refuses lists
    double v = 0;
    e.is_number = parseDecimal(e.text, &v) == DecimalStatus::Ok;
    e.number = e.is_number ? v : 0;
    out->push_back(e);
  }
  m.finish();
}

// `library` and `settings`: required and allowed for type plugin only
void readPlugin(YamlMap& m, ControllerSettings* c) {
  if (c->type.name != "plugin") {
    if (m.has("library")) m.fail("library", "only for 'type: plugin'");
    if (m.has("settings")) m.fail("settings", "only for 'type: plugin'");
    return;
  }
  const std::string lib = m.requireString("library");
  if (lib.empty()) m.fail("library", "must name a shared library");
  // relative to the folder of the file it is written in, not the working folder
  std::filesystem::path p(lib);
  if (p.is_relative()) p = std::filesystem::absolute(std::filesystem::path(m.file()).parent_path() / p);
  c->library = p.lexically_normal().string();
  if (auto s = m.map("settings")) readPluginSettings(*s, &c->plugin_settings);
}

void readController(YamlMap m, ControllerSettings* c) {
  const std::string type = m.string("type", toString(c->type));
  if (!parseControllerType(type, &c->type)) {
    m.fail("type", "unknown value '" + type + "' (expected one of: " + controllerNames() + ")");
  }
  c->rate_hz = m.number("rate_hz", c->rate_hz, 0.1, 10000);
  c->linearise_every = static_cast<int>(m.integer("linearise_every", c->linearise_every, 1, 1000));
  if (auto w = m.map("weights")) readWeights(*w, &c->weights);
  if (auto p = m.map("mpc")) readMpc(*p, &c->mpc);
  readPlugin(m, c);
  m.finish();
}

void readWind(YamlMap& root, WindSettings* w) {
  std::set<std::string> seen;
  for (YamlMap& c : root.mapList("wind")) {
    const std::string model = c.requireString("model", {"constant", "one_minus_cosine", "dryden"});
    if (!seen.insert(model).second) c.fail("model", "wind model '" + model + "' given twice");
    if (model == "constant") {
      const auto v = c.numbers("velocity_mps", {0, 0}, 2, -100, 100);
      w->constant_mps[0] = v[0];
      w->constant_mps[1] = v[1];
    } else if (model == "one_minus_cosine") {
      GustSettings& g = w->gust;
      g.enabled = true;
      g.amplitude_mps = c.requireNumber("amplitude_mps", -100, 100);
      g.gradient_length_m = c.number("gradient_length_m", g.gradient_length_m, 0.1, 1e4);
      g.start_m = c.requireNumber("start_m", -1e6, 1e6);
      g.direction_deg = c.number("direction_deg", g.direction_deg, -360, 360);
    } else {
      DrydenSettings& d = w->dryden;
      d.enabled = true;
      if (c.has("intensity") && c.has("w20_mps")) c.fail("w20_mps", "give either 'intensity' or 'w20_mps', not both");
      // MIL-F-8785C: W20 = 15, 30, 45 kt
      const std::string level = c.string("intensity", "light", {"light", "moderate", "severe"});
      d.w20_mps = (level == "light" ? 15 : level == "moderate" ? 30 : 45) * 0.514444;
      d.w20_mps = c.number("w20_mps", d.w20_mps, 0, 100);
      d.seed = static_cast<uint64_t>(c.integer("seed", static_cast<long>(d.seed), 0, 9007199254740991L));
      d.height_agl_m = c.number("height_agl_m", d.height_agl_m, 0, 1e4);
      d.sample_hz = c.number("sample_hz", d.sample_hz, 1, 10000);
      d.min_speed_mps = c.number("min_speed_mps", d.min_speed_mps, 0.01, 100);
    }
    c.finish();
  }
}

}  // namespace

void parseSimSections(YamlMap& root, Scenario* sc) {
  if (auto s = root.map("sim")) readSim(*s, &sc->sim);
  if (auto s = root.map("controller")) readController(*s, &sc->controller);
  readWind(root, &sc->wind);
  // the planner's initial tilt rate is the simulator's (the plan has no rate column)
  sc->sim.initial_tilt_rate = sc->boundary.omega0;
}

}  // namespace tiltwing
