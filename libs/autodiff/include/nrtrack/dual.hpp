// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/dual.hpp — forward-mode dual numbers with N tangent lanes.
//
// A vehicle model is written once as a template on its scalar type S. Instantiated with
// S = double it is the simulation model; with S = Dual<N> one evaluation also returns N
// directional derivatives, i.e. exact Jacobian-vector products. Nothing allocates.
//
// Model code must use only the operations defined here (+ - * /, sin, cos, sincos, tan, sqrt,
// atan2, exp, log, square) through unqualified calls (`using std::sin;` then `sin(x)`), so the
// same source also works with the code-generation tracer.
//
// Speed matters here: the NR controller evaluates f<Dual<5>> 480 times per tick. Hence
//  - the tangents are GCC/Clang vector-extension registers (4-wide, then a 2-wide and/or a
//    scalar tail), so a tangent operation is a few SIMD instructions (two for Dual<5>) instead
//    of a loop the compiler may or may not vectorise;
//  - Dual() leaves the number uninitialised, as double does, so the jvp adapter's arrays of
//    duals cost no memset (Dual(0.0) is zero);
//  - every operation is forced inline: with N = 5..16 GCC otherwise stops inlining operator*=
//    half-way through a model and passes 100-byte temporaries through memory;
//  - sin and cos of a Dual come from one inline polynomial (nrtrack/sincos.h) that the
//    compiler interleaves with the rest of the model, instead of a libm call per angle.
//    Its value part agrees with std::sin/std::cos to 1-2 ulp; f<double> still calls libm.
#pragma once

#include <nrtrack/sincos.h>

#include <cmath>
#include <cstdint>

#define NRTRACK_DUAL_INLINE __attribute__((always_inline)) inline

namespace nrtrack {

namespace dual_detail {

// aligned(8): a Dual<5> is then 48 contiguous bytes {v, 4 lanes, 1 lane}. With the vectors'
// natural 32-byte alignment it had holes, and GCC copied it through memory instead of keeping
// it in registers (jvp with 5 tangents took 3x as long as with 4).
typedef double Vec4 __attribute__((vector_size(32), aligned(8)));
typedef double Vec2 __attribute__((vector_size(16), aligned(8)));

// Exactly N tangent values, no padding lanes: 4-wide vectors, then a 2-wide one and/or a plain
// double for the rest (GCC handles 1-element vectors poorly: the 5th lane of Dual<5> cost more
// than the first four). Trivially constructible (uninitialised) like double; value-initialise
// (Lanes{} or Lanes()) for zeros.
template <int N>
struct Storage;
template <>
struct Storage<1> {
  typedef double type;
};
template <>
struct Storage<2> {
  typedef Vec2 type;
};
template <>
struct Storage<4> {
  typedef Vec4 type;
};

// 4 x 4 transpose of the rows a, b, c, d, and unaligned vector memory access, for moving
// tangents between duals and column-major seed blocks (load_duals / store_duals below).
#if defined(__clang__) || __GNUC__ >= 12
#define NRTRACK_DUAL_SHUFFLE(x, y, i, j, k, l) __builtin_shufflevector(x, y, i, j, k, l)
#else
typedef long long ShuffleMask4 __attribute__((vector_size(32)));
#define NRTRACK_DUAL_SHUFFLE(x, y, i, j, k, l) __builtin_shuffle(x, y, ShuffleMask4{i, j, k, l})
#endif
NRTRACK_DUAL_INLINE void transpose4(Vec4& a, Vec4& b, Vec4& c, Vec4& d) {
  const Vec4 t0 = NRTRACK_DUAL_SHUFFLE(a, b, 0, 4, 2, 6), t1 = NRTRACK_DUAL_SHUFFLE(a, b, 1, 5, 3, 7);
  const Vec4 t2 = NRTRACK_DUAL_SHUFFLE(c, d, 0, 4, 2, 6), t3 = NRTRACK_DUAL_SHUFFLE(c, d, 1, 5, 3, 7);
  a = NRTRACK_DUAL_SHUFFLE(t0, t2, 0, 1, 4, 5);
  b = NRTRACK_DUAL_SHUFFLE(t1, t3, 0, 1, 4, 5);
  c = NRTRACK_DUAL_SHUFFLE(t0, t2, 2, 3, 6, 7);
  d = NRTRACK_DUAL_SHUFFLE(t1, t3, 2, 3, 6, 7);
}
#undef NRTRACK_DUAL_SHUFFLE
NRTRACK_DUAL_INLINE void load4(Vec4& v, const double* p) { __builtin_memcpy(&v, p, sizeof v); }
NRTRACK_DUAL_INLINE void store4(double* p, const Vec4& v) { __builtin_memcpy(p, &v, sizeof v); }

// d[i] = x and double(d[i]) without taking the address of a vector element (which Clang
// refuses, and which would need may_alias types that slow every model down).
template <class L>
struct LaneRef {
  L& lanes;
  int i;
  NRTRACK_DUAL_INLINE operator double() const { return lanes.get(i); }
  NRTRACK_DUAL_INLINE LaneRef& operator=(double x) {
    lanes.set(i, x);
    return *this;
  }
};

template <int N, bool Single = (N == 1 || N == 2 || N == 4)>
struct Lanes;

// One register: 1, 2 or 4 lanes.
template <int N>
struct Lanes<N, true> {
  typename Storage<N>::type a;

