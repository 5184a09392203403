#pragma once
// The text form of a float in skewlab's files and JSON output: the shortest decimal that reads back
// as the same float (0.1f is written 0.1, not 0.10000000149011612).

namespace skewlab {

/// The decimal that std::to_chars(float) writes (its shortest round-trip form), as the double
/// nearest that decimal: what a JSON writer should print for a float. Where the standard library
/// has no float to_chars (emscripten 3.1.6's libc++), detail::shortestDecimalByPrintf gives the same
/// decimal (tests/core/test_float_text.cpp holds the two equal).
/// Preconditions: none. Degenerate input: -0 gives -0; NaN and infinities are returned as they are
/// (JSON has no spelling for them: callers write null or refuse).
double shortestDecimal(float f);

}  // namespace skewlab
