// The prescribed flight path: altitude as a function of horizontal distance, parameterised
// by arc length s, and its discretisation into gamma* and gamma*' (eqs 24-25).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace tiltwing {

/// Invalid path description (e.g. doubles back, too steep); message names the reason.
class PathError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// How the path is given in the scenario.
struct PathSpec {
  enum class Type { Level, Segments, Polyline, CosineClimb, EasedClimb };
  Type type = Type::Level;
  double length_m = 500;                 // Level: horizontal length
  struct Segment {
    double length_m = 0;                 // horizontal length of the segment [m]
    double gamma_deg = 0;                // its constant flight-path angle, positive climbing
  };
  std::vector<Segment> segments;         // Segments: joined end to end
  std::vector<double> way_x, way_alt;    // Polyline: waypoints (x [m], altitude [m], positive up)
  bool smooth = false;                   // Polyline: monotone cubic (PCHIP) instead of straight lines
  double climb_height_m = 200;           // CosineClimb: h(x) = H (1 - cos(pi x / (2 X)));
                                         // EasedClimb: h(x) = H (x/X - sin(pi x/X) / pi), whose slope rises
                                         //   as a raised cosine from 0 to 2H/X with zero curvature at both ends
  double climb_length_m = 500;           //   X, horizontal length
};

/// A path alt(x), x from 0 to x_end, with arc length tables; altitude positive up.
class Path {
 public:
  /// Builds the path; throws PathError if it is empty, doubles back, is vertical or extends beyond 20 km.
  explicit Path(const PathSpec& spec);

  double length() const { return s_.back(); }  ///< total arc length [m]
  double xEnd() const { return x_.back(); }    ///< horizontal extent [m]
  /// Altitude at horizontal position x (clamped to the path).
  double altitude(double x) const;
  /// Horizontal position at arc length s.
  double xAt(double s) const;
  /// Arc length at horizontal position x.
  double sAt(double x) const;
  /// Local flight-path angle of the path at x [rad].
  double slopeAngle(double x) const;
  /// Signed distance from the point (x, alt) to the path, positive above, and the nearest arc length.
  double crossTrack(double x, double alt, double* s_nearest = nullptr) const;

 private:
  double evalAlt(double x) const;
  double evalSlope(double x) const;
  PathSpec spec_;
  std::vector<double> pchip_d_;          // PCHIP slopes at the waypoints
  std::vector<double> x_, s_, alt_;      // dense tables (n): horizontal position, arc length, altitude
};

/// The path evaluated on a mesh of arc lengths s_0..s_N: positions and (24)-(25).
struct PathSamples {
  std::vector<double> s;           // (N+1) arc length [m]
  std::vector<double> delta;       // (N)   steps s_{k+1}-s_k [m]
  std::vector<double> x, alt;      // (N+1) position [m], altitude positive up
  std::vector<double> gamma;       // (N)   gamma*_k, (24) [rad]
  std::vector<double> gamma_rate;  // (N)   gamma*'_k, (25) [rad/m]
};

/// Discretises the path on the given mesh (strictly increasing, from 0 to length()).
PathSamples discretisePath(const Path& path, const std::vector<double>& mesh);

}  // namespace tiltwing