  NRTRACK_DUAL_INLINE double get(int i) const {
    if constexpr (N == 1) return a;
    else return a[i];
  }
  NRTRACK_DUAL_INLINE void set(int i, double x) {
    if constexpr (N == 1) a = x;
    else a[i] = x;
  }
  NRTRACK_DUAL_INLINE LaneRef<Lanes> operator[](int i) { return {*this, i}; }
  NRTRACK_DUAL_INLINE double operator[](int i) const { return get(i); }
  // The lanes of four consecutive rows r[0..3] from / to a column-major block: lane j of row k
  // is t[j * stride + k]. Four lanes go through one 4 x 4 transpose.
  static NRTRACK_DUAL_INLINE void load_rows4(Lanes* const r[4], const double* t, int stride) {
    if constexpr (N == 4) {
      Vec4 c0, c1, c2, c3;
      load4(c0, t);
      load4(c1, t + stride);
      load4(c2, t + 2 * stride);
      load4(c3, t + 3 * stride);
      transpose4(c0, c1, c2, c3);
      r[0]->a = c0;
      r[1]->a = c1;
      r[2]->a = c2;
      r[3]->a = c3;
    } else {
      for (int k = 0; k < 4; ++k)
        for (int j = 0; j < N; ++j) r[k]->set(j, t[j * stride + k]);
    }
  }
  static NRTRACK_DUAL_INLINE void store_rows4(const Lanes* const r[4], double* t, int stride) {
    if constexpr (N == 4) {
      Vec4 c0 = r[0]->a, c1 = r[1]->a, c2 = r[2]->a, c3 = r[3]->a;
      transpose4(c0, c1, c2, c3);
      store4(t, c0);
      store4(t + stride, c1);
      store4(t + 2 * stride, c2);
      store4(t + 3 * stride, c3);
    } else {
      for (int k = 0; k < 4; ++k)
        for (int j = 0; j < N; ++j) t[j * stride + k] = r[k]->get(j);
    }
  }
  NRTRACK_DUAL_INLINE Lanes& operator+=(const Lanes& o) { a += o.a; return *this; }
  NRTRACK_DUAL_INLINE Lanes& operator-=(const Lanes& o) { a -= o.a; return *this; }
  NRTRACK_DUAL_INLINE Lanes& operator*=(double s) { a *= s; return *this; }
  // this = this * s + o * t, the shape of the product rule.
  NRTRACK_DUAL_INLINE void scale_add(double s, const Lanes& o, double t) { a = a * s + o.a * t; }
  NRTRACK_DUAL_INLINE void negate() { a = -a; }
};

// A head of H = 4 lanes (2 for N = 3) and the N - H others.
template <int N>
struct Lanes<N, false> {
  static constexpr int H = N > 4 ? 4 : 2;
  Lanes<H> head;
  Lanes<N - H> rest;

