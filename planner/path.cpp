#include "planner/path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tiltwing {

namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kMaxSlopeDeg = 85.0;  // beyond this the x-parameterisation is too ill-conditioned
// the dense tables hold a point per centimetre: 20 km is 2e6 points (48 MB); 1000 km once took 2.4 GB
// and 15 s before any check, and three such segments ended in std::bad_alloc
constexpr double kMaxExtentM = 20000.0;

// index i with v[i] <= t < v[i+1], clamped to [0, n-2]
size_t bracket(const std::vector<double>& v, double t) {
  auto it = std::upper_bound(v.begin(), v.end(), t);
  size_t i = it == v.begin() ? 0 : static_cast<size_t>(it - v.begin()) - 1;
  return std::min(i, v.size() - 2);
}

// `to` at `v` on the increasing table `from` (both from 0), clamped to the table: linear within a cell,
// because s, the integral of sqrt(1 + alt'^2), is nearly linear in x on the dense table
double tableLookup(const std::vector<double>& from, const std::vector<double>& to, double v) {
  if (v <= 0) return 0;
  if (v >= from.back()) return to.back();
  const size_t i = bracket(from, v);
  const double t = (v - from[i]) / (from[i + 1] - from[i]);
  return to[i] + t * (to[i + 1] - to[i]);
}

}  // namespace

Path::Path(const PathSpec& spec) : spec_(spec) {
  double x_end = 0;
  switch (spec.type) {
    case PathSpec::Type::Level:
      x_end = spec.length_m;
      break;
    case PathSpec::Type::Segments:
      if (spec.segments.empty()) throw PathError("path: 'segments' is empty");
      for (const auto& seg : spec.segments) {
        if (!(seg.length_m > 0)) throw PathError("path: every segment needs a positive length_m");
        if (std::fabs(seg.gamma_deg) > kMaxSlopeDeg) {
          throw PathError("path: segment gamma_deg must lie within +-" + std::to_string(int(kMaxSlopeDeg)) + " deg");
        }
        x_end += seg.length_m;
      }
      break;
    case PathSpec::Type::Polyline: {
      const auto& wx = spec.way_x;
      if (wx.size() < 2 || wx.size() != spec.way_alt.size()) throw PathError("path: 'waypoints' needs at least 2 points");
      if (wx[0] != 0) throw PathError("path: the first waypoint must be at x = 0");
      for (size_t i = 1; i < wx.size(); ++i) {
        if (!(wx[i] > wx[i - 1])) {
          throw PathError("path: waypoint " + std::to_string(i) + " doubles back (x must increase strictly)");
        }
        const double slope = std::atan2(spec.way_alt[i] - spec.way_alt[i - 1], wx[i] - wx[i - 1]) / kDegToRad;
        if (std::fabs(slope) > kMaxSlopeDeg) {
          throw PathError("path: leg " + std::to_string(i) + " is steeper than " + std::to_string(int(kMaxSlopeDeg)) + " deg");
        }
      }
      x_end = wx.back();
      if (spec.smooth) {
        // Fritsch-Carlson monotone cubic slopes: no overshoot between waypoints
        const size_t n = wx.size();
        std::vector<double> h(n - 1), m(n - 1);
        for (size_t i = 0; i + 1 < n; ++i) {
          h[i] = wx[i + 1] - wx[i];
          m[i] = (spec.way_alt[i + 1] - spec.way_alt[i]) / h[i];
        }
        pchip_d_.assign(n, 0.0);
        pchip_d_[0] = m[0];
        pchip_d_[n - 1] = m[n - 2];
        for (size_t i = 1; i + 1 < n; ++i) {
          if (m[i - 1] * m[i] <= 0) {
            pchip_d_[i] = 0;
          } else {
            const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
            pchip_d_[i] = (w1 + w2) / (w1 / m[i - 1] + w2 / m[i]);
          }
        }
      }
      break;
    }
    case PathSpec::Type::CosineClimb:
      if (!(spec.climb_length_m > 0)) throw PathError("path: climb_length_m must be positive");
      if (std::fabs(std::atan(spec.climb_height_m * M_PI / (2 * spec.climb_length_m))) > kMaxSlopeDeg * kDegToRad) {
        throw PathError("path: the cosine climb is too steep");
      }
      x_end = spec.climb_length_m;
      break;
    case PathSpec::Type::EasedClimb:
      if (!(spec.climb_length_m > 0)) throw PathError("path: climb_length_m must be positive");
      if (std::fabs(std::atan(2 * spec.climb_height_m / spec.climb_length_m)) > kMaxSlopeDeg * kDegToRad) {
        throw PathError("path: the eased climb is too steep (its final slope is 2 height_m / length_m)");
      }
      x_end = spec.climb_length_m;
      break;
  }
  if (!(x_end > 0) || !std::isfinite(x_end)) throw PathError("path: its horizontal length must be positive and finite");
  if (x_end > kMaxExtentM) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "path: it extends %.6g m horizontally; at most %.0f m (20 km) are supported", x_end,
                  kMaxExtentM);
    throw PathError(buf);
  }

  // dense tables: Simpson-free but fine (~1 cm) chords give arc length to ~1e-8 relative
  const size_t n = std::max<size_t>(2001, static_cast<size_t>(std::ceil(x_end / 0.01)) + 1);
  x_.resize(n);
  s_.resize(n);
  alt_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    x_[i] = x_end * static_cast<double>(i) / static_cast<double>(n - 1);
    alt_[i] = evalAlt(x_[i]);
    if (!std::isfinite(alt_[i])) throw PathError("path: altitude is not finite");
  }
  // breakpoints of piecewise-linear paths must be table points, or corners get cut
  s_[0] = 0;
  for (size_t i = 1; i < n; ++i) {
    // integrate sqrt(1 + alt'^2) with the midpoint slope: exact for straight pieces
    const double xm = 0.5 * (x_[i] + x_[i - 1]);
    const double sl = evalSlope(xm);
    s_[i] = s_[i - 1] + (x_[i] - x_[i - 1]) * std::sqrt(1 + sl * sl);
  }
}

