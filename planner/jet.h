// Second-order forward-mode automatic differentiation: a value with its gradient and Hessian in a
// fixed number of variables. Used where a solver needs exact second derivatives of the wake
// aerodynamics, whose hand-written Hessians would be long and fragile.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace tiltwing {

/// f, grad f (N) and the Hessian of f (N x N, symmetric) at one point.
template <int N>
struct Jet {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  double v = 0;
  Vec g = Vec::Zero();
  Mat h = Mat::Zero();

  Jet() = default;
  /// A constant.
  Jet(double value) : v(value) {}  // NOLINT: implicit on purpose, constants mix freely
  /// The i-th independent variable at value x.
  static Jet variable(double x, int i) {
    Jet j(x);
    j.g(i) = 1;
    return j;
  }
};

/// Applies a scalar function with derivatives f0, f1, f2 at a.v: the chain rule to second order.
template <int N>
inline Jet<N> chain(const Jet<N>& a, double f0, double f1, double f2) {
  Jet<N> r;
  r.v = f0;
  r.g = f1 * a.g;
  r.h = f1 * a.h + f2 * a.g * a.g.transpose();
  return r;
}

template <int N>
inline Jet<N> operator+(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  r.h = a.h + b.h;
  return r;
}
template <int N>
inline Jet<N> operator-(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  r.h = a.h - b.h;
  return r;
}
template <int N>
inline Jet<N> operator-(const Jet<N>& a) {
  Jet<N> r;
  r.v = -a.v;
  r.g = -a.g;
  r.h = -a.h;
  return r;
}
template <int N>
inline Jet<N> operator*(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  r.v = a.v * b.v;
  r.g = a.v * b.g + b.v * a.g;
  r.h = a.v * b.h + b.v * a.h + a.g * b.g.transpose() + b.g * a.g.transpose();
  return r;
}
template <int N>
inline Jet<N> operator*(double s, const Jet<N>& a) {
  Jet<N> r;
  r.v = s * a.v;
  r.g = s * a.g;
  r.h = s * a.h;
  return r;
}
template <int N>
inline Jet<N> operator*(const Jet<N>& a, double s) {
  return s * a;
}
template <int N>
inline Jet<N> operator+(const Jet<N>& a, double s) {
  Jet<N> r = a;
  r.v += s;
  return r;
}
template <int N>
inline Jet<N> operator+(double s, const Jet<N>& a) {
  return a + s;
}
template <int N>
inline Jet<N> operator-(const Jet<N>& a, double s) {
  return a + (-s);
}
template <int N>
inline Jet<N> operator-(double s, const Jet<N>& a) {
  return (-a) + s;
}
/// 1/b by the chain rule, then a product.
template <int N>
inline Jet<N> operator/(const Jet<N>& a, const Jet<N>& b) {
  const double ib = 1.0 / b.v;
  return a * chain(b, ib, -ib * ib, 2 * ib * ib * ib);
}
template <int N>
inline Jet<N> operator/(const Jet<N>& a, double s) {
  return (1.0 / s) * a;
}

template <int N>
inline Jet<N> sin(const Jet<N>& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return chain(a, s, c, -s);
}
template <int N>
inline Jet<N> cos(const Jet<N>& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return chain(a, c, -s, -c);
}
template <int N>
inline Jet<N> sqrt(const Jet<N>& a) {
  const double r = std::sqrt(a.v);
  return chain(a, r, 0.5 / r, -0.25 / (r * a.v));
}
/// asin on (-1, 1); the derivatives are singular at the ends.
template <int N>
inline Jet<N> asin(const Jet<N>& a) {
  const double q = 1.0 - a.v * a.v, rq = std::sqrt(q);
  return chain(a, std::asin(a.v), 1.0 / rq, a.v / (q * rq));
}

// plain doubles, so that templated model code reads the same for both
using std::asin;
using std::cos;
using std::sin;
using std::sqrt;

/// Value of a jet or a double.
template <int N>
inline double valueOf(const Jet<N>& a) {
  return a.v;
}
inline double valueOf(double a) { return a; }

}  // namespace tiltwing
