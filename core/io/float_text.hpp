#pragma once
// The text form of a float in skewlab's files and JSON output: the fewest significant digits that
// read back as the same float (0.1f is "0.1", not 0.10000000149011612).

namespace skewlab {

/// The shortest decimal that reads back (strtof) as `f`, as the double nearest that decimal: what
/// a JSON writer should print for a float. Formula: the smallest n in 1..9 with
/// strtof(printf("%.{n}g", f)) == f; 9 significant digits always round-trip a binary32.
/// Preconditions: none. Degenerate input: -0 gives -0; NaN and infinities are returned as they are
/// (JSON has no spelling for them: callers write null or refuse).
/// The same digits as std::to_chars(float)'s shortest form (tests/core/test_float_text.cpp holds the
/// two routes together), which emscripten's libc++ does not provide.
double shortestDecimal(float f);

}  // namespace skewlab
