// text.number_format: the one formatter family (app/text/number_format.hpp) that the panels, the
// view captions, the matrices lines and the CLI's reports print core's numbers with. A value that
// reads as zero has no sign ("0.0°", never "-0.0°"); everything else is snprintf's text unchanged.
#include <doctest/doctest.h>

#include "test_support.hpp"
#include "text/number_format.hpp"

#include <cmath>
#include <limits>
#include <string>

using namespace skewlab::text;

namespace {
bool hasNonZeroDigit(const std::string& s) {
  for (char c : s) {
    if (c == 'e' || c == 'E') break;
    if (c >= '1' && c <= '9') return true;
  }
  return false;
}
}  // namespace

TEST_CASE("number_format: invariants over seeded values (every format, every magnitude)") {
  // Seeded: 20000 values log-uniform over [1e-9, 1e3] with either sign, plus exact zeros.
  skewlab::test::Random rng(0x5eed11);
  const char* formats[] = {"%.1f", "%.3f", "%5.2f", "%7.3f", "%+.0f", "%.3e", "x %.1f\xC2\xB0"};
  for (int i = 0; i < 20000; ++i) {
    const double magnitude = rng.chance(0.02) ? 0.0 : rng.logUniform(1e-9, 1e3);
    const double v = rng.chance(0.5) ? -magnitude : magnitude;
    for (const char* f : formats) {
      CAPTURE(f);
      CAPTURE(v);
      const std::string shown = formatNumber(f, v), raw = printNumber(f, v);
      // Invariant 1: no text that reads as a zero carries a minus sign.
      CHECK_FALSE(isNegativeZeroText(shown.c_str()));
      // Invariant 2: a text that does not read as a negative zero is snprintf's, byte for byte.
      if (!isNegativeZeroText(raw.c_str())) CHECK(shown == raw);
      // Invariant 3: dropping the sign is the only change ("-0.00" -> "0.00").
      else CHECK(shown.size() + 1 == raw.size());
    }
    for (int decimals = 0; decimals <= 6; ++decimals) {
      const std::string format = "%." + std::to_string(decimals) + "f";
      // fixed() is formatNumber("%.Nf"), and printFixed() is printNumber("%.Nf").
      CHECK(fixed(v, decimals) == formatNumber(format.c_str(), v));
      CHECK(printFixed(v, decimals) == printNumber(format.c_str(), v));
      // Invariant 4: fixed keeps a minus exactly when a nonzero digit shows.
      const std::string s = fixed(v, decimals);
      CHECK((s[0] == '-') == (v < 0 && hasNonZeroDigit(s)));
    }
  }
}

TEST_CASE("number_format: the zero threshold prints round-off as the format's zero, padding kept") {
  CHECK(formatNumber("%5.2f", -0.004, 0.005) == " 0.00");
  CHECK(formatNumber("%5.2f", 0.004, 0.005) == " 0.00");
  CHECK(formatNumber("%5.2f", -0.006, 0.005) == "-0.01");
  CHECK(formatNumber("%5.2f", 1.69, 0.005) == " 1.69");
  CHECK(formatNumber("%.3f", -4e-5, 5e-5) == "0.000");
  CHECK(formatNumber("%.3f", -6e-4, 5e-5) == "-0.001");
  // Without a threshold the sign goes but the width is not restored: callers with a width pass one.
  CHECK(formatNumber("%5.2f", -0.004) == "0.00");
}

TEST_CASE("number_format: known values") {
  CHECK(formatNumber("%.1f\xC2\xB0", -0.0) == "0.0\xC2\xB0");
  CHECK(formatNumber("%.1f\xC2\xB0", -0.00002) == "0.0\xC2\xB0");
  CHECK(formatNumber("%.3f", -0.0004) == "0.000");
  CHECK(formatNumber("%.1f", -0.06) == "-0.1");
  CHECK(formatNumber("%.2f", -38.0) == "-38.00");
  CHECK(formatNumber("%+.0f", -1.0) == "-1");
  CHECK(formatNumber("%+.0f", -0.2) == "0");
  CHECK(formatNumber("%+.0f", 0.2) == "+0");
  CHECK(formatNumber("%.3e", 1.5e-5) == "1.500e-05");
  CHECK(formatNumber("%.3e", -0.0) == "0.000e+00");
  CHECK(formatNumber("x %.1f", -0.01) == "x 0.0");
  CHECK(printNumber("%.1f", -0.01) == "-0.0");
  CHECK(fixed(-0.0000004) == "0.000000");
  CHECK(fixed(-0.25, 1) == "-0.2");  // round-half-even of the binary value 0.25: printf's rule
  CHECK(fixed(2.0, 3) == "2.000");
  CHECK(fixed(-0.4, 0) == "0");
  CHECK(fixed(std::nan(""), 3) == "n/a");
  CHECK(fixed(-std::numeric_limits<double>::infinity(), 3) == "-inf");
  CHECK(isNegativeZeroText("-0.000"));
  CHECK_FALSE(isNegativeZeroText("-0.001"));
  CHECK_FALSE(isNegativeZeroText("2.0e-00"));
  CHECK_FALSE(isNegativeZeroText("-nan"));
  CHECK_FALSE(isNegativeZeroText("0.0"));
}
