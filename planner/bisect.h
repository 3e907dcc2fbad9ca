// Bisection on a bracket [a, b]: the one root finder of the planner's scalar searches (trim thrust,
// alpha-bound edges, the coarse trim that sizes the mesh, the start ramp's time at a distance).
#pragma once

namespace tiltwing {

/// The bracket after bisection: `a` always satisfies the predicate's side, `b` the other.
struct Bracket {
  double a = 0, b = 0;
  /// The midpoint of the bracket.
  double mid() const { return 0.5 * (a + b); }
};

/// Halves [a, b] `iterations` times, moving `a` to the midpoint where `on_a_side(mid)` holds and `b`
/// otherwise; `a` may lie above `b`.
template <class Predicate>
Bracket bisect(double a, double b, int iterations, Predicate on_a_side) {
  for (int it = 0; it < iterations; ++it) {
    const double m = 0.5 * (a + b);
    (on_a_side(m) ? a : b) = m;
  }
  return {a, b};
}

}  // namespace tiltwing
