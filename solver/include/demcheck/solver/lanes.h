// The arithmetic the force laws are written in, for one contact (T = double, vectors Vec3) or for W
// contacts at once (T = Pack<W>, vectors V3<Pack<W>>). Each law is one function template, so the
// many-body pair pass runs the very functions the two-body tests validate, W lanes wide.
//
// Same bits either way: every operation is an IEEE operation done lane by lane in the order written
// (+ - * / and sqrt are correctly rounded in SSE, AVX and AVX-512 alike; no fused multiply-add:
// the solver builds with -ffp-contract=off); a branch becomes `select`, which computes both sides and
// keeps one, so a lane never sees its neighbours. Dot products run x, then y, then z, for Vec3 too
// (Eigen's own reduction order is its choice, not ours).
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "demcheck/core/vocabulary.h"

namespace demcheck::solver {

template <int W>
struct Mask;

// The GCC vector types of W doubles and of W 64-bit masks (spelled out per width: GCC does not
// apply a vector_size that depends on a template parameter inside a class template).
template <int W>
struct PackTypes;
template <>
struct PackTypes<2> {
  typedef double raw __attribute__((vector_size(16)));
  typedef std::int64_t bits __attribute__((vector_size(16)));
  typedef double unaligned __attribute__((vector_size(16), aligned(8)));
  typedef std::int64_t unaligned_bits __attribute__((vector_size(16), aligned(8)));
};
template <>
struct PackTypes<4> {
  typedef double raw __attribute__((vector_size(32)));
  typedef std::int64_t bits __attribute__((vector_size(32)));
  typedef double unaligned __attribute__((vector_size(32), aligned(8)));
  typedef std::int64_t unaligned_bits __attribute__((vector_size(32), aligned(8)));
};
template <>
struct PackTypes<8> {
  typedef double raw __attribute__((vector_size(64)));
  typedef std::int64_t bits __attribute__((vector_size(64)));
  typedef double unaligned __attribute__((vector_size(64), aligned(8)));
  typedef std::int64_t unaligned_bits __attribute__((vector_size(64), aligned(8)));
};

// W doubles in one SIMD register (GCC vector extension; W = 2 SSE2, 4 AVX, 8 AVX-512).
template <int W>
struct Pack {
  using raw = typename PackTypes<W>::raw;
  using bits = typename PackTypes<W>::bits;
  static constexpr int width = W;
  raw v;

  Pack() : v{} {}
  // NOLINTNEXTLINE: a constant broadcast to every lane (keeps the sign of -0.0), as one vector
  // literal {s, s, ...}: one broadcast instruction, where lane-by-lane stores built it in memory
  Pack(double s) : v(splat(s, std::make_index_sequence<W>{})) {}
  static Pack from_raw(raw r) {
    Pack p;
    p.v = r;
    return p;
  }
  template <std::size_t... lane>
  static raw splat(double s, std::index_sequence<lane...>) {
    return raw{((void)lane, s)...};
  }
  double operator[](int k) const { return v[k]; }
  void set(int k, double s) { v[k] = s; }
  // W doubles from p on, and back (p needs no alignment beyond a double's)
  static Pack load(const double* p) { return from_raw(*reinterpret_cast<const typename PackTypes<W>::unaligned*>(p)); }
  void store(double* p) const { *reinterpret_cast<typename PackTypes<W>::unaligned*>(p) = v; }
  // base[index[0]], ..., base[index[W - 1]] (a hardware gather where the target has one)
  static Pack gather(const double* base, const int* index) {
#if defined(__AVX512F__)
    // (the masked forms with every lane set: the plain ones trip a false uninitialised warning in GCC 12)
    if constexpr (W == 8)
      return from_raw(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), static_cast<__mmask8>(0xff),
                                               _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index)), base, 8));
#endif
#if defined(__AVX2__)
    if constexpr (W == 4)
      return from_raw(_mm256_mask_i32gather_pd(_mm256_setzero_pd(), base,
                                               _mm_loadu_si128(reinterpret_cast<const __m128i*>(index)),
                                               _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), 8));