  NRTRACK_DUAL_INLINE double get(int i) const { return i < H ? head.get(i) : rest.get(i - H); }
  NRTRACK_DUAL_INLINE void set(int i, double x) {
    if (i < H) head.set(i, x);
    else rest.set(i - H, x);
  }
  NRTRACK_DUAL_INLINE LaneRef<Lanes> operator[](int i) { return {*this, i}; }
  NRTRACK_DUAL_INLINE double operator[](int i) const { return get(i); }
  static NRTRACK_DUAL_INLINE void load_rows4(Lanes* const r[4], const double* t, int stride) {
    Lanes<H>* const heads[4] = {&r[0]->head, &r[1]->head, &r[2]->head, &r[3]->head};
    Lanes<N - H>* const rests[4] = {&r[0]->rest, &r[1]->rest, &r[2]->rest, &r[3]->rest};
    Lanes<H>::load_rows4(heads, t, stride);
    Lanes<N - H>::load_rows4(rests, t + H * stride, stride);
  }
  static NRTRACK_DUAL_INLINE void store_rows4(const Lanes* const r[4], double* t, int stride) {
    const Lanes<H>* const heads[4] = {&r[0]->head, &r[1]->head, &r[2]->head, &r[3]->head};
    const Lanes<N - H>* const rests[4] = {&r[0]->rest, &r[1]->rest, &r[2]->rest, &r[3]->rest};
    Lanes<H>::store_rows4(heads, t, stride);
    Lanes<N - H>::store_rows4(rests, t + H * stride, stride);
  }
  NRTRACK_DUAL_INLINE Lanes& operator+=(const Lanes& o) {
    head += o.head;
    rest += o.rest;
    return *this;
  }
  NRTRACK_DUAL_INLINE Lanes& operator-=(const Lanes& o) {
    head -= o.head;
    rest -= o.rest;
    return *this;
  }
  NRTRACK_DUAL_INLINE Lanes& operator*=(double s) {
    head *= s;
    rest *= s;
    return *this;
  }
  NRTRACK_DUAL_INLINE void scale_add(double s, const Lanes& o, double t) {
    head.scale_add(s, o.head, t);
    rest.scale_add(s, o.rest, t);
  }
  NRTRACK_DUAL_INLINE void negate() {
    head.negate();
    rest.negate();
  }
};

}  // namespace dual_detail

// sin and cos of one angle, inline (nrtrack/sincos.h, the copy generated model code uses too).
NRTRACK_DUAL_INLINE void dual_sincos(double a, double& s, double& c) { nrtrack_sincos(a, &s, &c); }

template <int N>
struct Dual {
  static_assert(N >= 1, "a dual number needs at least one tangent lane");
  using Tangents = dual_detail::Lanes<N>;

  double v;
  Tangents d;  // d[i], i < N: the tangent lanes

  // Uninitialised, like double: `S x;` in a model is as undefined for Dual as for double, and
  // arrays of duals cost no memset. Dual(0.0) is zero.
  Dual() = default;
  Dual(double value) : v(value), d() {}  // NOLINT: constants mix freely with duals