double Path::evalAlt(double x) const {
  switch (spec_.type) {
    case PathSpec::Type::Level:
      return 0;
    case PathSpec::Type::Segments: {
      double x0 = 0, a = 0;
      for (const auto& seg : spec_.segments) {
        const double t = std::tan(seg.gamma_deg * kDegToRad);
        if (x <= x0 + seg.length_m) return a + (x - x0) * t;
        a += seg.length_m * t;
        x0 += seg.length_m;
      }
      return a + (x - x0) * std::tan(spec_.segments.back().gamma_deg * kDegToRad);
    }
    case PathSpec::Type::Polyline: {
      const auto& wx = spec_.way_x;
      const auto& wa = spec_.way_alt;
      const double xc = std::clamp(x, wx.front(), wx.back());
      const size_t i = bracket(wx, xc);
      const double h = wx[i + 1] - wx[i], t = (xc - wx[i]) / h;
      if (!spec_.smooth) return wa[i] + t * (wa[i + 1] - wa[i]);
      const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
      const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
      return h00 * wa[i] + h10 * h * pchip_d_[i] + h01 * wa[i + 1] + h11 * h * pchip_d_[i + 1];
    }
    case PathSpec::Type::CosineClimb: {
      const double xc = std::clamp(x, 0.0, spec_.climb_length_m);
      return spec_.climb_height_m * (1 - std::cos(M_PI * xc / (2 * spec_.climb_length_m)));
    }
    case PathSpec::Type::EasedClimb: {
      const double u = std::clamp(x, 0.0, spec_.climb_length_m) / spec_.climb_length_m;
      return spec_.climb_height_m * (u - std::sin(M_PI * u) / M_PI);
    }
  }
  return 0;
}

double Path::evalSlope(double x) const {
  switch (spec_.type) {
    case PathSpec::Type::Level:
      return 0;
    case PathSpec::Type::CosineClimb: {
      const double xc = std::clamp(x, 0.0, spec_.climb_length_m);
      const double k = M_PI / (2 * spec_.climb_length_m);
      return spec_.climb_height_m * k * std::sin(k * xc);
    }
    case PathSpec::Type::EasedClimb: {
      const double u = std::clamp(x, 0.0, spec_.climb_length_m) / spec_.climb_length_m;
      return spec_.climb_height_m / spec_.climb_length_m * (1 - std::cos(M_PI * u));
    }
    case PathSpec::Type::Segments: {
      double x0 = 0;
      for (const auto& seg : spec_.segments) {
        if (x < x0 + seg.length_m) return std::tan(seg.gamma_deg * kDegToRad);
        x0 += seg.length_m;
      }
      return std::tan(spec_.segments.back().gamma_deg * kDegToRad);
    }
    case PathSpec::Type::Polyline: {
      const auto& wx = spec_.way_x;
      const auto& wa = spec_.way_alt;
      const double xc = std::clamp(x, wx.front(), wx.back());
      const size_t i = bracket(wx, xc);
      const double h = wx[i + 1] - wx[i], t = (xc - wx[i]) / h;
      if (!spec_.smooth) return (wa[i + 1] - wa[i]) / h;
      const double d00 = 6 * t * t - 6 * t, d10 = 3 * t * t - 4 * t + 1;
      const double d01 = -6 * t * t + 6 * t, d11 = 3 * t * t - 2 * t;
      return (d00 * wa[i] + d01 * wa[i + 1]) / h + d10 * pchip_d_[i] + d11 * pchip_d_[i + 1];
    }
  }
  return 0;
}

