// The sections only `tiltwing run` reads. Every key is optional; the defaults are those of
// render/video_settings.h and render/flight_scenery.h (see docs/run.md):
//
//   render:  {video, figures, width, height, fps, camera: side | chase | wide, crf, preset, samples, fxaa,
//             speed: auto | FACTOR, auto_max_duration_s, max_duration_s, strip_charts, overlay,
//             progress, threaded_encode, title, figure_size: [w, h],
//             scenery: {path, tube, trail, thrust_arrow, markers, tube_exaggeration, thrust_m_per_kN,
//                       marker_spacing_m, altitude_spacing_m}}
//   checks:  a list of strings "METRIC OP NUMBER" (eval/checks.h), e.g. - max_alt_dev_m <= 5
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include "common/decimal_number.h"
#include "eval/plan_stage.h"
#include "eval/scenario.h"
#include "eval/sim_stage.h"

namespace tiltwing {

namespace {

// wide limits: the reader catches wrong types, validateVideoSettings() the real ranges (one source)
constexpr long kAnyInt = 1000000000L;
constexpr double kAnyNumber = 1e12;

void readScenery(YamlMap& m, ScenerySettings* s) {
  s->path = m.boolean("path", s->path);
  s->tube = m.boolean("tube", s->tube);
  s->trail = m.boolean("trail", s->trail);
  s->thrust_arrow = m.boolean("thrust_arrow", s->thrust_arrow);
  s->markers = m.boolean("markers", s->markers);
  s->tube_exaggeration = m.number("tube_exaggeration", s->tube_exaggeration, -kAnyNumber, kAnyNumber);
  s->thrust_m_per_kN = m.number("thrust_m_per_kN", s->thrust_m_per_kN, -kAnyNumber, kAnyNumber);
  s->marker_spacing_m = m.number("marker_spacing_m", s->marker_spacing_m, -kAnyNumber, kAnyNumber);
  s->altitude_spacing_m = m.number("altitude_spacing_m", s->altitude_spacing_m, -kAnyNumber, kAnyNumber);
  m.finish();
}

// "auto" or a factor; 0 means auto in VideoSettings
double readSpeed(YamlMap& m, double def) {
  const std::string text = m.string("speed", def > 0 ? std::to_string(def) : "auto");
  if (text == "auto") return 0;
  double v = 0;
  if (parseDecimal(text, &v) != DecimalStatus::Ok || v <= 0) {
    m.fail("speed", "expected 'auto' or a positive playback factor (2 = twice real time), got '" + text + "'");
  }
  return v;
}

void readRender(YamlMap& m, RenderSettings* r) {
  VideoSettings& v = r->video_settings;
  r->video = m.boolean("video", r->video);
  r->figures = m.boolean("figures", r->figures);
  v.width = static_cast<int>(m.integer("width", v.width, -kAnyInt, kAnyInt));
  v.height = static_cast<int>(m.integer("height", v.height, -kAnyInt, kAnyInt));
  v.fps = static_cast<int>(m.integer("fps", v.fps, -kAnyInt, kAnyInt));
  v.camera = m.string("camera", v.camera);
  v.crf = static_cast<int>(m.integer("crf", v.crf, -kAnyInt, kAnyInt));
  v.preset = m.string("preset", v.preset);
  v.samples = static_cast<int>(m.integer("samples", v.samples, -kAnyInt, kAnyInt));
  v.fxaa = m.boolean("fxaa", v.fxaa);
  v.speed = readSpeed(m, v.speed);
  v.auto_max_duration_s = m.number("auto_max_duration_s", v.auto_max_duration_s, -kAnyNumber, kAnyNumber);
  v.max_duration_s = m.number("max_duration_s", v.max_duration_s, -kAnyNumber, kAnyNumber);
  v.strip_charts = m.boolean("strip_charts", v.strip_charts);
  v.overlay = m.boolean("overlay", v.overlay);
  v.progress = m.boolean("progress", v.progress);
  v.threaded_encode = m.boolean("threaded_encode", v.threaded_encode);
  v.title = m.string("title", v.title);
  const auto size = m.numbers("figure_size", {double(r->figure_settings.width), double(r->figure_settings.height)},
                              2, 200, 8000);
  if (size[0] != std::floor(size[0]) || size[1] != std::floor(size[1])) {
    m.fail("figure_size", "expected two whole numbers [width_px, height_px]");
  }
  r->figure_settings.width = static_cast<int>(size[0]);
  r->figure_settings.height = static_cast<int>(size[1]);
  std::optional<YamlMap> scenery = m.map("scenery");
  if (scenery) readScenery(*scenery, &v.scenery);
  m.finish();
  // validateVideoSettings names the field as render.<field>: report it at the key's line
  try {
    validateVideoSettings(v);
  } catch (const RenderSettingsError& e) {
    const std::string msg = e.what();
    const size_t colon = msg.find(": ");
    const std::string field = msg.compare(0, 7, "render.") == 0 && colon != std::string::npos
                                  ? msg.substr(7, colon - 7) : "";
    const std::string reason = colon == std::string::npos ? msg : msg.substr(colon + 2);
    if (scenery && scenery->has(field.c_str())) scenery->fail(field.c_str(), reason);
    if (!field.empty() && m.has(field.c_str())) m.fail(field.c_str(), reason);
    throw ScenarioError(m.file() + ": " + msg);
  }
}

// a summary.json with every metric present: the same functions that write summary.json, fed
// empty results, so the checks' metric names have one source
nlohmann::json metricSchema(const Scenario& sc) {
  PlanResult plan;
  plan.plan.resize(1);  // the `final` object exists only for a non-empty plan
  const SimResult sim;
  return {{"planner", plannerSummary(plan, sc)}, {"tracking", trackingSummary(sim, sc, "plan.csv")}};
}

}  // namespace

void parseRunSections(YamlMap& root, Scenario* sc) {
  sc->render.video_settings.title = "tiltwing: " + sc->name;
  if (auto s = root.map("render")) readRender(*s, &sc->render);
  const std::vector<LocatedString> list = root.stringList("checks");
  if (list.empty()) return;
  const nlohmann::json schema = metricSchema(*sc);
  for (size_t i = 0; i < list.size(); ++i) {
    sc->checks.push_back(parseCheck(list[i].value, list[i].where, "checks[" + std::to_string(i) + "]", schema));
  }
}

}  // namespace tiltwing
