// nrtrack/dual.hpp — forward-mode dual numbers with N tangent lanes.
//
// A vehicle model is written once as a template on its scalar type S. Instantiated with
// S = double it is the simulation model; with S = Dual<N> one evaluation also returns N
// directional derivatives, i.e. exact Jacobian-vector products. Tangents live in a fixed-size
// array so the loops below vectorise and nothing allocates.
//
// Model code must use only the operations defined here (+ - * /, sin, cos, sincos, tan, sqrt,
// atan2, exp, log, square) through unqualified calls (`using std::sin;` then `sin(x)`), so the
// same source also works with the code-generation tracer.
#pragma once

#include <array>
#include <cmath>

namespace nrtrack {

template <int N>
struct Dual {
  static_assert(N >= 1, "a dual number needs at least one tangent lane");
  double v = 0.0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants mix freely with duals

  Dual& operator+=(const Dual& o) {
    v += o.v;
    for (int i = 0; i < N; ++i) d[i] += o.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    for (int i = 0; i < N; ++i) d[i] -= o.d[i];
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    for (int i = 0; i < N; ++i) d[i] = d[i] * o.v + v * o.d[i];
    v *= o.v;
    return *this;
  }
  Dual& operator*=(double s) {
    v *= s;
    for (int i = 0; i < N; ++i) d[i] *= s;
    return *this;
  }
  Dual& operator/=(const Dual& o) { return *this = *this / o; }

  // Chain rule for a scalar function with value fv and derivative dfv at v.
  Dual chain(double fv, double dfv) const {
    Dual r(fv);
    for (int i = 0; i < N; ++i) r.d[i] = dfv * d[i];
    return r;
  }

  friend Dual operator+(Dual a, const Dual& b) { return a += b; }
  friend Dual operator-(Dual a, const Dual& b) { return a -= b; }
  friend Dual operator-(const Dual& a) {
    Dual r(-a.v);
    for (int i = 0; i < N; ++i) r.d[i] = -a.d[i];
    return r;
  }
  friend Dual operator*(Dual a, const Dual& b) { return a *= b; }
  friend Dual operator*(Dual a, double s) { return a *= s; }
  friend Dual operator*(double s, Dual a) { return a *= s; }
  friend Dual operator+(Dual a, double s) { a.v += s; return a; }
  friend Dual operator+(double s, Dual a) { a.v += s; return a; }
  friend Dual operator-(Dual a, double s) { a.v -= s; return a; }
  friend Dual operator-(double s, const Dual& a) { return s + (-a); }
  friend Dual operator/(const Dual& a, double s) { return a * (1.0 / s); }
  friend Dual operator/(const Dual& a, const Dual& b) {
    const double ib = 1.0 / b.v;
    Dual r(a.v * ib);
    for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) * ib;
    return r;
  }
  friend Dual operator/(double s, const Dual& b) {
    const double ib = 1.0 / b.v;
    return b.chain(s * ib, -s * ib * ib);
  }

  friend Dual sin(const Dual& a) { return a.chain(std::sin(a.v), std::cos(a.v)); }
  friend Dual cos(const Dual& a) { return a.chain(std::cos(a.v), -std::sin(a.v)); }
  // One trig evaluation for both: models call this wherever they need sin and cos of one angle.
  friend void sincos(const Dual& a, Dual& s, Dual& c) {
    const double sv = std::sin(a.v), cv = std::cos(a.v);
    s = a.chain(sv, cv);
    c = a.chain(cv, -sv);
  }
  friend Dual tan(const Dual& a) {
    const double t = std::tan(a.v);
    return a.chain(t, 1.0 + t * t);
  }
  friend Dual sqrt(const Dual& a) {
    const double s = std::sqrt(a.v);
    return a.chain(s, 0.5 / s);
  }
  friend Dual exp(const Dual& a) {
    const double e = std::exp(a.v);
    return a.chain(e, e);
  }
  friend Dual log(const Dual& a) { return a.chain(std::log(a.v), 1.0 / a.v); }
  friend Dual atan2(const Dual& y, const Dual& x) {
    const double r2 = x.v * x.v + y.v * y.v;
    Dual r(std::atan2(y.v, x.v));
    for (int i = 0; i < N; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / r2;
    return r;
  }
  friend Dual square(const Dual& a) { return a.chain(a.v * a.v, 2.0 * a.v); }
};

// Scalar versions so model templates compile unchanged for S = double.
inline void sincos(double a, double& s, double& c) {
  s = std::sin(a);
  c = std::cos(a);
}
inline double square(double a) { return a * a; }

// The value part of any scalar the models are instantiated with.
inline double value_of(double a) { return a; }
template <int N>
double value_of(const Dual<N>& a) {
  return a.v;
}

}  // namespace nrtrack