double Path::altitude(double x) const { return evalAlt(std::clamp(x, 0.0, xEnd())); }

double Path::slopeAngle(double x) const { return std::atan(evalSlope(std::clamp(x, 0.0, xEnd()))); }

double Path::xAt(double s) const { return tableLookup(s_, x_, s); }

double Path::sAt(double x) const { return tableLookup(x_, s_, x); }

double Path::crossTrack(double x, double alt, double* s_nearest) const {
  // coarse search on the dense table, then the signed perpendicular distance to the nearest chord
  size_t best = 0;
  double bd = 1e300;
  const size_t stride = std::max<size_t>(1, x_.size() / 2000);
  for (size_t i = 0; i < x_.size(); i += stride) {
    const double d = (x_[i] - x) * (x_[i] - x) + (alt_[i] - alt) * (alt_[i] - alt);
    if (d < bd) {
      bd = d;
      best = i;
    }
  }
  const size_t lo = best > stride ? best - stride : 0, hi = std::min(x_.size() - 1, best + stride);
  for (size_t i = lo; i <= hi; ++i) {
    const double d = (x_[i] - x) * (x_[i] - x) + (alt_[i] - alt) * (alt_[i] - alt);
    if (d < bd) {
      bd = d;
      best = i;
    }
  }
  // the foot of the perpendicular lies on one of the two chords meeting at the nearest node
  double best_dist = 1e300, best_cross = 0, best_s = 0;
  for (size_t i = best > 0 ? best - 1 : 0; i <= std::min(best, x_.size() - 2); ++i) {
    const double ex = x_[i + 1] - x_[i], ea = alt_[i + 1] - alt_[i];
    const double len2 = ex * ex + ea * ea;
    const double u = std::clamp(((x - x_[i]) * ex + (alt - alt_[i]) * ea) / len2, 0.0, 1.0);
    const double px = x_[i] + u * ex, pa = alt_[i] + u * ea;
    const double dist = std::hypot(x - px, alt - pa);
    if (dist < best_dist) {
      best_dist = dist;
      best_cross = ex * (alt - alt_[i]) - ea * (x - x_[i]);  // > 0 above the path
      best_s = s_[i] + u * (s_[i + 1] - s_[i]);
    }
  }
  if (s_nearest) *s_nearest = best_s;
  return best_cross >= 0 ? best_dist : -best_dist;
}

PathSamples discretisePath(const Path& path, const std::vector<double>& mesh) {
  if (mesh.size() < 3) throw PathError("mesh: needs at least 2 steps");
  PathSamples ps;
  const size_t n = mesh.size() - 1;
  ps.s = mesh;
  ps.delta.resize(n);
  ps.x.resize(n + 1);
  ps.alt.resize(n + 1);
  ps.gamma.resize(n);
  ps.gamma_rate.resize(n);
  for (size_t k = 0; k <= n; ++k) {
    ps.x[k] = path.xAt(mesh[k]);
    ps.alt[k] = path.altitude(ps.x[k]);
  }
  for (size_t k = 0; k < n; ++k) {
    ps.delta[k] = mesh[k + 1] - mesh[k];
    if (!(ps.delta[k] > 0)) throw PathError("mesh: steps must be positive");
    // (24) with the paper's z down: gamma* = atan(-dz/dx) = atan(d alt / dx)
    ps.gamma[k] = std::atan2(ps.alt[k + 1] - ps.alt[k], ps.x[k + 1] - ps.x[k]);
  }
  // (25)
  for (size_t k = 0; k + 1 < n; ++k) ps.gamma_rate[k] = (ps.gamma[k + 1] - ps.gamma[k]) / ps.delta[k];
  ps.gamma_rate[n - 1] = ps.gamma_rate[n - 2];
  return ps;
}

}  // namespace tiltwing
