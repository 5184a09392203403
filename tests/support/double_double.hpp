#pragma once
// Double-double arithmetic for the tests' reference values: a number is hi + lo with |lo| <= ulp(hi)/2,
// about 106 significant bits, from IEEE double operations and std::fma alone, so that a reference is
// as exact in the WebAssembly build as natively. (long double is x87's 64-bit mantissa natively but
// soft-float binary128 under emscripten, whose 3.1.6 division returns 2 for 1 / (1 - 2^-113).)
// Error-free transformations: Knuth's TwoSum, TwoProd by fma (Dekker 1971; Hida, Li & Bailey's QD).
// Preconditions: no overflow or underflow in the parts (the callers normalise by a power of two).
// See also: test_decompose_helpers.hpp's referencePolarFactor, the one user.
#include <cmath>

namespace skewlab::test {

struct DoubleDouble {
  double hi = 0, lo = 0;
  DoubleDouble() = default;
  DoubleDouble(double h) : hi(h) {}  // NOLINT: a double is exact as a double-double
  DoubleDouble(double h, double l) : hi(h), lo(l) {}
  explicit operator double() const { return hi + lo; }
};

namespace dd_detail {
inline DoubleDouble twoSum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
inline DoubleDouble quickTwoSum(double a, double b) {  // |a| >= |b|
  const double s = a + b;
  return {s, b - (s - a)};
}
inline DoubleDouble twoProd(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}
}  // namespace dd_detail

inline DoubleDouble operator+(DoubleDouble a, DoubleDouble b) {
  DoubleDouble s = dd_detail::twoSum(a.hi, b.hi);
  const DoubleDouble t = dd_detail::twoSum(a.lo, b.lo);
  s.lo += t.hi;
  s = dd_detail::quickTwoSum(s.hi, s.lo);
  s.lo += t.lo;
  return dd_detail::quickTwoSum(s.hi, s.lo);
}
inline DoubleDouble operator-(DoubleDouble a) { return {-a.hi, -a.lo}; }
inline DoubleDouble operator-(DoubleDouble a, DoubleDouble b) { return a + (-b); }
inline DoubleDouble operator*(DoubleDouble a, DoubleDouble b) {
  DoubleDouble p = dd_detail::twoProd(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return dd_detail::quickTwoSum(p.hi, p.lo);
}
inline DoubleDouble operator/(DoubleDouble a, DoubleDouble b) {
  // Long division: q1 = a/b in double, then one correction term per remainder (two steps: ~106 bits).
  const double q1 = a.hi / b.hi;
  DoubleDouble r = a - b * DoubleDouble(q1);
  const double q2 = r.hi / b.hi;
  r = r - b * DoubleDouble(q2);
  const double q3 = r.hi / b.hi;
  return dd_detail::quickTwoSum(q1, q2) + DoubleDouble(q3);
}

}  // namespace skewlab::test
