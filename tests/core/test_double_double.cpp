// The tests' reference arithmetic (tests/support/double_double.hpp) is right near 1, where
// emscripten 3.1.6's soft-float long double division is not (1 / (1 - 2^-113) gives 2): the
// reference polar factor divides by determinants one ulp from 1. Run natively and in the wasm suite.
#include "double_double.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

using skewlab::test::DoubleDouble;

namespace {
// |a - b| relative to |b|, evaluated in double-double.
double relativeError(DoubleDouble a, DoubleDouble b) { return std::abs(static_cast<double>(a - b)) / std::abs(b.hi); }
}  // namespace

TEST_CASE("double-double: division near 1, the case that breaks wasm's long double") {
  const double eps106 = std::ldexp(1.0, -104);  // 4 ulps of a 106-bit significand: the bound of two correction steps
  for (int k = 1; k <= 104; ++k) {
    // a = 1 - 2^-k exactly (hi = 1, lo = -2^-k for k > 53); 1 / a = 1 + 2^-k + 2^-2k + ...
    const DoubleDouble a = k <= 53 ? DoubleDouble(1.0 - std::ldexp(1.0, -k)) : DoubleDouble(1.0, -std::ldexp(1.0, -k));
    const DoubleDouble q = DoubleDouble(1.0) / a;
    INFO("k = " << k);
    CHECK(q.hi >= 1.0);
    CHECK(q.hi <= 2.0);  // 1 / (1 - 2^-k) <= 2 for every k >= 1
    CHECK(relativeError(q * a, DoubleDouble(1.0)) <= eps106);
    // 1 / (1 - x) = 1 + x + x^2 + x^3 / (1 - x): the series to x^2, its remainder the bound.
    const double x = std::ldexp(1.0, -k);
    const DoubleDouble expected = DoubleDouble(1.0) + DoubleDouble(x) + DoubleDouble(x * x);
    CHECK(relativeError(q, expected) <= eps106 + x * x * x / (1 - x));
  }
}

TEST_CASE("double-double: products and quotients of random doubles round-trip to 2^-104") {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    // Normalised operands (|lo| <= ulp(hi) / 2), built by the addition itself.
    const double ah = u(rng), bh = u(rng) + 2.0;
    const DoubleDouble a = DoubleDouble(ah) + DoubleDouble(ah * u(rng) * 0x1p-54);
    const DoubleDouble b = DoubleDouble(bh) + DoubleDouble(bh * u(rng) * 0x1p-54);
    REQUIRE(relativeError((a / b) * b, a) <= std::ldexp(1.0, -102));
    REQUIRE(relativeError((a * b) / b, a) <= std::ldexp(1.0, -102));
    REQUIRE(relativeError((a + b) - b, a) <= std::ldexp(1.0, -104) * (std::abs(b.hi) / std::abs(a.hi) + 1));
  }
}

TEST_CASE("long double division near 1 in this build (reported, checked where long double is x87)") {
  volatile long double one = 1.0L;
  const long double a = one - std::ldexp(1.0L, -(std::numeric_limits<long double>::digits));
  const long double q = one / a;
  MESSAGE("1 / (1 - 2^-" << std::numeric_limits<long double>::digits << ") = " << static_cast<double>(q)
                         << " (long double: " << std::numeric_limits<long double>::digits << " bits)");
#if !defined(__EMSCRIPTEN__)
  CHECK(q > 1.0L);
  CHECK(q < 1.0L + std::ldexp(1.0L, -(std::numeric_limits<long double>::digits - 2)));
#endif
}
