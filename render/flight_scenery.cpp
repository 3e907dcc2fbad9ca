#include "render/flight_scenery.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tiltwing {

namespace {

void setColor(mjvGeom* g, const float rgba[4], float emission) {
  for (int i = 0; i < 4; ++i) g->rgba[i] = rgba[i];
  g->emission = emission;
  g->specular = 0;
  g->reflectance = 0;
}

// smallest 1-2-5 multiple of `base` that is at least `min`
double niceStep(double base, double min) {
  double step = base;
  for (int i = 0; step < min && i < 60; ++i) step = base * std::pow(10.0, i / 3) * (i % 3 == 0 ? 1 : i % 3 == 1 ? 2 : 5);
  return step;
}

}  // namespace

FlightScenery::FlightScenery(const Plan& plan, const FlightLog& log, const ScenerySettings& s) : s_(s) {
  px_ = plan.x;
  pz_ = plan.alt;
  const size_t n = plan.size();
  up_z_.resize(n), lo_z_.resize(n), ux_.resize(n), lx_.resize(n);
  // the gamma tube in space: climbing along gamma_hi (gamma_lo) instead of the tube's centre line from the
  // start gives an altitude band, drawn about the planned trajectory with its half-widths exaggerated to be
  // seen (the trajectory's own distance from the tube, the model error, is reported in summary.json)
  std::vector<double> dz_hi(n, 0.0), dz_lo(n, 0.0);
  double widest = 0;
  for (size_t k = 0; k + 1 < n; ++k) {
    const double ds = plan.s[k + 1] - plan.s[k];
    const double mid = std::sin(0.5 * (plan.gamma_hi[k] + plan.gamma_lo[k]));
    dz_hi[k + 1] = dz_hi[k] + ds * (std::sin(plan.gamma_hi[k]) - mid);
    dz_lo[k + 1] = dz_lo[k] + ds * (std::sin(plan.gamma_lo[k]) - mid);
    widest = std::max({widest, std::fabs(dz_hi[k + 1]), std::fabs(dz_lo[k + 1])});
  }
  tube_scale_ = s.tube_exaggeration > 0 ? s.tube_exaggeration : widest > 0 ? niceStep(1, 1.0 / widest) : 1;
  for (size_t k = 0; k < n; ++k) {
    ux_[k] = lx_[k] = plan.x[k];
    up_z_[k] = plan.alt[k] + tube_scale_ * dz_hi[k];
    lo_z_[k] = plan.alt[k] + tube_scale_ * dz_lo[k];
  }
  tx_ = log.x;
  tz_ = log.alt;
  tt_ = log.t;
  z_min_ = std::min(*std::min_element(pz_.begin(), pz_.end()), *std::min_element(tz_.begin(), tz_.end()));
  z_max_ = std::max(*std::max_element(pz_.begin(), pz_.end()), *std::max_element(tz_.begin(), tz_.end()));
}

void FlightScenery::addPolyline(SceneRenderer& r, const std::vector<double>& x, const std::vector<double>& z,
                                size_t end, double x_lo, double x_hi, double step, float width_px,
                                const float rgba[4]) const {
  end = std::min(end, x.size());
  if (end < 2) return;
  // x is (nearly) monotone along a transition: start at the first point inside the span
  size_t k = static_cast<size_t>(std::lower_bound(x.begin(), x.begin() + end, x_lo) - x.begin());
  k = k > 0 ? k - 1 : 0;
  size_t prev = k;
  for (size_t i = k + 1; i < end; ++i) {
    const bool last = i + 1 == end;
    const double dx = x[i] - x[prev], dz = z[i] - z[prev];
    if (!last && dx * dx + dz * dz < step * step) continue;
    mjvGeom* g = r.addGeom();
    if (!g) return;
    // slightly towards the camera (-y) so the translucent tube fill does not veil the line
    mjv_makeConnector(g, mjGEOM_LINE, width_px, x[prev], -0.1, z[prev], x[i], -0.1, z[i]);
    setColor(g, rgba, 1);
    prev = i;
    if (x[i] > x_hi) break;
  }
}

