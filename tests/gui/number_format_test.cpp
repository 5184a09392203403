// gui.number_format_zero_has_no_sign: the panels print core's numbers through formatNumber; a
// value that reads as zero has no sign ("0.0°", never "-0.0°"), everything else is unchanged.
#include "gui/number_format.hpp"

#include <cstdio>
#include <string>

namespace {
int failures = 0;
void expect(const std::string& got, const std::string& want) {
  if (got == want) return;
  std::fprintf(stderr, "expected \"%s\", got \"%s\"\n", want.c_str(), got.c_str());
  ++failures;
}
}  // namespace

int main() {
  using skewlab::gui::formatNumber;
  using skewlab::gui::isNegativeZeroText;
  expect(formatNumber("%.1f\xC2\xB0", -0.0), "0.0\xC2\xB0");
  expect(formatNumber("%.1f\xC2\xB0", -0.00002), "0.0\xC2\xB0");
  expect(formatNumber("%.3f", -0.0004), "0.000");
  expect(formatNumber("%.1f", -0.06), "-0.1");
  expect(formatNumber("%.2f", -38.0), "-38.00");
  expect(formatNumber("%+.0f", -1.0), "-1");
  expect(formatNumber("%+.0f", -0.2), "0");
  expect(formatNumber("%+.0f", 0.2), "+0");
  expect(formatNumber("%.3e", 1.5e-5), "1.500e-05");
  expect(formatNumber("x %.1f", -0.01), "x 0.0");
  if (!isNegativeZeroText("-0.000") || isNegativeZeroText("-0.001") || isNegativeZeroText("2.0e-00"))
    ++failures, std::fprintf(stderr, "isNegativeZeroText misreads a number\n");
  return failures == 0 ? 0 : 1;
}
