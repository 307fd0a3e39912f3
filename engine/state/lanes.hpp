// The x and y of one disk as one value (one SSE2 register on x86-64, which every x86-64 has),
// so that the integrators and the spring loop update both coordinates with one instruction.
// Each lane gets exactly the operations a scalar loop would do, in the same order: the results
// are the same bits.
#pragma once

#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sandpile {

#if defined(__SSE2__)
struct Lanes2 {
  __m128d v;
  static Lanes2 load(const double* p) { return {_mm_loadu_pd(p)}; }
  void store(double* p) const { _mm_storeu_pd(p, v); }
  double x() const { return _mm_cvtsd_f64(v); }
  double y() const { return _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)); }
  friend Lanes2 operator+(Lanes2 a, Lanes2 b) { return {_mm_add_pd(a.v, b.v)}; }
  friend Lanes2 operator-(Lanes2 a, Lanes2 b) { return {_mm_sub_pd(a.v, b.v)}; }
  friend Lanes2 operator*(Lanes2 a, Lanes2 b) { return {_mm_mul_pd(a.v, b.v)}; }
  friend Lanes2 operator*(Lanes2 a, double s) { return {_mm_mul_pd(a.v, _mm_set1_pd(s))}; }
  friend Lanes2 operator*(double s, Lanes2 a) { return {_mm_mul_pd(_mm_set1_pd(s), a.v)}; }
  friend Lanes2 operator/(Lanes2 a, double s) { return {_mm_div_pd(a.v, _mm_set1_pd(s))}; }
};
#else
struct Lanes2 {
  double x_, y_;
  static Lanes2 load(const double* p) { return {p[0], p[1]}; }
  void store(double* p) const { p[0] = x_, p[1] = y_; }
  double x() const { return x_; }
  double y() const { return y_; }
  friend Lanes2 operator+(Lanes2 a, Lanes2 b) { return {a.x_ + b.x_, a.y_ + b.y_}; }
  friend Lanes2 operator-(Lanes2 a, Lanes2 b) { return {a.x_ - b.x_, a.y_ - b.y_}; }
  friend Lanes2 operator*(Lanes2 a, Lanes2 b) { return {a.x_ * b.x_, a.y_ * b.y_}; }
  friend Lanes2 operator*(Lanes2 a, double s) { return {a.x_ * s, a.y_ * s}; }
  friend Lanes2 operator*(double s, Lanes2 a) { return {s * a.x_, s * a.y_}; }
  friend Lanes2 operator/(Lanes2 a, double s) { return {a.x_ / s, a.y_ / s}; }
};
#endif

inline Lanes2& operator+=(Lanes2& a, Lanes2 b) {
  return a = a + b;
}

// a.x b.x + a.y b.y, as Eigen's dot() of two 2-vectors gives it.
inline double dot(Lanes2 a, Lanes2 b) {
  const Lanes2 p = a * b;
  return p.x() + p.y();
}

// One unknown (double) or the two of a disk (Lanes2), read and written the same way.
template <class T>
T load_lanes(const double* p) {
  if constexpr (std::is_same_v<T, double>)
    return *p;
  else
    return T::load(p);
}
template <class T>
void store_lanes(double* p, const T& value) {
  if constexpr (std::is_same_v<T, double>)
    *p = value;
  else
    value.store(p);
}

}  // namespace sandpile