void FlightScenery::addTo(SceneRenderer& r, double t, double thrust, const ViewWindow& view) const {
  const double x_lo = view.x_lo, x_hi = view.x_hi, m_per_px = view.m_per_px;
  // one segment per ~4 px keeps the curves smooth at any zoom without flooding the scene
  const double step = 4 * m_per_px;
  static const float kPath[4] = {1.0f, 0.93f, 0.35f, 1};
  static const float kEdge[4] = {0.35f, 0.85f, 1.0f, 0.9f};
  static const float kFill[4] = {0.35f, 0.80f, 1.0f, 0.22f};
  static const float kTrail[4] = {1.0f, 0.45f, 0.15f, 1};
  static const float kArrow[4] = {0.95f, 0.15f, 0.10f, 1};
  static const float kMarker[4] = {1, 1, 1, 0.35f};
  static const float kPost[4] = {0.95f, 0.95f, 0.95f, 1};

  if (s_.markers) {
    // distance posts and altitude lines on a plane just behind the wing tips (little parallax
    // against the aircraft, whose altitude they measure); labels sit on
    // short ticks near the left (altitudes) and the bottom (distances) of the frame
    const double y = 5;
    // the marker plane is further than the aircraft: the frame spans more metres there
    const double k = view.distance > 0 ? (view.distance + y) / view.distance : 1;
    const double sx_lo = view.centre_x + k * (view.screen_x_lo - view.centre_x);
    const double sx_hi = view.centre_x + k * (view.screen_x_hi - view.centre_x);
    const double sz_lo = view.centre_z + k * (view.screen_z_lo - view.centre_z);
    const double sz_hi = view.centre_z + k * (view.screen_z_hi - view.centre_z);
    const double px = k * m_per_px;  // a pixel on the marker plane [m]
    // posts at least ~130 px apart, so their labels ("x 1200 m") never overlap
    const double sp = niceStep(s_.marker_spacing_m, 130 * px);
    const double zb = z_min_ - 30, zt = z_max_ + 15;
    const double z_label = sz_lo + 0.04 * (sz_hi - sz_lo);
    for (double xm = std::ceil(std::min(x_lo, sx_lo) / sp) * sp; xm <= std::max(x_hi, sx_hi); xm += sp) {
      mjvGeom* g = r.addGeom();
      if (!g) break;
      mjv_makeConnector(g, mjGEOM_LINE, 2, xm, y, std::min(zb, z_label), xm, y, zt);
      setColor(g, kMarker, 1);
      mjvGeom* l = r.addGeom();
      if (!l) break;
      mjv_makeConnector(l, mjGEOM_LINE, 3, xm, y, z_label, xm, y, z_label + 10 * px);
      setColor(l, kPost, 1);
      std::snprintf(l->label, sizeof(l->label), "x %.0f m", std::fabs(xm) < 1e-9 ? 0.0 : xm);
    }
    const double asp = niceStep(s_.altitude_spacing_m, 45 * px);
    const double xl = sx_lo + 0.2 * (sx_hi - sx_lo);
    for (double z = std::ceil((z_min_ - 25) / asp) * asp; z <= zt; z += asp) {
      mjvGeom* g = r.addGeom();
      if (!g) break;
      mjv_makeConnector(g, mjGEOM_LINE, 1, std::min(x_lo, sx_lo), y, z, std::max(x_hi, sx_hi), y, z);
      setColor(g, kMarker, 1);
      // a connector's label sits at its centre: label a short tick instead, if it is on screen
      if (z < sz_lo + 0.12 * (sz_hi - sz_lo) || z > sz_hi - 0.03 * (sz_hi - sz_lo)) continue;
      mjvGeom* l = r.addGeom();
      if (!l) break;
      mjv_makeConnector(l, mjGEOM_LINE, 3, xl, y, z, xl + 10 * px, y, z);
      setColor(l, kPost, 1);
      std::snprintf(l->label, sizeof(l->label), "alt %+.0f m", std::fabs(z) < 1e-9 ? 0.0 : z);  // no "-0"
    }
  }
  if (s_.tube) {
    addPolyline(r, ux_, up_z_, ux_.size(), x_lo, x_hi, step, 2, kEdge);
    addPolyline(r, lx_, lo_z_, lx_.size(), x_lo, x_hi, step, 2, kEdge);
    // translucent fill: one thin box per coarse step between the band edges
    const double fill_step = std::max(step * 4, 0.5);
    size_t k = static_cast<size_t>(std::lower_bound(px_.begin(), px_.end(), x_lo) - px_.begin());
    k = k > 0 ? k - 1 : 0;
    size_t prev = k;
    for (size_t i = k + 1; i < px_.size(); ++i) {
      if (px_[i] - px_[prev] < fill_step && i + 1 != px_.size()) continue;
      const double cx = 0.25 * (ux_[prev] + ux_[i] + lx_[prev] + lx_[i]);
      const double cz = 0.25 * (up_z_[prev] + up_z_[i] + lo_z_[prev] + lo_z_[i]);
      const double h = 0.25 * std::fabs(up_z_[prev] + up_z_[i] - lo_z_[prev] - lo_z_[i]);
      const double dx = px_[i] - px_[prev], dz = pz_[i] - pz_[prev];
      const double len = std::hypot(dx, dz);
      prev = i;
      if (h < 0.5 * m_per_px || len <= 0) continue;
      mjvGeom* g = r.addGeom();
      if (!g) break;
      // box x along the segment, z across it, thin in y
      const double c = dx / len, s = dz / len;
      const mjtNum size[3] = {0.5 * len, 0.02, h};
      const mjtNum pos[3] = {cx, 0.1, cz};
      const mjtNum mat[9] = {c, 0, -s, 0, 1, 0, s, 0, c};
      mjv_initGeom(g, mjGEOM_BOX, size, pos, mat, kFill);
      g->category = mjCAT_DECOR;
      setColor(g, kFill, 0.6f);
      if (px_[i] > x_hi) break;
    }
  }
  if (s_.path) addPolyline(r, px_, pz_, px_.size(), x_lo, x_hi, step, 3, kPath);
  if (s_.trail) {
    const size_t end = static_cast<size_t>(std::upper_bound(tt_.begin(), tt_.end(), t) - tt_.begin());
    addPolyline(r, tx_, tz_, end, x_lo, x_hi, step, 3, kTrail);
  }
  if (s_.thrust_arrow && thrust > 0) {
    const mjModel* m = r.model();
    const mjData* d = r.data();
    const int site = mj_name2id(m, mjOBJ_SITE, "thrust_site");
    const int wing = mj_name2id(m, mjOBJ_BODY, "wing");
    double o[3] = {d->qpos[0], 0, 0}, a[3] = {1, 0, 0};
    if (site >= 0) {
      for (int i = 0; i < 3; ++i) o[i] = d->site_xpos[3 * site + i], a[i] = d->site_xmat[9 * site + 3 * i + 2];
    } else if (wing >= 0) {
      for (int i = 0; i < 3; ++i) o[i] = d->xpos[3 * wing + i], a[i] = d->xmat[9 * wing + 3 * i];
    }
    const double len = s_.thrust_m_per_kN * thrust / 1000;
    // start just beyond the propeller hubs, so neither wing nor nacelles hide a short arrow
    for (int i = 0; i < 3; ++i) o[i] += 1.35 * a[i];
    mjvGeom* g = r.addGeom();
    if (g) {
      // in front of the wing (toward the camera at -y) so the fuselage does not hide it
      const double w = std::max(0.12, 3 * m_per_px);
      const double y = -0.95;  // on the camera side of the fuselage (radius 0.62)
      // MuJoCo 2.2.2 draws an arrow half as long as its connector (shaft size/3, head size/6)
      const double c = 2 * len;
      mjv_makeConnector(g, mjGEOM_ARROW, w, o[0], o[1] + y, o[2], o[0] + a[0] * c, o[1] + y + a[1] * c,
                        o[2] + a[2] * c);
      setColor(g, kArrow, 0.35f);
      g->specular = 0.3f;
    }
  }
}

}  // namespace tiltwing
