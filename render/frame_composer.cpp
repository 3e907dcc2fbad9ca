#include "render/frame_composer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tiltwing {

namespace {

constexpr double kDeg = 180 / M_PI;

SceneRendererOptions sceneOptions(const VideoSettings& s, const Plan& plan, const FlightLog& log) {
  // before anything is allocated (the scenery below indexes both)
  validateVideoSettings(s);
  if (plan.size() < 2) throw RenderSettingsError("render: the plan has fewer than 2 points");
  if (log.size() < 2) throw RenderSettingsError("render: the flight log has fewer than 2 rows");
  SceneRendererOptions o;
  o.width = s.width;
  o.height = s.height;
  o.samples = s.samples;
  // text readable on 720p and up; small frames get the smaller font
  o.font_scale = s.height >= 1000 ? mjFONTSCALE_200 : s.height >= 600 ? mjFONTSCALE_150 : mjFONTSCALE_100;
  return o;
}

FlightExtent extentOf(const Plan& p, const FlightLog& l) {
  FlightExtent e;
  e.x_min = std::min(*std::min_element(p.x.begin(), p.x.end()), *std::min_element(l.x.begin(), l.x.end()));
  e.x_max = std::max(*std::max_element(p.x.begin(), p.x.end()), *std::max_element(l.x.begin(), l.x.end()));
  e.alt_min = std::min(*std::min_element(p.alt.begin(), p.alt.end()), *std::min_element(l.alt.begin(), l.alt.end()));
  e.alt_max = std::max(*std::max_element(p.alt.begin(), p.alt.end()), *std::max_element(l.alt.begin(), l.alt.end()));
  return e;
}

double thrustMax(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, "limit_thrust_max");
  return id >= 0 && m->numeric_size[id] >= 1 ? m->numeric_data[m->numeric_adr[id]] : 8855;
}

}  // namespace

FrameComposer::FrameComposer(const GlContext& gl, const mjModel* model, const Plan& plan, const FlightLog& log,
                             const VideoSettings& settings)
    : log_(log),
      s_(settings),
      renderer_(gl, model, sceneOptions(settings, plan, log)),
      scenery_(plan, log, settings.scenery),
      props_(model, thrustMax(model)) {
  t0_ = log.t.front();
  t1_ = log.t.back();
  speed_ = playbackSpeed(s_, t1_ - t0_);
  // checked before the conversion: --speed 1e-9 once made this -2147483647 frames
  checkVideoFrames(s_, t1_ - t0_, "render.speed");
  frames_ = static_cast<int>(videoFrames(s_, t1_ - t0_));
  // the charts get their own opaque band: the 3D scene is not rendered behind them, which
  // saves a quarter of the (multisampled, software) fill work per frame
  scene_vp_ = renderer_.viewport();
  if (s_.strip_charts) {
    charts_ = std::make_unique<StripCharts>(plan, log);
    const int band = StripCharts::height(renderer_.viewport());
    scene_vp_.bottom += band;
    scene_vp_.height -= band;
  }
  const double fovy = renderer_.model()->vis.global.fovy;
  rig_ = std::make_unique<CameraRig>(parseCameraView(s_.camera), extentOf(plan, log),
                                     static_cast<double>(scene_vp_.width) / scene_vp_.height, fovy);
}

double FrameComposer::flightTime(int k) const { return std::min(t1_, t0_ + k * speed_ / s_.fps); }

void FrameComposer::buildScene(int k) {
  const double t = flightTime(k);
  now_ = sampleFlight(log_, t, &hint_);
  renderer_.setPose({now_.x, now_.alt, now_.theta, now_.iw});
  rig_->aim(now_.x, now_.alt, &renderer_.camera());
  renderer_.updateScene();
  if (k != last_frame_) props_.advance(now_.thrust, k > last_frame_ ? (k - last_frame_) / double(s_.fps) : 0);
  last_frame_ = k;
  props_.apply(renderer_.data(), &renderer_.scene());
  scenery_.addTo(renderer_, t, now_.thrust, rig_->window(scene_vp_.height));
}

void FrameComposer::render() {
  renderer_.render(scene_vp_);
  if (charts_) {
    const mjrRect band = {0, 0, s_.width, scene_vp_.bottom};
    mjr_rectangle(band, 0.07f, 0.08f, 0.11f, 1);
    charts_->draw(band, now_.t, &renderer_.context());
  }
  if (s_.overlay) drawOverlay(now_);
}

void FrameComposer::drawOverlay(const FlightSample& s) {
  const mjrContext* con = &renderer_.context();
  const mjrRect vp = scene_vp_;
  char values[512];
  std::snprintf(values, sizeof(values),
                "%.2f s\n%.1f m/s\n%+.2f m\n%.1f deg\n%+.1f deg\n%+.1f deg\n%.0f N\n%+.1f N m\n%s\n%gx%s",
                s.t, s.v, s.alt, s.iw * kDeg, s.alpha_e * kDeg, s.gamma * kDeg, s.thrust, s.torque,
                s_.controller.c_str(), speed_, s_.speed > 0 ? "" : " (auto)");
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, vp,
              "time\nV\naltitude\ni_w\nalpha_e\ngamma\nT\nM\ncontroller\nplayback", values, con);
  // legend of the scenery, top right: a colour swatch beside each name
  struct Item {
    const char* text;
    float r, g, b;
  };
  char tube[64], arrow[64];
  std::snprintf(tube, sizeof(tube), "gamma tube, half-width x%g", scenery_.tubeScale());
  std::snprintf(arrow, sizeof(arrow), "thrust (%g m per kN)", s_.scenery.thrust_m_per_kN);
  const Item items[] = {{"planned", 1.0f, 0.93f, 0.35f},
                        {"simulated", 1.0f, 0.45f, 0.15f},
                        {tube, 0.35f, 0.85f, 1.0f},
                        {arrow, 0.95f, 0.15f, 0.10f}};
  const int lh = con->charHeight + 6;
  int lw = 0;
  for (const Item& it : items) {
    int w = 0;
    for (const char* c = it.text; *c; ++c) w += con->charWidth[static_cast<unsigned char>(*c)];
    lw = std::max(lw, w);
  }
  const int sw = lh / 2 + 4;  // swatch width
  const int x0 = vp.left + vp.width - lw - sw - 24;
  int y = vp.bottom + vp.height - 8 - lh;
  // title, big, above the legend
  mjr_overlay(mjFONT_BIG, mjGRID_TOPRIGHT, vp, s_.title.c_str(), nullptr, con);
  y -= con->charHeightBig + 10;
  mjr_rectangle({x0 - 6, y - 4 * lh - 4, lw + sw + 22, 4 * lh + 8}, 0, 0, 0, 0.45f);
  for (const Item& it : items) {
    y -= lh;
    int w = 0;
    for (const char* c = it.text; *c; ++c) w += con->charWidth[static_cast<unsigned char>(*c)];
    mjr_rectangle({x0, y + lh / 4, sw - 4, lh / 2}, it.r, it.g, it.b, 1);
    // mjr_label centres its text: a box exactly as wide as the text left-aligns it
    mjr_label({x0 + sw, y, w, lh}, mjFONT_NORMAL, it.text, 0, 0, 0, 0, 1, 1, 1, con);
  }
}

}  // namespace tiltwing