#endif
    Pack p;
    for (int k = 0; k < W; ++k) p.v[k] = base[index[k]];
    return p;
  }

  friend Pack operator+(Pack a, Pack b) { return from_raw(a.v + b.v); }
  friend Pack operator-(Pack a, Pack b) { return from_raw(a.v - b.v); }
  friend Pack operator*(Pack a, Pack b) { return from_raw(a.v * b.v); }
  friend Pack operator/(Pack a, Pack b) { return from_raw(a.v / b.v); }
  friend Pack operator-(Pack a) { return from_raw(-a.v); }
  Pack& operator+=(Pack b) { return *this = *this + b; }
  Pack& operator-=(Pack b) { return *this = *this - b; }
  Pack& operator*=(Pack b) { return *this = *this * b; }
  Pack& operator/=(Pack b) { return *this = *this / b; }
  friend Mask<W> operator<(Pack a, Pack b) { return Mask<W>::from_raw(a.v < b.v); }
  friend Mask<W> operator>(Pack a, Pack b) { return Mask<W>::from_raw(a.v > b.v); }
  friend Mask<W> operator<=(Pack a, Pack b) { return Mask<W>::from_raw(a.v <= b.v); }
  friend Mask<W> operator>=(Pack a, Pack b) { return Mask<W>::from_raw(a.v >= b.v); }
  friend Mask<W> operator==(Pack a, Pack b) { return Mask<W>::from_raw(a.v == b.v); }
  friend Mask<W> operator!=(Pack a, Pack b) { return Mask<W>::from_raw(a.v != b.v); }
};

// One truth value a lane (all bits set or clear), as the comparisons of Pack give it.
template <int W>
struct Mask {
  typename Pack<W>::bits m;
  static Mask from_raw(typename Pack<W>::bits r) {
    Mask k;
    k.m = r;
    return k;
  }
  Mask() : m{} {}
  Mask(bool b) : m(splat(b ? -1 : 0, std::make_index_sequence<W>{})) {}  // NOLINT: a uniform truth value
  template <std::size_t... lane>
  static typename Pack<W>::bits splat(std::int64_t s, std::index_sequence<lane...>) {
    return typename Pack<W>::bits{((void)lane, s)...};
  }
  bool operator[](int k) const { return m[k] != 0; }
  static Mask load(const std::int64_t* p) {
    return from_raw(*reinterpret_cast<const typename PackTypes<W>::unaligned_bits*>(p));
  }
  void store(std::int64_t* p) const { *reinterpret_cast<typename PackTypes<W>::unaligned_bits*>(p) = m; }
  // base[index[0]], ..., base[index[W - 1]]
  static Mask gather(const std::int64_t* base, const int* index) {
#if defined(__AVX512F__)
    if constexpr (W == 8)
      return from_raw(reinterpret_cast<typename Pack<W>::bits>(_mm512_mask_i32gather_epi64(
          _mm512_setzero_si512(), static_cast<__mmask8>(0xff),
          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index)), base, 8)));
#endif
#if defined(__AVX2__)
    if constexpr (W == 4)
      return from_raw(reinterpret_cast<typename Pack<W>::bits>(_mm256_mask_i32gather_epi64(
          _mm256_setzero_si256(), reinterpret_cast<const long long*>(base),
          _mm_loadu_si128(reinterpret_cast<const __m128i*>(index)), _mm256_set1_epi64x(-1), 8)));
#endif
    Mask k;
    for (int l = 0; l < W; ++l) k.m[l] = base[index[l]];
    return k;
  }
  void set(int k, bool b) { m[k] = b ? -1 : 0; }
  friend Mask operator&(Mask a, Mask b) { return from_raw(a.m & b.m); }
  friend Mask operator|(Mask a, Mask b) { return from_raw(a.m | b.m); }
  friend Mask operator!(Mask a) { return from_raw(~a.m); }
};