  NRTRACK_DUAL_INLINE Dual& operator+=(const Dual& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  NRTRACK_DUAL_INLINE Dual& operator-=(const Dual& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  NRTRACK_DUAL_INLINE Dual& operator*=(const Dual& o) {
    d.scale_add(o.v, o.d, v);
    v *= o.v;
    return *this;
  }
  NRTRACK_DUAL_INLINE Dual& operator*=(double s) {
    v *= s;
    d *= s;
    return *this;
  }
  NRTRACK_DUAL_INLINE Dual& operator/=(const Dual& o) { return *this = *this / o; }

  // Chain rule for a scalar function with value fv and derivative dfv at v.
  NRTRACK_DUAL_INLINE Dual chain(double fv, double dfv) const {
    Dual r;
    r.v = fv;
    r.d = d;
    r.d *= dfv;
    return r;
  }

  friend NRTRACK_DUAL_INLINE Dual operator+(Dual a, const Dual& b) { return a += b; }
  friend NRTRACK_DUAL_INLINE Dual operator-(Dual a, const Dual& b) { return a -= b; }
  friend NRTRACK_DUAL_INLINE Dual operator-(Dual a) {
    a.v = -a.v;
    a.d.negate();
    return a;
  }
  friend NRTRACK_DUAL_INLINE Dual operator*(Dual a, const Dual& b) { return a *= b; }
  friend NRTRACK_DUAL_INLINE Dual operator*(Dual a, double s) { return a *= s; }
  friend NRTRACK_DUAL_INLINE Dual operator*(double s, Dual a) { return a *= s; }
  friend NRTRACK_DUAL_INLINE Dual operator+(Dual a, double s) { a.v += s; return a; }
  friend NRTRACK_DUAL_INLINE Dual operator+(double s, Dual a) { a.v += s; return a; }
  friend NRTRACK_DUAL_INLINE Dual operator-(Dual a, double s) { a.v -= s; return a; }
  friend NRTRACK_DUAL_INLINE Dual operator-(double s, const Dual& a) { return s + (-a); }
  friend NRTRACK_DUAL_INLINE Dual operator/(const Dual& a, double s) { return a * (1.0 / s); }
  friend NRTRACK_DUAL_INLINE Dual operator/(const Dual& a, const Dual& b) {
    const double ib = 1.0 / b.v;
    Dual r;
    r.v = a.v * ib;
    r.d = a.d;
    r.d.scale_add(ib, b.d, -r.v * ib);  // (a' - (a/b) b') / b
    return r;
  }
  friend NRTRACK_DUAL_INLINE Dual operator/(double s, const Dual& b) {
    const double ib = 1.0 / b.v;
    return b.chain(s * ib, -s * ib * ib);
  }

  friend NRTRACK_DUAL_INLINE Dual sin(const Dual& a) {
    double s, c;
    dual_sincos(a.v, s, c);
    return a.chain(s, c);
  }
  friend NRTRACK_DUAL_INLINE Dual cos(const Dual& a) {
    double s, c;
    dual_sincos(a.v, s, c);
    return a.chain(c, -s);
  }
  // One reduction for both: models call this wherever they need sin and cos of one angle.
  friend NRTRACK_DUAL_INLINE void sincos(const Dual& a, Dual& s, Dual& c) {
    double sv, cv;
    dual_sincos(a.v, sv, cv);
    s = a.chain(sv, cv);
    c = a.chain(cv, -sv);
  }
  friend NRTRACK_DUAL_INLINE Dual tan(const Dual& a) {
    const double t = std::tan(a.v);
    return a.chain(t, 1.0 + t * t);
  }
  friend NRTRACK_DUAL_INLINE Dual sqrt(const Dual& a) {
    const double s = std::sqrt(a.v);
    return a.chain(s, 0.5 / s);
  }
  friend NRTRACK_DUAL_INLINE Dual exp(const Dual& a) {
    const double e = std::exp(a.v);
    return a.chain(e, e);
  }
  friend NRTRACK_DUAL_INLINE Dual log(const Dual& a) { return a.chain(std::log(a.v), 1.0 / a.v); }
  friend NRTRACK_DUAL_INLINE Dual atan2(const Dual& y, const Dual& x) {
    const double ir2 = 1.0 / (x.v * x.v + y.v * y.v);
    Dual r;
    r.v = std::atan2(y.v, x.v);
    r.d = y.d;
    r.d.scale_add(x.v * ir2, x.d, -y.v * ir2);  // (x y' - y x') / r^2
    return r;
  }
  friend NRTRACK_DUAL_INLINE Dual square(const Dual& a) { return a.chain(a.v * a.v, 2.0 * a.v); }
};

// Scalar versions so model templates compile unchanged for S = double.
inline void sincos(double a, double& s, double& c) {
  s = std::sin(a);
  c = std::cos(a);
}
inline double square(double a) { return a * a; }

// Duals from column-major seeds, as a jvp adapter needs them: out[i].v = values[i] and
// out[i].d[j] = tangents[j * n + i] for i < n, j < N (tangents null: zero tangents). Four rows
// at a time through 4 x 4 transposes, which takes a third of the instructions of lane-by-lane
// copying (for the blimp's 16 + 12 duals of Dual<5>, 15 % of a whole NR tick).
template <int N>
void load_duals(Dual<N>* out, int n, const double* values, const double* tangents) {
  using L = dual_detail::Lanes<N>;
  for (int i = 0; i < n; ++i) out[i].v = values[i];
  if (!tangents) {
    for (int i = 0; i < n; ++i) out[i].d = L();
    return;
  }
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    L* const rows[4] = {&out[i].d, &out[i + 1].d, &out[i + 2].d, &out[i + 3].d};
    L::load_rows4(rows, tangents + i, n);
  }
  for (; i < n; ++i)
    for (int j = 0; j < N; ++j) out[i].d.set(j, tangents[j * n + i]);
}

// The reverse: values[i] = in[i].v (values may be null), tangents[j * n + i] = in[i].d[j].
template <int N>
void store_duals(const Dual<N>* in, int n, double* values, double* tangents) {
  using L = dual_detail::Lanes<N>;
  if (values)
    for (int i = 0; i < n; ++i) values[i] = in[i].v;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const L* const rows[4] = {&in[i].d, &in[i + 1].d, &in[i + 2].d, &in[i + 3].d};
    L::store_rows4(rows, tangents + i, n);
  }
  for (; i < n; ++i)
    for (int j = 0; j < N; ++j) tangents[j * n + i] = in[i].d.get(j);
}

// The value part of any scalar the models are instantiated with.
inline double value_of(double a) { return a; }
template <int N>
double value_of(const Dual<N>& a) {
  return a.v;
}

}  // namespace nrtrack
