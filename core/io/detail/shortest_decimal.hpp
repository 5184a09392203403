#pragma once
// Internal (not installed): the printf route to std::to_chars(float)'s decimal, for builds whose
// libc++ has no float to_chars. See float_text.hpp.

namespace skewlab::detail {

/// to_chars's choice rebuilt from printf/strtof: the fewest significant digits n for which the
/// n-digit decimal nearest f, or one of its two neighbours, reads back as f (the closest of those
/// that do; an exact tie to the even last digit); an integer-valued f whose plain digits are no
/// longer than that scientific form is written as the integer itself, as to_chars does.
double shortestDecimalByPrintf(float f);

}  // namespace skewlab::detail