// Three components of one lane type: the vector of W contacts.
template <class T>
struct V3 {
  T x, y, z;
  friend V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend V3 operator-(const V3& a) { return {-a.x, -a.y, -a.z}; }
  friend V3 operator*(const T& s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend V3 operator*(const V3& a, const T& s) { return {a.x * s, a.y * s, a.z * s}; }
  friend V3 operator/(const V3& a, const T& s) { return {a.x / s, a.y / s, a.z / s}; }
  V3& operator+=(const V3& b) { return *this = *this + b; }
  V3& operator-=(const V3& b) { return *this = *this - b; }
};

namespace lanes {

template <class T>
struct Of {
  using Vector = V3<T>;
  using Truth = Mask<T::width>;
};
template <>
struct Of<double> {
  using Vector = Vec3;
  using Truth = bool;
};

}  // namespace lanes

// The vector and truth types of lane type T.
template <class T>
using Vec3Of = typename lanes::Of<T>::Vector;
template <class T>
using TruthOf = typename lanes::Of<T>::Truth;

namespace lanes {

// --- one contact ---
inline double sqrt(double x) { return std::sqrt(x); }
inline double abs(double x) { return std::abs(x); }
inline double min(double a, double b) { return b < a ? b : a; }  // std::min
inline double max(double a, double b) { return a < b ? b : a; }  // std::max
inline double copysign(double magnitude, double sign) { return std::copysign(magnitude, sign); }
inline double pow(double x, double exponent) { return std::pow(x, exponent); }
inline double select(bool c, double a, double b) { return c ? a : b; }
inline Vec3 select(bool c, const Vec3& a, const Vec3& b) { return c ? a : b; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x()};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// --- W contacts ---
template <int W>
Pack<W> sqrt(Pack<W> x) {
#if defined(__AVX512F__)
  // (the masked form with every lane set: _mm512_sqrt_pd trips a false uninitialised warning in GCC 12)
  if constexpr (W == 8) return Pack<W>::from_raw(_mm512_mask_sqrt_pd(x.v, static_cast<__mmask8>(0xff), x.v));
#endif
#if defined(__AVX__)
  if constexpr (W == 4) return Pack<W>::from_raw(_mm256_sqrt_pd(x.v));
#endif
#if defined(__SSE2__)
  if constexpr (W == 2) return Pack<W>::from_raw(_mm_sqrt_pd(x.v));
#endif
  Pack<W> r;
  for (int k = 0; k < W; ++k) r.v[k] = std::sqrt(x.v[k]);
  return r;
}
template <int W>
Pack<W> abs(Pack<W> x) {  // clears the sign bit, as std::abs
  using bits = typename Pack<W>::bits;
  return Pack<W>::from_raw(reinterpret_cast<typename Pack<W>::raw>(reinterpret_cast<bits>(x.v) & INT64_MAX));
}
template <int W>
Pack<W> copysign(Pack<W> magnitude, Pack<W> sign) {
  using bits = typename Pack<W>::bits;
  const bits m = reinterpret_cast<bits>(magnitude.v) & INT64_MAX;
  const bits s = reinterpret_cast<bits>(sign.v) & INT64_MIN;
  return Pack<W>::from_raw(reinterpret_cast<typename Pack<W>::raw>(m | s));
}
template <int W>
Pack<W> select(Mask<W> c, Pack<W> a, Pack<W> b) {
  return Pack<W>::from_raw(c.m ? a.v : b.v);
}
template <int W>
Pack<W> min(Pack<W> a, Pack<W> b) {
  return select(b < a, b, a);
}
template <int W>
Pack<W> max(Pack<W> a, Pack<W> b) {
  return select(a < b, b, a);
}
template <int W>
Pack<W> pow(Pack<W> x, double exponent) {  // no vector pow: std::pow lane by lane
  Pack<W> r;
  for (int k = 0; k < W; ++k) r.v[k] = std::pow(x.v[k], exponent);
  return r;
}
template <class T>
V3<T> select(TruthOf<T> c, const V3<T>& a, const V3<T>& b) {
  return {select(c, a.x, b.x), select(c, a.y, b.y), select(c, a.z, b.z)};
}
template <class T>
T dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
T norm(const V3<T>& a) {
  return sqrt(dot(a, a));
}
// Whether some lane is true: one test instruction where the target has it.
template <int W>
bool any(Mask<W> c) {
#if defined(__AVX512F__)
  if constexpr (W == 8) {
    const __m512i m = reinterpret_cast<const __m512i&>(c.m);
    return _mm512_test_epi64_mask(m, m) != 0;
  }
#endif
#if defined(__AVX__)
  if constexpr (W == 4) {
    const __m256i m = reinterpret_cast<const __m256i&>(c.m);
    return _mm256_testz_si256(m, m) == 0;
  }
#endif
  if constexpr (W == 2) {
    const __m128i m = reinterpret_cast<const __m128i&>(c.m);
    return _mm_movemask_pd(_mm_castsi128_pd(m)) != 0;
  }
  for (int k = 0; k < W; ++k)
    if (c.m[k]) return true;
  return false;
}

// column[c][l] = rows[l][c] for the 8 x 8 doubles of 8 rows: 8 loads and 24 shuffles (pairs of rows
// within 128-bit lanes, then two rounds of whole 128-bit lanes) instead of 8 gathers. GCC's generic
// shuffles: AVX-512 makes them vunpcklpd, vunpckhpd and vshuff64x2.
inline void transpose8(const double* const (&rows)[8], Pack<8> (&column)[8]) {
  using raw = Pack<8>::raw;
  using index = Pack<8>::bits;
  constexpr index kLow = {0, 8, 2, 10, 4, 12, 6, 14}, kHigh = {1, 9, 3, 11, 5, 13, 7, 15};
  constexpr index kEvenLanes = {0, 1, 4, 5, 8, 9, 12, 13}, kOddLanes = {2, 3, 6, 7, 10, 11, 14, 15};
  raw r[8], t[8], u[8];
  for (int l = 0; l < 8; ++l) r[l] = Pack<8>::load(rows[l]).v;
  for (int p = 0; p < 4; ++p) {
    t[2 * p] = __builtin_shuffle(r[2 * p], r[2 * p + 1], kLow);       // (r0_0 r1_0)(r0_2 r1_2)(r0_4 r1_4)(r0_6 r1_6)
    t[2 * p + 1] = __builtin_shuffle(r[2 * p], r[2 * p + 1], kHigh);  // the odd columns
  }
  for (int h = 0; h < 2; ++h)      // rows 0-3, rows 4-7
    for (int o = 0; o < 2; ++o) {  // even, odd columns
      const raw a = t[4 * h + o], b = t[4 * h + 2 + o];
      u[4 * h + o] = __builtin_shuffle(a, b, kEvenLanes);     // columns o, o + 4
      u[4 * h + 2 + o] = __builtin_shuffle(a, b, kOddLanes);  // columns o + 2, o + 6
    }
  for (int c = 0; c < 4; ++c) {
    column[c] = Pack<8>::from_raw(__builtin_shuffle(u[c], u[4 + c], kEvenLanes));
    column[c + 4] = Pack<8>::from_raw(__builtin_shuffle(u[c], u[4 + c], kOddLanes));
  }
}

template <class T>
Vec3Of<T> zero() {
  if constexpr (std::is_same_v<T, double>) return Vec3::Zero();
  else return {T(0.0), T(0.0), T(0.0)};
}
template <class T>
Vec3Of<T> unit_z() {
  if constexpr (std::is_same_v<T, double>) return Vec3::UnitZ();
  else return {T(0.0), T(0.0), T(1.0)};
}

}  // namespace lanes
}  // namespace demcheck::solver
